#include "pantopt/doe/campaign/detail/campaign_tables.hpp"

#include "pantopt/core/command_evaluator.hpp"
#include "pantopt/core/command_limits.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"

namespace pantopt::doe::campaign_file {
namespace {

// The keys of kind = "command".
const std::vector<std::string> kCommandKeys = {"argv",         "direction_names", "timeout_s",
                                               "kill_grace_s", "retries",         "env",
                                               "result_file",  "geometry"};

}  // namespace

const std::vector<std::string>& evaluator_table_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> all = {
        "kind", "case", "parameters", "max_abs_uplift_N", "max_failure_fraction", "smoke_test"};
    all.insert(all.end(), kCommandKeys.begin(), kCommandKeys.end());
    return all;
  }();
  return keys;
}

namespace {

CommandSettings read_command(const TomlTable& t, const std::string& dir) {
  CommandSettings command;
  command.campaign_dir = dir;
  t.require("argv",
            "the command to run, an array of strings with placeholders such as "
            "{angle_deg}");
  const std::string expected = "an array of strings";
  for (const toml::node& element : t.array("argv", expected)) {
    const auto* s = element.as_string();
    if (!s)
      t.fail(element.source(),
             "argv must be " + expected + ", got an element that is " + type_name(element));
    command.argv.push_back(s->get());
  }
  if (command.argv.empty()) t.fail_at("argv", "argv must name a program (it is empty)");

  const TomlTable names = t.sub_table("direction_names");
  names.check_keys({"downstream", "upstream"});
  for (Direction d : kDirections) {
    if (auto name = names.string(to_string(d))) {
      if (name->empty()) names.fail_at(to_string(d), to_string(d) + " must not be empty");
      command.direction_names[index(d)] = *name;
    }
  }
  // {direction} is how the pipeline tells the directions apart.
  if (command.direction_names[0] == command.direction_names[1])
    t.fail_at("direction_names", "direction_names: downstream and upstream are both '" +
                                     command.direction_names[0] +
                                     "': {direction} would not tell the pipeline which one to run");

  // The rules of core/command_limits.hpp, with the key's line.
  const auto checked = [&t](const char* key, const auto& check) {
    try {
      check();
    } catch (const Error& e) {
      t.fail_at(key, e.what());
    }
  };
  if (auto timeout = t.number("timeout_s")) {
    checked("timeout_s", [&] { check_command_seconds("timeout_s", *timeout, false); });
    command.timeout_s = *timeout;
  }
  if (auto grace = t.number("kill_grace_s")) {
    checked("kill_grace_s", [&] { check_command_seconds("kill_grace_s", *grace, true); });
    command.kill_grace_s = *grace;
  }
  command.retries = t.count("retries", 0, kMaxRetries, command.retries);

  const TomlTable env = t.sub_table("env");
  if (env.present()) {
    for (const auto& [key, value] : *env.raw()) {
      const std::string name(key.str());
      const auto* s = value.as_string();
      if (!s)
        env.fail(value.source(),
                 name + " must be a string (quote numbers), got " + type_name(value));
      if (name.empty() || name.find('=') != std::string::npos)
        env.fail(key.source(), "'" + name + "' is not a valid environment variable name");
      command.env[name] = s->get();
    }
  }
  if (auto file = t.string("result_file")) {
    checked("result_file", [&] { check_result_file(*file); });
    command.result_file = *file;
  }

  try {
    CommandEvaluator check(command);  // placeholders are checked here, with the file's line
  } catch (const Error& e) {
    t.fail_at("argv", e.what());
  }
  return command;
}

}  // namespace

void read_evaluator_table(const TomlTable& t, const std::string& dir, EvaluatorSpec& evaluator) {
  t.check_keys(evaluator_table_keys());
  t.require("kind", "\"model\" or \"command\"");
  const std::string kind = *t.choice("kind", {"model", "command", "slurm"});
  if (auto limit = t.number("max_abs_uplift_N")) {
    try {
      check_max_abs_uplift(*limit);  // the ledger's rule (core/evaluation.hpp)
    } catch (const Error& e) {
      t.fail_at("max_abs_uplift_N", e.what());
    }
    evaluator.max_abs_uplift_N = *limit;
  }
  if (auto fraction = t.number("max_failure_fraction")) {
    if (!(*fraction >= 0.0 && *fraction <= 1.0))
      t.fail_at("max_failure_fraction",
                "max_failure_fraction must be between 0 and 1, got " + format_compact(*fraction));
    evaluator.max_failure_fraction = *fraction;
  }
  evaluator.smoke_test = t.boolean("smoke_test").value_or(evaluator.smoke_test);
  if (kind == "slurm")
    t.fail_at("kind",
              "kind \"slurm\" is an executor, not an evaluator: use kind = \"command\" here and "
              "[executor] kind = \"slurm\" to run its points as Slurm jobs");
  if (kind == "model") {
    evaluator.kind = EvaluatorKind::model;
    for (const std::string& key : kCommandKeys)
      if (t.has(key)) t.fail_at(key, key + " applies to kind = \"command\" only");
    evaluator.model_case = t.choice("case", {"paper"}).value_or(evaluator.model_case);
    if (auto parameters = t.string("parameters")) {
      if (parameters->empty()) t.fail_at("parameters", "parameters must name a file");
      evaluator.model_parameters = absolute_path(dir, *parameters);
    }
    return;
  }
  evaluator.kind = EvaluatorKind::command;
  for (const std::string key : {"case", "parameters"})
    if (t.has(key))
      t.fail_at(key, key + " applies to kind = \"model\" only (pass it to your command in argv)");
  evaluator.command = read_command(t, dir);
  if (auto geometry = t.string("geometry")) {
    if (geometry->empty()) t.fail_at("geometry", "geometry must name a pantograph geometry file");
    evaluator.geometry_path = absolute_path(dir, *geometry);
  }
}

}  // namespace pantopt::doe::campaign_file
