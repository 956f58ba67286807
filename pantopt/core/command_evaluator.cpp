#include "pantopt/core/command_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "pantopt/core/command_limits.hpp"
#include "pantopt/core/did_you_mean.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/process/json_result.hpp"
#include "pantopt/core/process/run_process.hpp"

namespace pantopt {
namespace {

namespace fs = std::filesystem;
using Values = std::map<std::string, std::string>;

// Replaces {name} by values.at(name); {{ and }} are literal braces. `where` names the text in
// errors.
std::string expand(const std::string& text, const Values& values, const std::string& where) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c) {
      out += c;
      ++i;
      continue;
    }
    if (c == '}')
      throw Error(where + " '" + text + "': unmatched '}' (write '}}' for a literal brace)");
    if (c != '{') {
      out += c;
      continue;
    }
    const std::size_t close = text.find('}', i + 1);
    if (close == std::string::npos)
      throw Error(where + " '" + text + "': unmatched '{' (write '{{' for a literal brace)");
    const std::string name = text.substr(i + 1, close - i - 1);
    const auto it = values.find(name);
    if (it == values.end())
      throw Error(where + " '" + text + "': unknown placeholder {" + name + "}" +
                  name_hint(name, command_placeholders()));
    out += it->second;
    i = close;
  }
  return out;
}

Values placeholder_values(const CommandSettings& settings, const DesignPoint& point,
                          const EvaluationContext& context) {
  return {{"angle_deg", point.angle_deg ? format_command_number(*point.angle_deg) : "none"},
          {"direction", settings.direction_names[index(point.direction)]},
          {"speed_kmh", format_command_number(point.speed_kmh)},
          {"run_dir", context.run_dir},
          {"point_id", context.point_id},
          {"campaign_dir", settings.campaign_dir}};
}

std::map<std::string, std::string> expand_env(const CommandSettings& settings,
                                              const Values& values) {
  std::map<std::string, std::string> env;
  for (const auto& [name, value] : settings.env)
    env[name] = expand(value, values, "command env " + name);
  return env;
}

std::string signal_name(int sig) {
  const char* description = strsignal(sig);
  return "signal " + std::to_string(sig) +
         (description ? " (" + std::string(description) + ")" : "");
}

std::string shell_quoted(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& arg : argv) {
    if (!line.empty()) line += ' ';
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789_-+=/.,:@%") == std::string::npos;
    line += plain ? arg : shell_single_quoted(arg);
  }
  return line;
}

// Keeps an earlier attempt's output as NAME.attemptN.txt.
void keep_attempt_output(const fs::path& run_dir, int attempt) {
  for (const char* stem : {"stdout", "stderr"}) {
    const fs::path from = run_dir / (std::string(stem) + ".txt");
    std::error_code ignored;
    if (fs::exists(from, ignored))
      fs::rename(from,
                 run_dir / (std::string(stem) + ".attempt" + std::to_string(attempt) + ".txt"),
                 ignored);
  }
}

// The result of a finished run in `run_dir` (its stdout.txt, or result_file) into `evaluation`;
// the failure reason, empty on success.
std::string read_result(const CommandSettings& settings, const fs::path& run_dir,
                        Evaluation& evaluation) {
  if (settings.result_file.empty()) {
    const FileText out = read_file_tail((run_dir / "stdout.txt").string(), kMaxResultBytes);
    if (!out.found)
      return "the captured stdout.txt is missing from the run directory (did the pipeline remove "
             "it, or its run directory?)";
    if (!out.problem.empty()) return "the captured stdout.txt " + out.problem;
    return read_stdout_result(out.text, evaluation);
  }
  const std::string& name = settings.result_file;
  const FileText result = read_regular_file(run_dir.string(), name, kMaxResultBytes);
  if (!result.found) return "result file '" + name + "' was not written";
  if (!result.problem.empty()) return "result file '" + name + "' " + result.problem;
  return read_file_result(result.text, name, evaluation);
}

}  // namespace

const char* const kProcessFileName = "pantopt-process.txt";

const std::vector<std::string>& command_placeholders() {
  static const std::vector<std::string> names = {"angle_deg", "direction", "speed_kmh",
                                                 "run_dir",   "point_id",  "campaign_dir"};
  return names;
}

std::string command_fingerprint(const CommandSettings& settings) {
  const nlohmann::json argv = settings.argv;
  return "command:argv=" + argv.dump() + ";directions=downstream:" + settings.direction_names[0] +
         ",upstream:" + settings.direction_names[1] + ";result_file=" + settings.result_file;
}

