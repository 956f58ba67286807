# End-to-end tests of `pantopt run`: campaigns with the built-in model and with Python pipelines
# written by the tests, each in a fresh folder (kill and resume, failing points, parallel batches).
pantopt_test(test_campaign_cli
  SOURCES paper_campaign_test.cpp kill_resume_test.cpp failing_pipeline_test.cpp
          resume_check_test.cpp campaign_file_errors_test.cpp parallel_batch_test.cpp
  LIBS pantopt::core nlohmann_json::nlohmann_json)
add_dependencies(test_campaign_cli pantopt)
