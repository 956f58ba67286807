pantopt_test(test_physics
  SOURCES geometry_test.cpp kinematics_test.cpp statics_test.cpp component_loads_test.cpp
  LIBS pantopt::core)