CommandEvaluator::CommandEvaluator(CommandSettings settings) : settings_(std::move(settings)) {
  if (settings_.argv.empty()) throw Error("command evaluator: argv is empty (name a program)");
  for (const std::string& name : settings_.direction_names)
    if (name.empty()) throw Error("command evaluator: a direction name is empty");
  try {
    check_command_seconds("timeout_s", settings_.timeout_s, false);
    check_command_seconds("kill_grace_s", settings_.kill_grace_s, true);
    if (!settings_.result_file.empty()) check_result_file(settings_.result_file);
  } catch (const Error& e) {
    throw Error(std::string("command evaluator: ") + e.what());
  }
  if (settings_.retries < 0)
    throw Error("command evaluator: retries must be zero or more, got " +
                std::to_string(settings_.retries));
  // Expanding once with stand-in values finds every unknown placeholder now, not at the first run.
  const DesignPoint example{0.0, Direction::downstream, 350.0};
  expand_argv(example, {"run", "p"});
  expand_env(settings_, placeholder_values(settings_, example, {"run", "p"}));
}

std::string CommandEvaluator::fingerprint() const { return command_fingerprint(settings_); }

std::string CommandEvaluator::program_problem() const {
  // Only what is the same for every point can be checked before any point runs.
  const auto per_point = [](const std::string& arg) {
    for (const char* name :
         {"{angle_deg}", "{direction}", "{speed_kmh}", "{run_dir}", "{point_id}"})
      if (arg.find(name) != std::string::npos) return true;
    return false;
  };
  const DesignPoint example{0.0, Direction::downstream, 350.0};
  const std::vector<std::string> argv = expand_argv(example, {"run", "p"});
  const auto env = expand_env(settings_, placeholder_values(settings_, example, {"run", "p"}));
  const std::string& name = argv.front();
  if (per_point(settings_.argv.front()) || (name.find('/') != std::string::npos && name[0] != '/'))
    return {};
  std::string error;
  const std::string program = find_program(name, env, error);
  if (program.empty()) return "argv[0]: " + error;
  static const std::vector<std::string> interpreters = {
      "sh", "bash", "dash", "zsh", "perl", "ruby", "Rscript", "julia", "node", "tclsh"};
  const std::string base = fs::path(program).filename().string();
  const bool interpreter =
      base.rfind("python", 0) == 0 ||
      std::find(interpreters.begin(), interpreters.end(), base) != interpreters.end();
  if (interpreter && argv.size() > 1 && !per_point(settings_.argv[1]) && !argv[1].empty() &&
      argv[1][0] == '/' && !fs::exists(argv[1]))
    return "argv[1]: the script '" + argv[1] + "' that " + base + " should run does not exist";
  return {};
}

std::string CommandEvaluator::point_input_problem(bool several_speeds) const {
  // Each placeholder expanded to a marker of its own name: the markers left show which are used.
  Values markers;
  for (const std::string& name : command_placeholders()) markers[name] = "\x01" + name + "\x02";
  std::string expanded;
  for (const std::string& arg : settings_.argv) expanded += expand(arg, markers, "command argv");
  for (const auto& [name, value] : expand_env(settings_, markers)) expanded += value;
  const auto used = [&](const std::string& name) {
    return expanded.find(markers.at(name)) != std::string::npos;
  };
  if (used("point_id") || used("run_dir")) return {};
  // (placeholder, an argument passing it)
  std::vector<std::pair<std::string, std::string>> missing;
  if (!used("angle_deg")) missing.emplace_back("{angle_deg}", "--angle={angle_deg}");
  if (!used("direction")) missing.emplace_back("{direction}", "--direction={direction}");
  if (several_speeds && !used("speed_kmh"))
    missing.emplace_back("{speed_kmh}", "--speed={speed_kmh}");
  if (missing.empty()) return {};
  std::string list;
  for (std::size_t i = 0; i < missing.size(); ++i)
    list += (i == 0 ? "" : i + 1 == missing.size() ? " or " : ", ") + missing[i].first;
  return "neither argv nor env passes " + list +
         " to the program, so every point would run the same command and return the same "
         "uplift; add it to argv (e.g. \"" +
         missing.front().second +
         "\") or to an env value ({point_id} or {run_dir} name the whole point, for a pipeline "
         "that reads it from there)";
}

