pantopt_test(test_store
  SOURCES results_store_test.cpp evaluation_csv_test.cpp crash_safety_test.cpp
  LIBS pantopt::core SQLite::SQLite3)
