#include "pantopt/core/slurm_executor.hpp"
#include "pantopt/core/command_limits.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "pantopt/core/process/run_process.hpp"

namespace pantopt {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// States after which Slurm runs the job no more.
bool is_final_state(const std::string& state) {
  static const std::set<std::string> final_states = {
      "COMPLETED", "FAILED",    "CANCELLED", "TIMEOUT", "OUT_OF_MEMORY", "NODE_FAIL",
      "PREEMPTED", "BOOT_FAIL", "DEADLINE",  "REVOKED", "SPECIAL_EXIT"};
  return final_states.count(state) > 0;
}

std::string trimmed(const std::string& text) {
  const std::size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r\n") + 1 - begin);
}

// The first line of a tool's stderr (or stdout), for messages.
std::string first_line(const std::string& text) {
  const std::string t = trimmed(text);
  return t.substr(0, t.find('\n'));
}

// KEY=VALUE of `scontrol show job ID -o` (values end at the next space).
std::string field(const std::string& line, const std::string& key) {
  const std::string wanted = key + "=";
  std::size_t at = 0;
  while ((at = line.find(wanted, at)) != std::string::npos) {
    if (at == 0 || line[at - 1] == ' ') {
      const std::size_t begin = at + wanted.size();
      const std::size_t end = line.find_first_of(" \n", begin);
      return line.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    }
    at += wanted.size();
  }
  return {};
}

// <run_dir>/slurm-jobs.txt: one "attempt job-id" line per submission of the point.
fs::path job_list_path(const EvaluationJob& job) {
  return fs::path(job.context.run_dir) / "slurm-jobs.txt";
}

// The latest attempt listed for the point whose first job is `first_id`: {1, first_id} when the
// list is missing or belongs to another submission of the point (an earlier run's); attempt 0
// when pantopt cancelled the point's job itself (the line "0 job-id" that cancel() adds).
std::pair<int, std::string> latest_attempt(const EvaluationJob& job, const std::string& first_id) {
  std::ifstream in(job_list_path(job));
  int attempt = 0;
  std::string id;
  std::pair<int, std::string> latest{1, first_id};
  bool first = true;
  while (in >> attempt >> id) {
    if (first && (attempt != 1 || id != first_id)) break;
    first = false;
    latest = {attempt, id};
    if (attempt == 0) break;
  }
  return latest;
}

// Adds `line` to the point's slurm-jobs.txt (a new list for its first attempt), written without
// following a symlink there. The list only helps a later run follow the point's latest job: a
// failure to write it must not fail a job that Slurm already has.
void record_job(const EvaluationJob& job, const std::string& line, bool new_list) {
  std::string text;
  if (!new_list) {
    std::ifstream in(job_list_path(job));
    std::stringstream old;
    old << in.rdbuf();
    text = old.str();
  }
  try {
    write_own_file(job_list_path(job).string(), text + line + "\n");
  } catch (const Error&) {
  }
}

std::string join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string out;
  for (const std::string& part : parts) out += (out.empty() ? "" : separator) + part;
  return out;
}

}  // namespace

