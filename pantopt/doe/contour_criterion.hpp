// Contour criteria: how much an evaluation at x is expected to teach about where a Gaussian
// process crosses a level (here the zero of the mismatch D = U_down - U_up).
//
// With D(x) ~ N(mean, sd^2) at a candidate x:
//  - expected_feasibility (Bichon et al. 2008, as in Dakota's EGRA), band eps = 2 sd:
//      E[max(eps - |D|, 0)]
//  - contour_improvement (Ranjan et al. 2008), band eps = alpha sd (alpha = 1.96):
//      E[max(eps^2 - D^2, 0)]
// Both are large where the zero is likely and uncertain, and vanish where D is known.
//
// Example:
//   #include <cmath>
//   const double m_down = 49.2, m_up = 48.6, s2_down = 0.3, s2_up = 0.2;  // N, N^2
//   double score = expected_feasibility(m_down - m_up, std::sqrt(s2_down + s2_up));
//   score = contour_score(RefineCriterion::contour_improvement, m_down - m_up, 0.7);
#pragma once

#include <string>
#include <vector>

namespace pantopt::doe {

// The refinement criterion a campaign maximises to choose its next angles.
enum class RefineCriterion { expected_feasibility, contour_improvement };
std::string to_string(RefineCriterion criterion);  // expected-feasibility | contour-improvement
// Every criterion's name, in enum order; parse_refine_criterion() throws pantopt::Error naming
// them.
const std::vector<std::string>& refine_criterion_names();
RefineCriterion parse_refine_criterion(const std::string& text);

double expected_feasibility(double mean, double sd);
double contour_improvement(double mean, double sd, double alpha = 1.96);
// The criterion named in a campaign file's [refine] table.
double contour_score(RefineCriterion criterion, double mean, double sd);

}  // namespace pantopt::doe
