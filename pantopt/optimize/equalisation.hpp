// Equalisation problem: the baffle angle at which the aerodynamic uplift is the same in both
// running directions, with the contact force inside its window in both.
//
//   minimise_x   (m_down(x) - m_up(x))^2
//   subject to   window.min_N <= static_uplift_N + m_d(x) - K s_d(x),
//                static_uplift_N + m_d(x) + K s_d(x) <= window.max_N,      d = down, up
//                angle_min_deg <= x <= angle_max_deg
//
// with s_d the surrogate's predictive standard deviation and K = robust_k (default 0: the mean
// contact force inside the window; K = 2 holds mean +/- 2 sd inside it). K enters every window
// check: the constraints (with d s/dx = (d s^2/dx) / (2 s), 0 where s < 1e-9 N), the grid scan,
// the least-violation problem, the feasibility at the reported angle and the limit texts
// ("upstream contact + 2 sd <= 180 N (robust K=2)"). With K = 0 every number is the same as
// without the option. The objective and root_sd_deg do not depend on K.
//
// solved with Ipopt (exact gradients from the surrogates; the 1 x 1 Hessian of the Lagrangian from
// central differences of those gradients; one IpoptApplication re-solving from each start). The
// starts come from a 1001-point grid scan: the grid angles next to a root of m_down - m_up or at a
// local minimum of its square, inside the window first, at most `starts` of them, stopping at the
// first that converges inside the window to a root; the scan's best feasible angle is a further
// start when it beats them all. Ipopt's tolerance is 1e-10 on the scaled gradient (about 5e-11
// deg); where round-off in the surrogates' means stops short of that, an iterate within 1e-4
// (5e-5 (s/|D'|)^2 deg, s the grid's rms slope of D = m_down - m_up: about 5e-5 deg where the
// local slope is about s) ends as Solved_To_Acceptable_Level. When no angle satisfies the window in
// both directions, the result says so (feasible = false) and gives the least-violating angle (min t
// subject to min - t <= contact_d - K s_d, contact_d + K s_d <= max + t; limited-memory Hessian),
// with the limits it breaks; it never reports that angle as optimal. An empty window (min_N above
// max_N: the EN 50367 rule's upper limit below a fixed lower one at low speed) is such a problem:
// the least-violation solve alone answers it, and the status says the window is empty. `feasible`
// is always decided by checking the window at the reported angle (1e-6 N).
//
// Example:
//   #include "pantopt/surrogate/builder.hpp"
//   surrogate::SampleSet down_data(1), up_data(1);
//   for (double a : {-17.0, 0.0, 17.0}) {
//     down_data.add({a}, 10.0 + 3.0 * a);
//     up_data.add({a}, 20.0 + 1.0 * a);
//   }
//   const auto builder = surrogate::make_builder({});  // Kriging, Matern-5/2, no nugget
//   const auto model_down = builder->train(down_data);
//   const auto model_up = builder->train(up_data);
//   EqualisationProblem problem;                    // -17..17 deg, 80 N static, 110-180 N
//   EqualisationSolver solver(problem, *model_down, *model_up);
//   Optimum best = solver.run();                    // 5 deg, where 10 + 3a = 20 + a
#pragma once

#include <string>
#include <vector>

#include "pantopt/core/contact_window.hpp"
#include "pantopt/core/direction.hpp"
#include "pantopt/core/paper_case.hpp"
#include "pantopt/optimize/solve_status.hpp"
#include "pantopt/surrogate/surrogate.hpp"

namespace pantopt::optimize {

struct EqualisationProblem {
  double angle_min_deg = paper_case::kAngleMinDeg;
  double angle_max_deg = paper_case::kAngleMaxDeg;
  double static_uplift_N = paper_case::kStaticUpliftN;
  WindowLimits window{paper_case::kWindowMinN, paper_case::kWindowMaxN, false};
  // Inputs appended after the angle in each surrogate's input vector (e.g. {speed_kmh}); empty
  // when the models take the angle alone.
  std::vector<double> extra_inputs;
  // At most this many Ipopt starts, chosen from the grid scan (see above); the scan's best feasible
  // angle may add one more solve.
  int starts = 5;
  bool print_ipopt = false;
  // K >= 0: the window holds mean contact +/- K predictive sd in each direction (0: the mean).
  double robust_k = 0.0;
};

struct DirectionResult {
  double uplift_N = 0.0;
  double uplift_sd_N = 0.0;
  double contact_N = 0.0;  // static + uplift (the mean; the robust window adds -/+ K uplift_sd_N)
};

// Which limit of the window a contact force breaks.
enum class WindowSide { min, max };
std::string to_string(WindowSide side);  // "min" | "max"

// A window limit broken at an angle, as numbers, with the sentence the text output prints.
struct BrokenLimit {
  Direction direction = Direction::downstream;
  WindowSide limit = WindowSide::max;
  // The value held to the limit: the mean contact force, or with robust_k = K the mean - K sd
  // (against min) or + K sd (against max).
  double contact_N = 0.0;
  double limit_N = 0.0;  // the window's min_N or max_N
  double by_N = 0.0;     // how far beyond the limit, > 0
  // "upstream contact 183.1 N > 180 N by 3.1 N"; with robust_k = 2:
  // "upstream contact + 2 sd 183.1 N > 180 N by 3.1 N (robust K=2)".
  std::string message;
};

struct Optimum {
  double angle_deg = 0.0;
  DirectionResult down;
  DirectionResult up;
  WindowLimits window;
  bool feasible = false;
  double mismatch_N = 0.0;     // m_down - m_up at angle_deg
  double mismatch_sd_N = 0.0;  // sqrt(s2_down + s2_up)
  // mismatch_sd_N / |d(m_down - m_up)/dx| at angle_deg; infinity when that slope is below 1e-9
  // N/deg (the status then says so).
  double root_sd_deg = 0.0;
  // Ipopt's return status of the solve that gave angle_deg, e.g. "Solve_Succeeded"; otherwise text
  // starting "no start converged to a feasible point (...)" or "infeasible: ...".
  std::string status;
  // The same as a code: solved, no_start_converged, least_violation_reached_window, infeasible or
  // evaluated_at_angle.
  SolveStatus solve_status = SolveStatus::solved;
  // Within 1e-5 N / 1e-6 deg of a limit: "downstream contact >= 110 N", "angle <= 17 deg"; with
  // robust_k = 2: "downstream contact - 2 sd >= 110 N (robust K=2)".
  std::vector<std::string> active_constraints;
  // When infeasible: each window limit broken by more than 1e-6 N (down then up, min then max).
  std::vector<BrokenLimit> broken_limits;
  double violation_N = 0.0;  // largest window violation at angle_deg (of mean -/+ K sd)

  // The angle can stand as the equalisation angle: inside the window, from a converged solve or
  // evaluated there (not a grid fallback, not the least-violating angle).
  bool is_usable() const {
    return feasible &&
           (solve_status == SolveStatus::solved || solve_status == SolveStatus::evaluated_at_angle);
  }
};

class EqualisationSolver {
 public:
  EqualisationSolver(EqualisationProblem problem, const surrogate::Surrogate& down,
                     const surrogate::Surrogate& up);
  Optimum run() const;
  // The same report at a given angle (no optimisation): uplifts, contact forces, feasibility and
  // broken limits there. Used to report an evaluated, verified angle. Status "evaluated at angle"
  // (SolveStatus::evaluated_at_angle).
  Optimum at(double angle_deg) const;

 private:
  EqualisationProblem problem_;
  const surrogate::Surrogate& down_;
  const surrogate::Surrogate& up_;
};

}  // namespace pantopt::optimize
