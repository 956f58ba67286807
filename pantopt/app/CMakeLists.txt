pantopt_layer(app
  SOURCES
    campaign_progress.cpp
    campaign_report.cpp
    cli.cpp
    command_calibrate.cpp
    command_eval.cpp
    command_export.cpp
    command_fit.cpp
    command_import.cpp
    command_mbs.cpp
    command_optimize.cpp
    command_predict.cpp
    command_report.cpp
    command_run.cpp
    command_status.cpp
    command_sweep.cpp
    evaluation_json.cpp
    fit_summary_json.cpp
    json_format.cpp
    number_checks.cpp
    optimum_report.cpp
    output_file.cpp
    report_content.cpp
    report_gnuplot.cpp
    report_html.cpp
    speed_answer.cpp
    stored_study.cpp
  # app's printers and validators expose nlohmann::json and CLI11 in their headers.
  PUBLIC_DEPS pantopt::doe pantopt::optimize pantopt::surrogate pantopt::pantograph pantopt::core
              CLI11::CLI11 nlohmann_json::nlohmann_json
)
add_executable(pantopt main.cpp)
# Ceres::ceres for glog, whose log level main() sets (Ceres logs through it).
target_link_libraries(pantopt PRIVATE pantopt::app pantopt_warnings Ceres::ceres)
