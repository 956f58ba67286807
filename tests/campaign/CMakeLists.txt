pantopt_test(test_campaign
  SOURCES did_you_mean_test.cpp campaign_spec_test.cpp campaign_spec_errors_test.cpp
          command_evaluator_test.cpp local_executor_test.cpp
  LIBS pantopt::core)
target_compile_definitions(test_campaign PRIVATE
  PANTOPT_CAMPAIGN_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
