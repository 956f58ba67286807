#include "pantopt/doe/campaign/detail/campaign_tables.hpp"

#include <algorithm>

#include "pantopt/core/number_text.hpp"

namespace pantopt::doe::campaign_file {

const std::vector<std::string>& refine_table_keys() {
  static const std::vector<std::string> keys = {"criterion", "tolerance_deg", "max_evaluations",
                                                "batch"};
  return keys;
}

void read_refine_table(const TomlTable& t, const TomlTable& problem_table,
                       const ProblemSpec& problem, const ExecutorSpec& executor,
                       RefinementSettings& refine) {
  const std::size_t speeds = problem.speeds_kmh.size();
  t.check_keys(refine_table_keys());
  if (const auto criterion = t.choice("criterion", refine_criterion_names()))
    refine.criterion = parse_refine_criterion(*criterion);
  const double width_deg = problem.angle_max_deg - problem.angle_min_deg;
  if (auto tolerance = t.number("tolerance_deg")) {
    if (!(*tolerance > 0.0))
      t.fail_at("tolerance_deg",
                "tolerance_deg must be positive, got " + format_compact(*tolerance));
    if (!(*tolerance < width_deg))
      t.fail_at("tolerance_deg", "tolerance_deg " + format_compact(*tolerance) +
                                     " is not below the width of [problem] angle_deg (" +
                                     format_compact(width_deg) +
                                     " deg): every angle would be within it of the answer");
    refine.tolerance_deg = *tolerance;
  } else if (!(refine.tolerance_deg < width_deg)) {
    problem_table.fail_at(
        "angle_deg", "the default [refine] tolerance_deg " + format_compact(refine.tolerance_deg) +
                         " is not below the width of angle_deg (" + format_compact(width_deg) +
                         " deg): set [refine] tolerance_deg below it");
  }
  // Default: RefinementSettings' budget for each speed of the campaign (one campaign over several
  // speeds needs the pairs that verify each of them).
  const int default_budget =
      std::min<int>(kMaxEvaluations, refine.max_evaluations * static_cast<int>(speeds));
  refine.max_evaluations = t.count("max_evaluations", 0, kMaxEvaluations, default_budget);
  // Default: one wave of max_parallel evaluations, each angle two of them (one per direction),
  // within the range an explicit batch has.
  refine.batch =
      t.count("batch", 1, kMaxBatch, std::clamp(executor.max_parallel / 2, 1, kMaxBatch));
}

}  // namespace pantopt::doe::campaign_file
