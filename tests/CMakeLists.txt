include(GoogleTest)

# pantopt_test(NAME SOURCES... [LIBS ...]): one GoogleTest executable, its tests registered with
# ctest. Tests find the project's data through PANTOPT_DATA_DIR and the CLI through PANTOPT_EXE.
function(pantopt_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main pantopt_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE PANTOPT_DATA_DIR="${PANTOPT_DATA_DIR}"
                                             PANTOPT_EXE="$<TARGET_FILE:pantopt>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB PANTOPT_TEST_AREAS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(area_file ${PANTOPT_TEST_AREAS})
  get_filename_component(area ${area_file} DIRECTORY)
  add_subdirectory(${area})
endforeach()
