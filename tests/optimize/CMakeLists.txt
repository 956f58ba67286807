pantopt_test(test_optimize_equalisation
  SOURCES equalisation_test.cpp equalisation_functions_test.cpp
  LIBS pantopt::optimize)
