pantopt_test(test_doe_design
  SOURCES contour_criterion_test.cpp design_test.cpp
  LIBS pantopt::doe)
pantopt_test(test_doe_campaign_file
  SOURCES campaign_spec_errors_test.cpp campaign_spec_limits_test.cpp campaign_spec_surrogate_test.cpp
          campaign_spec_test.cpp
  LIBS pantopt::doe)
target_compile_definitions(test_doe_campaign_file PRIVATE
  PANTOPT_CAMPAIGN_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
pantopt_test(test_doe_campaign
  SOURCES campaign_runner_test.cpp evaluation_ledger_test.cpp
  LIBS pantopt::doe)
pantopt_test(test_doe_policies
  SOURCES batch_proposal_test.cpp mismatch_model_test.cpp verification_test.cpp
  LIBS pantopt::doe)
pantopt_test(test_doe_speed_model
  SOURCES speed_batch_test.cpp speed_model_test.cpp speed_range_runner_test.cpp
  LIBS pantopt::doe)
