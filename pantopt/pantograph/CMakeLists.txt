pantopt_layer(pantograph
  SOURCES
    aero_model.cpp
    aero_model_file.cpp
    calibration.cpp
    calibration_targets.cpp
    component_loads.cpp
    component_statics_evaluator.cpp
    data_paths.cpp
    frame_aero.cpp
    geometry.cpp
    kinematics.cpp
    model_evaluator.cpp
    statics.cpp
    statics_equilibrium.cpp
    statics_report.cpp
  PUBLIC_DEPS pantopt::core
  PRIVATE_DEPS Ceres::ceres Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
)
target_compile_definitions(pantopt_pantograph PRIVATE PANTOPT_DATA_DIR="${PANTOPT_DATA_DIR}")
target_compile_definitions(pantopt_pantograph
                           PRIVATE PANTOPT_DATA_DIR_FROM_BINDIR="${PANTOPT_DATA_DIR_FROM_BINDIR}")
