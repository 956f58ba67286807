pantopt_test(test_model
  SOURCES calibration_test.cpp model_evaluator_test.cpp model_shape_test.cpp
          reduced_model_file_test.cpp
  LIBS pantopt::core)
