pantopt_test(test_doe_design
  SOURCES design_test.cpp contour_criterion_test.cpp
  LIBS pantopt::doe)
