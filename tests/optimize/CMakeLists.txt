pantopt_test(test_optimize_equalisation
  SOURCES equalisation_test.cpp equalisation_functions_test.cpp grid_starts_test.cpp
    ipopt_session_test.cpp
    robust_window_test.cpp
  LIBS pantopt::optimize)
pantopt_test(test_optimize_root_sd_sampling
  SOURCES root_sd_sampling_test.cpp
  LIBS pantopt::optimize pantopt::surrogate Eigen3::Eigen)