// A temporary folder of its own, removed with it.
class ScratchFolder {
 public:
  ScratchFolder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/pantopt-sbatch-XXXXXX";
    if (!::mkdtemp(pattern.data()))
      throw Error("slurm: cannot create a temporary folder (" + pattern + ")");
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

SlurmTool run_slurm_tool(const std::vector<std::string>& argv, const std::string& scratch_dir) {
  ProcessRequest request;
  request.argv = argv;
  request.working_dir = scratch_dir;
  request.stdout_path = scratch_dir + "/out.txt";
  request.stderr_path = scratch_dir + "/err.txt";
  request.timeout_s = 120.0;
  request.kill_grace_s = 5.0;
  const ProcessOutcome outcome = run_process(request);
  SlurmTool tool;
  tool.out = read_file_tail(request.stdout_path, 1 << 20).text;
  tool.err = read_file_tail(request.stderr_path, 64 * 1024).text;
  if (outcome.end == ProcessEnd::exited) {
    tool.ran = true;
    tool.exit_code = outcome.exit_code;
  } else if (outcome.end == ProcessEnd::not_started) {
    tool.err = outcome.error;
  } else {
    tool.err = argv.front() + " did not finish in 120 s (or was killed)";
  }
  return tool;
}

std::map<std::string, std::string> slurm_queue_states(const std::vector<std::string>& job_ids) {
  std::map<std::string, std::string> states;
  if (job_ids.empty()) return states;
  const ScratchFolder scratch;
  const SlurmTool queue =
      run_slurm_tool({"squeue", "-h", "-j", join(job_ids, ","), "-o", "%i %T"}, scratch.path());
  std::istringstream lines(queue.out);
  std::string id;
  std::string state;
  while (lines >> id >> state) states[id] = state;
  return states;
}

std::string slurm_job_script(const PreparedCommand& command, const std::string& title) {
  std::string comment = title;
  std::replace(comment.begin(), comment.end(), '\n', ' ');
  std::string script = "#!/bin/sh\n# pantopt: " + comment +
                       "\n# Every word below is single-quoted: the arguments reach the program "
                       "as they are.\n";
  script += "cd " + shell_single_quoted(command.working_dir) + " || exit 1\n";
  script += "exec";
  if (!command.env.empty()) {
    script += " /usr/bin/env --";
    for (const auto& [name, value] : command.env)
      script += " " + shell_single_quoted(name + "=" + value);
  }
  for (const std::string& arg : command.argv) script += " " + shell_single_quoted(arg);
  return script + "\n";
}

SlurmExecutor::SlurmExecutor(SlurmSettings settings, const BatchCommand& command)
    : settings_(std::move(settings)), command_(command) {
  if (settings_.max_parallel < 1)
    throw Error("slurm executor: max_parallel must be 1 or more, got " +
                std::to_string(settings_.max_parallel));
  if (settings_.cpus_per_job < 1)
    throw Error("slurm executor: cpus_per_job must be 1 or more, got " +
                std::to_string(settings_.cpus_per_job));
  try {
    check_command_seconds("poll_interval_s", settings_.poll_interval_s, false);
  } catch (const Error& e) {
    throw Error(std::string("slurm executor: ") + e.what());
  }
  scratch_ = std::make_unique<ScratchFolder>();
}

SlurmExecutor::~SlurmExecutor() = default;

SlurmTool SlurmExecutor::run_tool(const std::vector<std::string>& argv) const {
  return run_slurm_tool(argv, scratch_->path());
}

void SlurmExecutor::check_stop() const {
  if (batch_stop_requested())
    throw BatchInterrupted("interrupted: stopped following the Slurm jobs");
}

std::string SlurmExecutor::submit(const Evaluator& /*evaluator*/, const EvaluationJob& job) {
  check_stop();
  return submit_attempt(job, 1, "", utc_now_iso8601());
}

std::string SlurmExecutor::submit_attempt(const EvaluationJob& job, int attempt,
                                          std::string point_job_id, std::string started_at) {
  const PreparedCommand command = command_.prepare(job.point, job.context, attempt);
  const std::string script_path = (fs::path(command.working_dir) / "job.sh").string();
  try {  // never through a symlink at job.sh
    write_own_file(script_path, slurm_job_script(command, job.point.describe() + " (" +
                                                              job.context.point_id + ")"));
  } catch (const Error& e) {
    throw Error(std::string("slurm executor: cannot write the job script: ") + e.what());
  }
  ::chmod(script_path.c_str(), 0755);
  const bool hold = in_flight() >= settings_.max_parallel;
  std::vector<std::string> argv = {
      "sbatch",
      "--parsable",
      "--chdir=" + command.working_dir,
      "--output=" + command.stdout_path,
      "--error=" + command.stderr_path,
      "--job-name=" + settings_.job_name_prefix + "-" + job.context.point_id,
      "--cpus-per-task=" + std::to_string(settings_.cpus_per_job)};
  if (!settings_.partition.empty()) argv.push_back("--partition=" + settings_.partition);
  if (!settings_.time_limit.empty()) argv.push_back("--time=" + settings_.time_limit);
  if (!settings_.memory.empty()) argv.push_back("--mem=" + settings_.memory);
  argv.insert(argv.end(), settings_.sbatch_options.begin(), settings_.sbatch_options.end());
  if (hold) argv.push_back("--hold");
  argv.push_back(script_path);
  const SlurmTool tool = run_tool(argv);
  const std::string id = trimmed(tool.out.substr(0, tool.out.find(';')));
  const bool numeric = !id.empty() && id.find_first_not_of("0123456789_") == std::string::npos;
  if (!tool.ran || tool.exit_code != 0 || !numeric)
    throw Error("slurm executor: sbatch failed for " + job.point.describe() + ": " +
                (first_line(tool.err).empty() ? "exit code " + std::to_string(tool.exit_code) +
                                                    ", output '" + first_line(tool.out) + "'"
                                              : first_line(tool.err)) +
                " (command: " + join(argv, " ") + ")");
  if (point_job_id.empty()) point_job_id = id;
  jobs_[id] = {job, std::move(started_at), attempt, point_job_id};
  if (hold) held_.push_back(id);
  record_job(job, std::to_string(attempt) + " " + id, attempt == 1);
  return id;
}

std::map<std::string, SlurmExecutor::Tracked>::iterator SlurmExecutor::find_point(
    const std::string& point_job_id) {
  return std::find_if(jobs_.begin(), jobs_.end(),
                      [&](const auto& entry) { return entry.second.point_job_id == point_job_id; });
}

void SlurmExecutor::release_held() {
  while (!held_.empty() && in_flight() < settings_.max_parallel) {
    const std::string id = held_.front();
    const SlurmTool tool = run_tool({"scontrol", "release", id});
    // Not released (the controller did not answer, or the job ended meanwhile, which the next
    // query sees): kept held, tried again at the next poll.
    if (!tool.ran || tool.exit_code != 0) break;
    held_.pop_front();
  }
}

std::vector<FinishedJob> SlurmExecutor::query() {
  std::vector<std::string> ids;
  for (const auto& entry : jobs_) ids.push_back(entry.first);
  std::map<std::string, std::string> queue_state;
  const SlurmTool queue = run_tool({"squeue", "-h", "-j", join(ids, ","), "-o", "%i %T"});
  if (queue.ran && queue.exit_code == 0) {
    std::istringstream lines(queue.out);
    std::string id;
    std::string state;
    while (lines >> id >> state) queue_state[id] = state;
  }
  std::vector<FinishedJob> finished;
  for (const std::string& id : ids) {
    const auto in_queue = queue_state.find(id);
    if (in_queue != queue_state.end() && !is_final_state(in_queue->second)) continue;
    const Tracked tracked = jobs_.at(id);
    FinishedRun run;
    run.started_at = tracked.started_at;
    run.attempt = tracked.attempt;
    run.attempts = command_.attempts();
    bool retryable = true;  // a job someone cancelled (scancel) was stopped on purpose: not retried
    const SlurmTool show = run_tool({"scontrol", "show", "job", id, "-o"});
    if (show.ran && show.exit_code == 0) {
      const std::string state = field(show.out, "JobState");
      if (!is_final_state(state)) continue;  // squeue had not seen it yet, or it is completing
      retryable = state != "CANCELLED";
      if (state != "COMPLETED") {
        const std::string last =
            last_line_of_file((fs::path(tracked.job.context.run_dir) / "stderr.txt").string());
        run.failure = "Slurm job " + id + " ended " + state + " (reason " +
                      field(show.out, "Reason") + ", exit code " + field(show.out, "ExitCode") +
                      ")" + (last.empty() ? "" : ": " + last);
      }
    } else if (show.err.find("Invalid job id") != std::string::npos) {
      // Purged (older than MinJobAge) or never there: read what it left, if anything.
      if (!fs::exists(fs::path(tracked.job.context.run_dir) / "stdout.txt"))
        run.failure = "Slurm job " + id +
                      " lost: neither squeue nor scontrol knows it, and it wrote no stdout.txt";
    } else {
      continue;  // the controller did not answer: ask again at the next poll
    }
    Evaluation evaluation = command_.finish(tracked.job.point, tracked.job.context, run);
    if (evaluation.run_dir.empty()) evaluation.run_dir = tracked.job.context.run_dir;
    const bool retry =
        evaluation.status != EvaluationStatus::ok && retryable && run.attempt < run.attempts;
    // Stopping: a point with attempts left stays tracked (and pending in the store); the next run
    // re-attaches to this failed attempt and retries it.
    if (retry && batch_stop_requested()) continue;
    jobs_.erase(id);
    held_.erase(std::remove(held_.begin(), held_.end(), id), held_.end());
    if (retry) {
      try {
        submit_attempt(tracked.job, run.attempt + 1, tracked.point_job_id, tracked.started_at);
        continue;  // reported when the next attempt ends
      } catch (const Error& e) {
        evaluation.message += "; not retried: " + std::string(e.what());
      }
    }
    finished.push_back({tracked.point_job_id, std::move(evaluation)});
  }
  return finished;
}

std::vector<FinishedJob> SlurmExecutor::poll(std::chrono::milliseconds wait) {
  const auto deadline = Clock::now() + wait;
  const auto interval = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(settings_.poll_interval_s));
  for (;;) {
    check_stop();
    if (jobs_.empty()) return {};
    const auto now = Clock::now();
    if (now >= next_query_) {
      next_query_ = now + interval;
      std::vector<FinishedJob> finished = query();
      release_held();
      if (!finished.empty()) return finished;
    }
    if (Clock::now() >= deadline) return {};
    // Sleep in short slices, so that a stop request is seen at once.
    const auto until = std::min(next_query_, deadline);
    while (Clock::now() < until && !batch_stop_requested())
      std::this_thread::sleep_for(
          std::min<Clock::duration>(std::chrono::milliseconds(50), until - Clock::now()));
  }
}

