pantopt_test(test_core_vocabulary
  SOURCES direction_test.cpp contact_window_test.cpp
  LIBS pantopt::core)
