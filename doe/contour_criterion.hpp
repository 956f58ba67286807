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
//   double score = expected_feasibility(m_down - m_up, std::sqrt(s2_down + s2_up));
#pragma once

#include <string>

namespace pantopt::doe {

enum class ContourCriterion { expected_feasibility, contour_improvement };

// "expected-feasibility" | "contour-improvement"; throws pantopt::Error otherwise.
ContourCriterion parse_contour_criterion(const std::string& text);
std::string to_string(ContourCriterion criterion);

double expected_feasibility(double mean, double sd);
double contour_improvement(double mean, double sd, double alpha = 1.96);
double contour_score(ContourCriterion criterion, double mean, double sd);

}  // namespace pantopt::doe