bool SlurmExecutor::cancel(const std::string& job_id) {
  const auto tracked = find_point(job_id);
  if (tracked == jobs_.end()) return true;  // not followed (any more): poll() never reports it
  const std::string slurm_id = tracked->first;
  const bool leave_running = batch_stop_requested() && !settings_.cancel_on_stop;
  if (!leave_running) {
    const SlurmTool tool = run_tool({"scancel", slurm_id});
    if (!tool.ran || tool.exit_code != 0) return false;
    record_job(tracked->second.job, "0 " + slurm_id, false);
  }
  jobs_.erase(slurm_id);
  held_.erase(std::remove(held_.begin(), held_.end(), slurm_id), held_.end());
  return true;
}

bool SlurmExecutor::reattach(const std::string& point_job_id, const EvaluationJob& job) {
  if (point_job_id.empty() || point_job_id.find_first_not_of("0123456789_") != std::string::npos)
    return false;  // not a Slurm job id (e.g. "local-3" of a LocalExecutor)
  const auto [attempt, job_id] = latest_attempt(job, point_job_id);
  if (attempt == 0) return false;  // cancelled by pantopt (--cancel-on-exit): the point runs again
  bool known = false;
  bool held = false;
  const SlurmTool queue = run_tool({"squeue", "-h", "-j", job_id, "-o", "%i %T %r"});
  if (queue.ran && queue.exit_code == 0) {
    std::istringstream lines(queue.out);
    std::string id;
    std::string state;
    std::string reason;
    while (lines >> id >> state >> reason)
      if (id == job_id) {
        known = true;
        held = state == "PENDING" && reason.find("Held") != std::string::npos;
      }
  }
  if (!known) {
    const SlurmTool show = run_tool({"scontrol", "show", "job", job_id, "-o"});
    known = show.ran && show.exit_code == 0 && !field(show.out, "JobState").empty();
  }
  if (!known) known = fs::exists(fs::path(job.context.run_dir) / "stdout.txt");
  if (!known) return false;
  jobs_[job_id] = {job, utc_now_iso8601(), attempt, point_job_id};
  if (held) held_.push_back(job_id);
  return true;
}

}  // namespace pantopt