std::vector<std::string> CommandEvaluator::expand_argv(const DesignPoint& point,
                                                       const EvaluationContext& context) const {
  const Values values = placeholder_values(settings_, point, context);
  std::vector<std::string> argv;
  for (std::size_t i = 0; i < settings_.argv.size(); ++i)
    argv.push_back(expand(settings_.argv[i], values, "command argv[" + std::to_string(i) + "]"));
  return argv;
}

PreparedCommand CommandEvaluator::prepare(const DesignPoint& point,
                                          const EvaluationContext& context, int attempt) const {
  if (context.run_dir.empty())
    throw Error("command evaluator: no run directory given for " + point.describe());
  const fs::path run_dir = context.run_dir;
  std::error_code error;
  fs::create_directories(run_dir, error);
  if (error)
    throw Error("command evaluator: cannot create run directory '" + context.run_dir +
                "': " + error.message());
  PreparedCommand command;
  command.argv = expand_argv(point, context);
  command.env = expand_env(settings_, placeholder_values(settings_, point, context));
  command.working_dir = context.run_dir;
  command.stdout_path = (run_dir / "stdout.txt").string();
  command.stderr_path = (run_dir / "stderr.txt").string();
  std::error_code ignored;
  if (attempt > 1) {
    keep_attempt_output(run_dir, attempt - 1);
  } else {
    fs::remove(command.stdout_path, ignored);
    fs::remove(command.stderr_path, ignored);
  }
  // The run directory outlives attempts and reruns: a result file left by an earlier one must not
  // pass for this one's.
  if (!settings_.result_file.empty()) remove_run_file(context.run_dir, settings_.result_file);
  write_own_file((run_dir / "command.txt").string(), shell_quoted(command.argv) + "\n");
  return command;
}

Evaluation CommandEvaluator::finish(const DesignPoint& point, const EvaluationContext& context,
                                    const FinishedRun& run) const {
  const fs::path run_dir = context.run_dir;
  Evaluation e;
  e.point = point;
  e.source = "command";
  e.run_dir = context.run_dir;
  e.attempt = run.attempt;
  e.started_at = run.started_at.empty() ? utc_now_iso8601() : run.started_at;
  std::string reason = run.failure;
  if (reason.empty()) reason = read_result(settings_, run_dir, e);
  e.finished_at = utc_now_iso8601();
  if (reason.empty()) {
    e.status = EvaluationStatus::ok;
    return e;
  }
  e.status = EvaluationStatus::failed;
  e.uplift_N.reset();
  e.message = reason + (run.attempts > 1 ? " (attempt " + std::to_string(run.attempt) + " of " +
                                               std::to_string(run.attempts) + ")"
                                         : "");
  return e;
}

Evaluation CommandEvaluator::evaluate(const DesignPoint& point,
                                      const EvaluationContext& context) const {
  const int attempts = this->attempts();
  const std::string started_at = utc_now_iso8601();
  Evaluation result;
  for (int attempt = 1; attempt <= attempts; ++attempt) {
    const PreparedCommand command = prepare(point, context, attempt);
    ProcessRequest request;
    request.argv = command.argv;
    request.working_dir = command.working_dir;
    request.stdout_path = command.stdout_path;
    request.stderr_path = command.stderr_path;
    request.extra_env = command.env;
    request.timeout_s = settings_.timeout_s;
    request.kill_grace_s = settings_.kill_grace_s;
    request.stop_on_interrupt = true;
    request.process_file = (fs::path(context.run_dir) / kProcessFileName).string();
    const ProcessOutcome outcome = run_process(request);
    FinishedRun run;
    run.attempt = attempt;
    run.attempts = attempts;
    run.started_at = started_at;
    switch (outcome.end) {
      case ProcessEnd::not_started:
        run.failure = "could not start the command: " + outcome.error;
        break;
      case ProcessEnd::timed_out:
        run.failure = "timed out after " + format_compact(settings_.timeout_s) +
                      " s (process group terminated)";
        break;
      case ProcessEnd::signalled:
        run.failure = "killed by " + signal_name(outcome.signal);
        break;
      case ProcessEnd::interrupted:  // pantopt is stopping: no retry; the row stays pending
        run.failure = "interrupted (pantopt was asked to stop; process group terminated)";
        return finish(point, context, run);
      case ProcessEnd::exited:
        if (outcome.exit_code != 0) {
          const std::string last = last_line_of_file(request.stderr_path);
          run.failure = "exit code " + std::to_string(outcome.exit_code) +
                        (last.empty() ? " (stderr is empty)" : ": " + last);
        }
        break;
    }
    result = finish(point, context, run);
    if (result.status == EvaluationStatus::ok) return result;
  }
  return result;
}

}  // namespace pantopt
