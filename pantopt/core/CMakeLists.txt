pantopt_layer(core
  SOURCES
    command_evaluator.cpp
    contact_window.cpp
    design_point.cpp
    did_you_mean.cpp
    direction.cpp
    evaluation.cpp
    evaluation_csv.cpp
    local_executor.cpp
    number_text.cpp
    process/json_result.cpp
    process/run_process.cpp
    results_store.cpp
    store/schema.cpp
    store/sqlite.cpp
  PRIVATE_DEPS SQLite::SQLite3 nlohmann_json::nlohmann_json Threads::Threads
)
