file(GLOB PANTOPT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PANTOPT_APP_SOURCES EXCLUDE REGEX "/main\\.cpp$")
# The subcommands as a library, so that end-to-end tests can drive them in process too.
pantopt_layer(app
  SOURCES ${PANTOPT_APP_SOURCES}
  PUBLIC_DEPS pantopt::doe pantopt::optimize pantopt::surrogate pantopt::core
  PRIVATE_DEPS CLI11::CLI11 nlohmann_json::nlohmann_json
)
add_executable(pantopt main.cpp)
target_link_libraries(pantopt PRIVATE pantopt::app pantopt_warnings)
