#include "pantopt/doe/campaign/detail/campaign_tables.hpp"

#include <cstdint>
#include <limits>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/number_text.hpp"

namespace pantopt::doe::campaign_file {

const std::vector<std::string>& design_table_keys() {
  static const std::vector<std::string> keys = {"kind", "angles_deg", "points", "seed"};
  return keys;
}

void read_design_table(const TomlTable& t, const ProblemSpec& problem, DesignSpec& design) {
  t.check_keys(design_table_keys());
  const std::string kind = t.choice("kind", {"explicit", "grid", "lhs", "sobol"})
                               .value_or(t.has("angles_deg") ? "explicit" : "grid");
  if (kind == "explicit") {
    design.kind = DesignKind::explicit_angles;
    t.require("angles_deg", "the initial baffle angles in degrees");
    for (const std::string key : {"points", "seed"})
      if (t.has(key))
        t.fail_at(key, key +
                           " applies to kind = \"grid\", \"lhs\" or \"sobol\"; angles_deg "
                           "lists the points");
    design.angles_deg = t.numbers("angles_deg", "an array of numbers (degrees)");
    if (design.angles_deg.empty()) t.fail_at("angles_deg", "angles_deg must not be empty");
    for (std::size_t i = 0; i < design.angles_deg.size(); ++i) {
      const double a = design.angles_deg[i];
      if (a < problem.angle_min_deg || a > problem.angle_max_deg)
        t.fail_at("angles_deg", "angles_deg: " + format_compact(a) + " is outside [problem] " +
                                    "angle_deg [" + format_compact(problem.angle_min_deg) + ", " +
                                    format_compact(problem.angle_max_deg) + "]");
      for (std::size_t j = 0; j < i; ++j)
        if (design.angles_deg[j] == a)
          t.fail_at("angles_deg", "angles_deg: " + format_compact(a) + " is given twice");
        else if (angle_key(design.angles_deg[j]) == angle_key(a))  // one point of the store
          t.fail_at("angles_deg", "angles_deg: " + format_round_trip(design.angles_deg[j]) +
                                      " and " + format_round_trip(a) +
                                      " are one point (the store tells angles apart to 1e-6 deg)");
    }
    return;
  }
  if (t.has("angles_deg"))
    t.fail_at("angles_deg", "angles_deg goes with kind = \"explicit\", not \"" + kind + "\"");
  design.kind = kind == "grid"  ? DesignKind::grid
                : kind == "lhs" ? DesignKind::lhs
                                : DesignKind::sobol;
  design.points = t.count("points", kind == "grid" ? 2 : 1, kMaxDesignPoints, design.points);
  if (t.has("seed") && kind != "lhs")
    t.fail_at("seed", "seed applies to kind = \"lhs\" only (\"" + kind + "\" is deterministic)");
  design.seed =
      static_cast<unsigned>(t.integer("seed", 0, std::int64_t{std::numeric_limits<unsigned>::max()})
                                .value_or(design.seed));
}

}  // namespace pantopt::doe::campaign_file
