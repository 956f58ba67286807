#include "pantopt/doe/campaign/detail/campaign_tables.hpp"

namespace pantopt::doe::campaign_file {

const std::vector<std::string>& executor_table_keys() {
  static const std::vector<std::string> keys = {"kind", "max_parallel"};
  return keys;
}

void read_executor_table(const TomlTable& t, ExecutorSpec& executor) {
  t.check_keys(executor_table_keys());
  const std::string kind = t.choice("kind", {"local", "slurm"}).value_or("local");
  if (kind == "slurm")
    t.fail_at("kind",
              "kind \"slurm\" is recognised but not supported by this build of pantopt; use "
              "\"local\"");
  executor.max_parallel = t.count("max_parallel", 1, executor.max_parallel);
}

}  // namespace pantopt::doe::campaign_file
