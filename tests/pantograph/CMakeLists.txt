pantopt_test(test_pantograph_physics
  SOURCES component_loads_test.cpp component_statics_evaluator_test.cpp geometry_test.cpp
          kinematics_test.cpp statics_test.cpp
  LIBS pantopt::pantograph)
pantopt_test(test_pantograph_model
  SOURCES aero_model_file_test.cpp aero_physics_test.cpp calibration_test.cpp
          model_evaluator_test.cpp model_shape_test.cpp
  LIBS pantopt::pantograph)
