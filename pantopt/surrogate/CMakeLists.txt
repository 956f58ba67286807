pantopt_layer(surrogate
  SOURCES
    detail/loo_statistics.cpp
    detail/polynomial_basis.cpp
    detail/unit_box.cpp
    factory.cpp
    kriging.cpp
    kriging/conditioning.cpp
    kriging/hyperparameter_search.cpp
    kriging/likelihood.cpp
    kriging/prediction.cpp
    polynomial.cpp
    sample_set.cpp
    surrogate_options.cpp
  PUBLIC_DEPS pantopt::core
  PRIVATE_DEPS Eigen3::Eigen Ceres::ceres
)
