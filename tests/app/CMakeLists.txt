# End-to-end tests: they run the pantopt executable itself (PANTOPT_EXE) in a fresh folder.
pantopt_test(test_app_cli
  SOURCES arguments_cli_test.cpp fit_cli_test.cpp import_status_cli_test.cpp optimize_cli_test.cpp
          robust_cli_test.cpp speed_cli_test.cpp sweep_cli_test.cpp
  LIBS pantopt::core nlohmann_json::nlohmann_json)
add_dependencies(test_app_cli pantopt)
# `pantopt run`: campaigns with the built-in model and with Python pipelines written by the tests,
# each in a fresh folder (kill and resume, failing points, parallel batches).
pantopt_test(test_app_campaign
  SOURCES campaign_file_errors_test.cpp failing_pipeline_test.cpp kill_resume_test.cpp
          paper_campaign_test.cpp parallel_batch_test.cpp progress_log_test.cpp
          resume_check_test.cpp speed_campaign_cli_test.cpp interrupt_test.cpp preflight_test.cpp
  LIBS pantopt::core nlohmann_json::nlohmann_json)
add_dependencies(test_app_campaign pantopt)
