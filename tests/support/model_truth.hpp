// The built-in model's own answers, asked of the `pantopt` executable: the uplift at a point
// (`pantopt eval`) and the equal-uplift angle at a speed by bisection on U_down - U_up. The
// truth the end-to-end campaign and speed tests compare with.
//
//   CliWorkspace work;
//   const double truth_deg = model_equalisation_angle_deg(work, 350.0);  // about 4.75
#pragma once

#include <gtest/gtest.h>

#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/pantopt_process.hpp"

namespace pantopt::test_support {

// 17 significant digits: the command line carries the number exactly.
inline std::string exact_text(double value) {
  std::ostringstream text;
  text << std::setprecision(17) << value;
  return text.str();
}

inline double model_uplift_N(const CliWorkspace& work, double angle_deg,
                             const std::string& direction, double speed_kmh) {
  const CliResult r = work.run({"eval", "--angle", exact_text(angle_deg), "--direction", direction,
                                "--speed", exact_text(speed_kmh), "--json"});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  return nlohmann::json::parse(r.out).at("uplift_N").get<double>();
}

// Bisection on U_down - U_up over [0, 17] deg to 1e-4 deg.
inline double model_equalisation_angle_deg(const CliWorkspace& work, double speed_kmh) {
  auto mismatch_N = [&](double a) {
    return model_uplift_N(work, a, "downstream", speed_kmh) -
           model_uplift_N(work, a, "upstream", speed_kmh);
  };
  double lo = 0.0, hi = 17.0;
  const double at_lo = mismatch_N(lo);
  EXPECT_LT(at_lo * mismatch_N(hi), 0.0) << "no sign change of the mismatch over [0, 17] deg";
  while (hi - lo > 1e-4) {
    const double mid = 0.5 * (lo + hi);
    ((mismatch_N(mid) < 0.0) == (at_lo < 0.0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace pantopt::test_support
