pantopt_test(test_core_vocabulary
  SOURCES contact_window_test.cpp did_you_mean_test.cpp direction_test.cpp static_uplift_test.cpp
          utf8_text_test.cpp number_text_test.cpp
  LIBS pantopt::core)
pantopt_test(test_core_store
  SOURCES crash_safety_test.cpp evaluation_csv_test.cpp input_file_test.cpp results_store_test.cpp
  LIBS pantopt::core SQLite::SQLite3)
pantopt_test(test_core_evaluation
  SOURCES batch_command_test.cpp command_evaluator_test.cpp command_limits_test.cpp
          local_executor_test.cpp run_lock_test.cpp slurm_executor_fake_test.cpp
  LIBS pantopt::core)
