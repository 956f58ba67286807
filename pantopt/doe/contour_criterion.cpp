#include "pantopt/doe/contour_criterion.hpp"

#include <cmath>

#include "pantopt/core/error.hpp"

namespace pantopt::doe {
namespace {

double normal_pdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI); }
double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

double expected_feasibility(double mean, double sd) {
  if (!(sd > 0.0)) return 0.0;
  const double eps = 2.0 * sd;
  const double z0 = -mean / sd, zm = (-eps - mean) / sd, zp = (eps - mean) / sd;
  return mean * (2.0 * normal_cdf(z0) - normal_cdf(zm) - normal_cdf(zp)) -
         sd * (2.0 * normal_pdf(z0) - normal_pdf(zm) - normal_pdf(zp)) +
         eps * (normal_cdf(zp) - normal_cdf(zm));
}

double contour_improvement(double mean, double sd, double alpha) {
  if (!(sd > 0.0)) return 0.0;
  const double eps = alpha * sd;
  const double u1 = (-eps - mean) / sd, u2 = (eps - mean) / sd;
  return (eps * eps - mean * mean - sd * sd) * (normal_cdf(u2) - normal_cdf(u1)) +
         sd * sd * (u2 * normal_pdf(u2) - u1 * normal_pdf(u1)) +
         2.0 * mean * sd * (normal_pdf(u2) - normal_pdf(u1));
}

const std::vector<std::string>& refine_criterion_names() {
  static const std::vector<std::string> names = {"expected-feasibility", "contour-improvement"};
  return names;
}

std::string to_string(RefineCriterion criterion) {
  return refine_criterion_names()[static_cast<std::size_t>(criterion)];
}

RefineCriterion parse_refine_criterion(const std::string& text) {
  const auto& names = refine_criterion_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (text == names[i]) return static_cast<RefineCriterion>(i);
  throw Error("unknown refinement criterion '" + text + "' (expected " + names[0] + " or " +
              names[1] + ")");
}

double contour_score(RefineCriterion criterion, double mean, double sd) {
  return criterion == RefineCriterion::expected_feasibility ? expected_feasibility(mean, sd)
                                                            : contour_improvement(mean, sd);
}

}  // namespace pantopt::doe
