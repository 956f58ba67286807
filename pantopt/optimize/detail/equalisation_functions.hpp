// EqualisationFunctions (private to pantopt::optimize): the objective, constraints and their exact
// derivatives of the equalisation problem at one angle, computed from the two surrogates. Free of
// Ipopt, so the derivatives can be tested on their own.
//
//   EqualisationFunctions f(problem, model_down, model_up);
//   AngleState s = f.at(4.75);          // one predict() per direction
//   double D = s.mismatch_N();          // m_down - m_up
//   double v = f.violation_N(s);        // largest window violation, 0 when inside
//   double lo = f.lower_contact_N(s, kDown);   // contact - K sd (problem.robust_k = K)
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "pantopt/optimize/equalisation.hpp"

namespace pantopt::optimize::detail {

// Index 0 = downstream, 1 = upstream (pantopt::index(Direction)).
inline constexpr int kDown = 0;
inline constexpr int kUp = 1;

// A contact force counts as inside the window up to this much outside it.
inline constexpr double kFeasibilityToleranceN = 1e-6;

// Below this predictive sd (N) the derivative of the sd is taken as 0 (d s/dx = (d s^2/dx) / 2s).
inline constexpr double kSdFloorN = 1e-9;

struct DirectionState {
  double uplift_N = 0.0;
  double uplift_variance_N2 = 0.0;
  double uplift_gradient_N_per_deg = 0.0;
  double uplift_variance_gradient_N2_per_deg = 0.0;  // 0 where the variance is clamped at 0

  double uplift_sd_N() const { return std::sqrt(uplift_variance_N2); }
  double uplift_sd_gradient_N_per_deg() const {
    const double sd = uplift_sd_N();
    return sd < kSdFloorN ? 0.0 : uplift_variance_gradient_N2_per_deg / (2.0 * sd);
  }
};

struct AngleState {
  double angle_deg = 0.0;
  std::array<DirectionState, 2> direction;

  double mismatch_N() const { return direction[kDown].uplift_N - direction[kUp].uplift_N; }
  double mismatch_gradient_N_per_deg() const {
    return direction[kDown].uplift_gradient_N_per_deg - direction[kUp].uplift_gradient_N_per_deg;
  }
  // (m_down - m_up)^2 and its derivative in the angle.
  double objective_N2() const { return mismatch_N() * mismatch_N(); }
  double objective_gradient_N2_per_deg() const {
    return 2.0 * mismatch_N() * mismatch_gradient_N_per_deg();
  }
};

class EqualisationFunctions {
 public:
  // Validates the problem (bounds, window, starts); throws pantopt::Error naming the bad field.
  EqualisationFunctions(const EqualisationProblem& problem, const surrogate::Surrogate& down,
                        const surrogate::Surrogate& up);

  // Predicts both directions at the angle. Throws pantopt::Error when a surrogate returns a
  // non-finite value or no gradient.
  AngleState at(double angle_deg) const;
  // at() at every angle, by one predict_batch() call per direction (the grid scans).
  std::vector<AngleState> at_all(const std::vector<double>& angles_deg) const;

  // static uplift + m_d(x); its derivative in the angle is the uplift gradient.
  double contact_N(const AngleState& state, int direction) const;
  // The window's constraint functions: contact_N -/+ K s_d(x) (K = problem.robust_k), and their
  // derivatives in the angle. With K = 0 exactly contact_N and the uplift gradient.
  double lower_contact_N(const AngleState& state, int direction) const;
  double upper_contact_N(const AngleState& state, int direction) const;
  double lower_contact_gradient_N_per_deg(const AngleState& state, int direction) const;
  double upper_contact_gradient_N_per_deg(const AngleState& state, int direction) const;
  bool robust() const { return problem_.robust_k > 0.0; }
  // Largest amount by which a direction's window functions leave the window: max(0,
  // min - lower_contact_N, upper_contact_N - max).
  double violation_N(const AngleState& state) const;
  double direction_violation_N(const AngleState& state, int direction) const;

  const EqualisationProblem& problem() const { return problem_; }

 private:
  DirectionState predict(const surrogate::Surrogate& model, double angle_deg,
                         const char* name) const;
  // Checks one prediction (mean, variance, first gradient components; null when absent).
  DirectionState state_of(double angle_deg, const char* name, double mean, double variance,
                          const double* mean_gradient, const double* variance_gradient) const;

  const EqualisationProblem& problem_;
  const surrogate::Surrogate& down_;
  const surrogate::Surrogate& up_;
};

}  // namespace pantopt::optimize::detail
