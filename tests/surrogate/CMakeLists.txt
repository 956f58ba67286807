pantopt_test(test_surrogate
  SOURCES polynomial_test.cpp kriging_test.cpp likelihood_test.cpp loo_test.cpp
          prediction_test.cpp builder_test.cpp surrogate_options_test.cpp
          posterior_covariance_test.cpp batch_prediction_test.cpp noise_scales_test.cpp
          hyperparameter_search_test.cpp cross_correlation_test.cpp
  LIBS pantopt::surrogate Eigen3::Eigen)
pantopt_test(test_surrogate_accuracy
  SOURCES accuracy_test.cpp large_store_test.cpp
  LIBS pantopt::surrogate)
# Kriging's model selection (kernel, nugget) by likelihood: the numbers that decide it.
pantopt_test(test_surrogate_selection
  SOURCES kriging_selection_test.cpp
  LIBS pantopt::surrogate)
