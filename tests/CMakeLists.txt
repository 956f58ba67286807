include(GoogleTest)

# pantopt_test_support: what the tests share, header-only in tests/support/ (namespace
# pantopt::test_support): temporary folders, text files, running the pantopt executable, campaign
# workspaces and the test curves. Tests find the project's data through PANTOPT_DATA_DIR and the
# CLI through PANTOPT_EXE.
add_library(pantopt_test_support INTERFACE)
target_include_directories(pantopt_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(pantopt_test_support INTERFACE PANTOPT_DATA_DIR="${PANTOPT_DATA_DIR}"
                                                          PANTOPT_EXE="$<TARGET_FILE:pantopt>")

# pantopt_test(NAME SOURCES... [LIBS ...]): one GoogleTest executable, its tests registered with
# ctest.
function(pantopt_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} pantopt_test_support GTest::gtest_main
                                        pantopt_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB PANTOPT_TEST_AREAS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(area_file ${PANTOPT_TEST_AREAS})
  get_filename_component(area ${area_file} DIRECTORY)
  add_subdirectory(${area})
endforeach()
