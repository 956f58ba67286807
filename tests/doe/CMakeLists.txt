pantopt_test(test_doe_design
  SOURCES design_test.cpp contour_criterion_test.cpp
  LIBS pantopt::doe)
pantopt_test(test_doe_campaign
  SOURCES campaign_runner_test.cpp
  LIBS pantopt::doe)
