# End-to-end tests: they run the pantopt executable itself (PANTOPT_EXE) in a fresh folder.
pantopt_test(test_cli
  SOURCES optimize_cli_test.cpp import_status_cli_test.cpp arguments_cli_test.cpp
          fit_cli_test.cpp
  LIBS pantopt::core nlohmann_json::nlohmann_json)
add_dependencies(test_cli pantopt)
