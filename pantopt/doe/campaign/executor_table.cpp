#include <cctype>

#include "pantopt/core/number_text.hpp"
#include "pantopt/doe/campaign/detail/campaign_tables.hpp"

#include "pantopt/core/command_limits.hpp"
#include "pantopt/core/error.hpp"

namespace pantopt::doe::campaign_file {
namespace {

const std::vector<std::string> kSlurmKeys = {"partition",      "time_limit",     "cpus_per_job",
                                             "memory",         "sbatch_options", "poll_interval_s",
                                             "job_name_prefix"};

// "00:30:00", "1-12:00:00", "30" (minutes) or an integer of minutes: sbatch --time's text.
std::string read_time_limit(const TomlTable& t) {
  const toml::node* n = t.node("time_limit");
  if (const auto* minutes = n->as_integer()) {
    if (minutes->get() < 1)
      t.fail_at("time_limit",
                "time_limit must be at least 1 minute, got " + std::to_string(minutes->get()));
    return std::to_string(minutes->get());
  }
  const auto* text = n->as_string();
  if (!text)
    t.fail_at("time_limit",
              "time_limit must be a string such as \"00:30:00\" or an integer of "
              "minutes, got " +
                  type_name(*n));
  const std::string value = text->get();
  if (value.empty() || value.find_first_not_of("0123456789:-") != std::string::npos)
    t.fail_at("time_limit", "time_limit '" + value +
                                "' is not a Slurm time: write minutes (\"30\"), \"HH:MM:SS\" or "
                                "\"D-HH:MM:SS\"");
  return value;
}

std::string non_empty_string(const TomlTable& t, const std::string& key, const std::string& what) {
  const auto value = t.string(key);
  if (value && value->empty()) t.fail_at(key, key + " must not be empty (" + what + ")");
  return value.value_or("");
}

void read_slurm(const TomlTable& t, SlurmSettings& slurm) {
  slurm.partition = non_empty_string(t, "partition", "leave it out for the default partition");
  if (t.has("time_limit")) slurm.time_limit = read_time_limit(t);
  slurm.cpus_per_job = t.count("cpus_per_job", 1, slurm.cpus_per_job);
  slurm.memory = non_empty_string(t, "memory", "e.g. \"2G\"; leave it out for the default");
  if (!slurm.memory.empty() &&
      (slurm.memory.find_first_not_of("0123456789KMGTkmgt") != std::string::npos ||
       !std::isdigit(static_cast<unsigned char>(slurm.memory.front()))))
    t.fail_at("memory", "memory '" + slurm.memory +
                            "' is not a Slurm size: write a number with K, M, G or T (\"2G\")");
  if (t.has("sbatch_options")) {
    for (const toml::node& element : t.array("sbatch_options", "an array of strings")) {
      const auto* s = element.as_string();
      if (!s)
        t.fail(element.source(),
               "sbatch_options must be an array of strings, got an element that "
               "is " +
                   type_name(element));
      slurm.sbatch_options.push_back(s->get());
    }
  }
  if (auto interval = t.number("poll_interval_s")) {
    try {
      check_command_seconds("poll_interval_s", *interval, false);
    } catch (const Error& e) {
      t.fail_at("poll_interval_s", e.what());
    }
    slurm.poll_interval_s = *interval;
  }
  slurm.job_name_prefix =
      non_empty_string(t, "job_name_prefix", "jobs are named <prefix>-<point id>");
  if (slurm.job_name_prefix.empty()) slurm.job_name_prefix = "pantopt";
}

}  // namespace

const std::vector<std::string>& executor_table_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> all = {"kind", "max_parallel"};
    all.insert(all.end(), kSlurmKeys.begin(), kSlurmKeys.end());
    return all;
  }();
  return keys;
}

void read_executor_table(const TomlTable& t, ExecutorSpec& executor) {
  const std::string kind = t.choice("kind", {"local", "slurm"}).value_or("local");
  if (kind == "local") {
    for (const std::string& key : kSlurmKeys)
      if (t.has(key)) t.fail_at(key, key + " applies to kind = \"slurm\" only");
    t.check_keys({"kind", "max_parallel"});  // what a local executor takes, in messages
    executor.kind = ExecutorKind::local;
    executor.max_parallel = t.count("max_parallel", 1, executor.max_parallel);
    return;
  }
  t.check_keys(executor_table_keys());
  executor.kind = ExecutorKind::slurm;
  executor.max_parallel = t.count("max_parallel", 1, executor.max_parallel);
  read_slurm(t, executor.slurm);
  executor.slurm.max_parallel = executor.max_parallel;
}

}  // namespace pantopt::doe::campaign_file
