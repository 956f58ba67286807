# Sources are globbed so that each concept (store, campaign file, evaluators, pantograph physics)
# adds its files without editing a shared list.
file(GLOB_RECURSE PANTOPT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pantopt_layer(core
  SOURCES ${PANTOPT_CORE_SOURCES}
  PRIVATE_DEPS SQLite::SQLite3 tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
               Ceres::ceres Eigen3::Eigen Threads::Threads
)
target_compile_definitions(pantopt_core PRIVATE PANTOPT_DATA_DIR="${PANTOPT_DATA_DIR}")
