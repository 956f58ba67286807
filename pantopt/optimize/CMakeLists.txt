pantopt_layer(optimize
  SOURCES
    detail/equalisation_functions.cpp
    detail/grid_starts.cpp
    detail/ipopt_solve.cpp
    detail/limit_report.cpp
    equalisation.cpp
    solve_status.cpp
  PUBLIC_DEPS pantopt::surrogate pantopt::core
  PRIVATE_DEPS PkgConfig::IPOPT
)
