// Helpers for end-to-end tests of `pantopt run`: a smooth truth and a Python pipeline that
// evaluates it (with a hook for failures and delays), a campaign file written from a few settings,
// the pipeline's call log, `pantopt status --json` rows, and a pantopt run started in the
// background in its own process group (to SIGKILL it mid-campaign).
//
//   CliWorkspace work;
//   work.write("truth.py", pipeline_script("time.sleep(0.3)"));
//   CampaignText campaign;  // "truth" campaign, store truth.db, the pipeline above
//   work.write("truth.toml", campaign.text());
//   const json result = run_json(work, "truth.toml");
//   EXPECT_NEAR(result["angle_deg"].get<double>(), truth_root_deg(), 0.05);
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "support/pantopt_process.hpp"

namespace pantopt::test_support {

// The truth the pipeline evaluates: smooth, crossing once near 5.8 deg at about 133 N contact.
inline double truth_down_uplift_N(double angle_deg) {
  return 12.0 + 6.5 * angle_deg + 0.08 * angle_deg * angle_deg;
}
inline double truth_up_uplift_N(double angle_deg) {
  return 80.0 - 60.0 * std::tanh(angle_deg / 12.0);
}

// Bisection on down - up over [-17, 17] (increasing there) to 1e-9 deg.
inline double truth_root_deg() {
  double lo = -17.0, hi = 17.0;
  while (hi - lo > 1e-9) {
    const double mid = 0.5 * (lo + hi);
    (truth_down_uplift_N(mid) - truth_up_uplift_N(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// A Python pipeline: argv = ANGLE DIRECTION LOG. It appends "start ANGLE DIRECTION PID" to
// LOG, runs `hook` (Python statements at top level, with `angle` and `direction` defined: sleep,
// fail, print garbage...), then appends "done ..." and prints {"uplift_N": ...} of the truth.
inline std::string pipeline_script(const std::string& hook) {
  return "import json, math, os, sys, time\n"
         "angle_text, direction, log_path = sys.argv[1], sys.argv[2], sys.argv[3]\n"
         "angle = float(angle_text)\n"
         "def log(event):\n"
         "    with open(log_path, 'a') as f:\n"
         "        f.write('%s %s %s %d\\n' % (event, angle_text, direction, os.getpid()))\n"
         "log('start')\n" +
         hook +
         "\n"
         "if direction == 'down':\n"
         "    uplift = 12.0 + 6.5 * angle + 0.08 * angle ** 2\n"
         "else:\n"
         "    uplift = 80.0 - 60.0 * math.tanh(angle / 12.0)\n"
         "log('done')\n"
         "print(json.dumps({'uplift_N': uplift}))\n";
}

// A campaign file running {campaign_dir}/<script> with the pipeline's arguments.
struct CampaignText {
  std::string name = "truth";
  std::string script = "truth.py";
  std::string log = "calls.log";
  std::string speed_kmh = "350";
  std::string design_angles_deg = "[-17, 0, 17]";
  std::string extra_argv;  // appended to argv, e.g. ", \"--variant\""
  double timeout_s = 60.0;
  int max_parallel = 1;
  int max_evaluations = 30;

  std::string store() const { return name + ".db"; }
  std::string text() const {
    return "[campaign]\n"
           "name = \"" +
           name +
           "\"\n"
           "store = \"" +
           store() +
           "\"\n"
           "\n"
           "[problem]\n"
           "angle_deg = [-17.0, 17.0]\n"
           "speed_kmh = " +
           speed_kmh +
           "\n"
           "static_uplift_N = 80\n"
           "window_N = [110, 180]\n"
           "\n"
           "[evaluator]\n"
           "kind = \"command\"\n"
           "argv = [\"/usr/bin/python3\", \"{campaign_dir}/" +
           script + "\", \"{angle_deg}\", \"{direction}\", \"{campaign_dir}/" + log + "\"" +
           extra_argv +
           "]\n"
           "direction_names = { downstream = \"down\", upstream = \"up\" }\n"
           "timeout_s = " +
           std::to_string(timeout_s) +
           "\n"
           "kill_grace_s = 1\n"
           "\n"
           "[executor]\n"
           "kind = \"local\"\n"
           "max_parallel = " +
           std::to_string(max_parallel) +
           "\n"
           "\n"
           "[design]\n"
           "angles_deg = " +
           design_angles_deg +
           "\n"
           "\n"
           "[refine]\n"
           "tolerance_deg = 0.05\n"
           "max_evaluations = " +
           std::to_string(max_evaluations) + "\n";
  }
};

// `pantopt run FILE --json` in `work`; fails the test (and returns null) unless it exits 0.
inline nlohmann::json run_json(const CliWorkspace& work, const std::string& campaign_file) {
  const CliResult r = work.run({"run", campaign_file, "--json"});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  if (r.exit_status != 0) return nullptr;
  return nlohmann::json::parse(r.out);
}

// The rows of `campaign` in `pantopt status --store STORE --json`.
inline nlohmann::json status_rows(const CliWorkspace& work, const std::string& store,
                                  const std::string& campaign) {
  const CliResult r = work.run({"status", "--store", store, "--json"});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  const nlohmann::json status = nlohmann::json::parse(r.out);
  for (const auto& c : status.at("campaigns"))
    if (c.at("name") == campaign) return c.at("evaluations");
  ADD_FAILURE() << "no campaign '" << campaign << "' in " << store << ":\n" << r.out;
  return nlohmann::json::array();
}

// A point of one speed: angle in deg (exactly as stored: {angle_deg} reads back exactly) and
// canonical direction name.
using PointKey = std::pair<double, std::string>;

inline PointKey point_of_row(const nlohmann::json& status_row) {
  return {status_row.at("angle_deg").get<double>(), status_row.at("direction").get<std::string>()};
}

// One line of the pipeline's call log (lines are in the order they were written).
struct PipelineCall {
  std::string event;  // "start" or "done"
  double angle_deg = 0.0;
  std::string direction;  // "downstream" or "upstream"
  int pid = 0;
  PointKey point() const { return {angle_deg, direction}; }
};

inline std::vector<PipelineCall> read_calls(const std::string& log_file) {
  std::vector<PipelineCall> calls;
  for (const auto& line : split_lines(read_text(log_file))) {
    std::istringstream in(line);
    PipelineCall call;
    std::string angle, direction;
    if (!(in >> call.event >> angle >> direction >> call.pid)) continue;
    call.angle_deg = std::stod(angle);
    call.direction = direction == "down" ? "downstream" : "upstream";
    calls.push_back(call);
  }
  return calls;
}

// How many times each point was started.
inline std::map<PointKey, int> starts_by_point(const std::vector<PipelineCall>& calls) {
  std::map<PointKey, int> starts;
  for (const auto& call : calls)
    if (call.event == "start") ++starts[call.point()];
  return starts;
}

// pantopt ARGS... started in `dir` as the leader of its own process group, output to files there.
class BackgroundPantopt {
 public:
  BackgroundPantopt(const std::string& dir, std::vector<std::string> args) {
    args.insert(args.begin(), PANTOPT_EXE);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string out_file = dir + "/.background.stdout",
                      err_file = dir + "/.background.stderr";
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::setpgid(0, 0);
      const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0 || ::chdir(dir.c_str()) != 0 || ::dup2(out, 1) < 0 ||
          ::dup2(err, 2) < 0)
        ::_exit(127);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::setpgid(pid_, pid_);  // also here, so that the group exists before any kill
  }
  ~BackgroundPantopt() {
    if (pid_ > 0) kill_group_and_wait();
  }
  BackgroundPantopt(const BackgroundPantopt&) = delete;
  BackgroundPantopt& operator=(const BackgroundPantopt&) = delete;

  bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == 0) return true;
    exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    pid_ = -1;  // ended and reaped
    return false;
  }
  pid_t pid() const { return pid_; }
  // The exit code once running() returned false; -1 when it was killed by a signal or still runs.
  int exit_status() const { return exit_status_; }

  // SIGKILL to the whole process group, then reaps the leader.
  void kill_group_and_wait() {
    ::kill(-pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
  int exit_status_ = -1;
};

// Polls `ready` every 10 ms for up to `limit`; true when it held.
template <class Predicate>
bool wait_until(Predicate ready, std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return ready();
}

}  // namespace pantopt::test_support
