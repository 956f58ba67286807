pantopt_test(test_model
  SOURCES aero_physics_test.cpp aero_model_file_test.cpp calibration_test.cpp
          model_evaluator_test.cpp model_shape_test.cpp
  LIBS pantopt::core)
