# End-to-end tests: they run the pantopt executable itself (PANTOPT_EXE) in a fresh folder.
pantopt_test(test_app_cli
  SOURCES arguments_cli_test.cpp fit_cli_test.cpp import_status_cli_test.cpp optimize_cli_test.cpp
          robust_cli_test.cpp speed_cli_test.cpp sweep_cli_test.cpp did_you_mean_cli_test.cpp
          export_cli_test.cpp input_files_cli_test.cpp
  LIBS pantopt::core nlohmann_json::nlohmann_json SQLite::SQLite3)
add_dependencies(test_app_cli pantopt)
# `pantopt run`: campaigns with the built-in model and with Python pipelines written by the tests,
# each in a fresh folder (kill and resume, failing points, parallel batches).
pantopt_test(test_app_campaign
  SOURCES campaign_file_errors_test.cpp failing_pipeline_test.cpp kill_resume_test.cpp
          paper_campaign_test.cpp parallel_batch_test.cpp progress_log_test.cpp
          resume_check_test.cpp speed_campaign_cli_test.cpp predict_cli_test.cpp
          interrupt_test.cpp preflight_test.cpp
  LIBS pantopt::core nlohmann_json::nlohmann_json)
add_dependencies(test_app_campaign pantopt)
# docs/json.md against the outputs: every documented JSON field present, no undocumented one.
pantopt_test(test_app_json_contract
  SOURCES json_contract_test.cpp
  LIBS pantopt::core nlohmann_json::nlohmann_json)
add_dependencies(test_app_json_contract pantopt)
# The progress printers themselves (app/campaign_progress.hpp): the live status line.
pantopt_test(test_app_progress
  SOURCES live_progress_test.cpp
  LIBS pantopt::app)
# `pantopt report` (label `report`): the HTML report rendered by headless Chromium (Debian's
# chromium and gnuplot-nox, installed by scripts/setup.sh).
add_executable(test_app_report report_test.cpp)
target_link_libraries(test_app_report PRIVATE pantopt::core nlohmann_json::nlohmann_json
                                              pantopt_test_support GTest::gtest_main
                                              pantopt_warnings)
gtest_discover_tests(test_app_report DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS report)
add_dependencies(test_app_report pantopt)
