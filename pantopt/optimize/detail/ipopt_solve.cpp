#include "pantopt/optimize/detail/ipopt_solve.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include <coin/IpException.hpp>
#include <coin/IpSolveStatistics.hpp>

#include <atomic>
#include <exception>
#include <optional>

#include "pantopt/core/error.hpp"

namespace pantopt::optimize::detail {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr Number kInfinity = 2e19;  // beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19)
// Step of the central differences of the gradients that give the Hessian (deg).
constexpr double kCurvatureStepDeg = 1e-4;

std::string status_text(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown_Status_" + std::to_string(static_cast<int>(status));
}

// Shared by both problems: the angle bounds, the cached surrogate state at the current angle, the
// first exception thrown inside a callback (rethrown after the solve) and the final point.
class AngleNlp : public Ipopt::TNLP {
 public:
  AngleNlp(const EqualisationFunctions& functions, double start_deg)
      : functions_(functions), start_deg_(start_deg) {}

  // Before each solve (the application re-solves the same object from another start).
  void restart(double start_deg) {
    start_deg_ = start_deg;
    state_.reset();
    error_ = nullptr;
    solution_deg_.reset();
  }
  void rethrow_callback_error() const {
    if (error_) std::rethrow_exception(error_);
  }
  std::optional<double> solution_deg() const { return solution_deg_; }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    if (x != nullptr) solution_deg_ = x[0];
  }

 protected:
  const EqualisationFunctions& functions() const { return functions_; }
  double start_deg() const { return start_deg_; }

  void angle_bounds(Number* x_l, Number* x_u) const {
    x_l[0] = functions_.problem().angle_min_deg;
    x_u[0] = functions_.problem().angle_max_deg;
  }

  // Runs body(state at x[0]); turns an exception into "evaluation failed" for Ipopt.
  template <typename Body>
  bool evaluate(const Number* x, bool new_x, Body body) {
    try {
      if (new_x || !state_ || state_->angle_deg != x[0]) state_ = functions_.at(x[0]);
      body(*state_);
      return true;
    } catch (...) {
      if (!error_) error_ = std::current_exception();
      return false;
    }
  }

 private:
  const EqualisationFunctions& functions_;
  double start_deg_;
  std::optional<AngleState> state_;
  std::exception_ptr error_;
  std::optional<double> solution_deg_;
};

// x = {angle}; f = (m_down - m_up)^2; g_d = static + m_d in [window.min, window.max]. Robust
// (K > 0): rows 2d: contact_d - K s_d >= min, rows 2d+1: contact_d + K s_d <= max. The Hessian of
// the Lagrangian (1 x 1): 2 (D'^2 + D D'') for f (D = m_down - m_up) plus lambda_i g_i'', the
// second derivatives by central differences of the exact gradients (the surrogates give none).
// Measured against Ipopt's limited-memory approximation and against Gauss-Newton (2 D'^2 alone,
// which vanishes at a local minimum of |D| and then stalls): fewest iterations, fewest failed
// starts.
class EqualisationNlp : public AngleNlp {
 public:
  using AngleNlp::AngleNlp;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 1;
    m = row_count();
    nnz_jac_g = row_count();
    nnz_h_lag = 1;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    angle_bounds(x_l, x_u);
    const WindowLimits& window = functions().problem().window;
    for (int d : {kDown, kUp}) {
      if (functions().robust()) {
        g_l[2 * d] = window.min_N;
        g_u[2 * d] = kInfinity;
        g_l[2 * d + 1] = -kInfinity;
        g_u[2 * d + 1] = window.max_N;
      } else {
        g_l[d] = window.min_N;
        g_u[d] = window.max_N;
      }
    }
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    x[0] = start_deg();
    return true;
  }
  bool eval_f(Index, const Number* x, bool new_x, Number& f) override {
    return evaluate(x, new_x, [&](const AngleState& s) { f = s.objective_N2(); });
  }
  bool eval_grad_f(Index, const Number* x, bool new_x, Number* grad) override {
    return evaluate(x, new_x,
                    [&](const AngleState& s) { grad[0] = s.objective_gradient_N2_per_deg(); });
  }
  bool eval_g(Index, const Number* x, bool new_x, Index, Number* g) override {
    return evaluate(x, new_x, [&](const AngleState& s) {
      for (int d : {kDown, kUp}) {
        if (functions().robust()) {
          g[2 * d] = functions().lower_contact_N(s, d);
          g[2 * d + 1] = functions().upper_contact_N(s, d);
        } else {
          g[d] = functions().contact_N(s, d);
        }
      }
    });
  }
  bool eval_jac_g(Index, const Number* x, bool new_x, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < row_count(); ++k) {
        rows[k] = k;
        cols[k] = 0;
      }
      return true;
    }
    return evaluate(x, new_x, [&](const AngleState& s) {
      for (int d : {kDown, kUp}) {
        if (functions().robust()) {
          values[2 * d] = functions().lower_contact_gradient_N_per_deg(s, d);
          values[2 * d + 1] = functions().upper_contact_gradient_N_per_deg(s, d);
        } else {
          values[d] = s.direction[d].uplift_gradient_N_per_deg;
        }
      }
    });
  }
  bool eval_h(Index, const Number* x, bool new_x, Number obj_factor, Index, const Number* lambda,
              bool, Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      rows[0] = 0;
      cols[0] = 0;
      return true;
    }
    return evaluate(x, new_x, [&](const AngleState& s) {
      // Second derivatives as central differences of the surrogates' exact gradients.
      const AngleState below = functions().at(x[0] - kCurvatureStepDeg);
      const AngleState above = functions().at(x[0] + kCurvatureStepDeg);
      const auto curvature = [&](auto gradient) {
        return (gradient(above) - gradient(below)) / (2.0 * kCurvatureStepDeg);
      };
      const double slope = s.mismatch_gradient_N_per_deg();
      const double mismatch_curvature =
          curvature([](const AngleState& a) { return a.mismatch_gradient_N_per_deg(); });
      double h = obj_factor * 2.0 * (slope * slope + s.mismatch_N() * mismatch_curvature);
      for (int d : {kDown, kUp}) {
        if (functions().robust()) {
          h += lambda[2 * d] * curvature([&](const AngleState& a) {
                 return functions().lower_contact_gradient_N_per_deg(a, d);
               });
          h += lambda[2 * d + 1] * curvature([&](const AngleState& a) {
                 return functions().upper_contact_gradient_N_per_deg(a, d);
               });
        } else {
          h += lambda[d] * curvature([&](const AngleState& a) {
                 return a.direction[d].uplift_gradient_N_per_deg;
               });
        }
      }
      values[0] = h;
    });
  }

 private:
  // One row per direction (the mean contact in the window), or two when robust.
  Index row_count() const { return functions().robust() ? 4 : 2; }
};

// x = {angle, t}; f = t; rows 2d: contact_d - K s_d + t >= min, rows 2d+1: contact_d + K s_d - t
// <= max (K = robust_k; 0: the mean contact).
class LeastViolationNlp : public AngleNlp {
 public:
  LeastViolationNlp(const EqualisationFunctions& functions, double start_deg, double start_t_N)
      : AngleNlp(functions, start_deg), start_t_N_(start_t_N) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 2;
    m = 4;
    nnz_jac_g = 8;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    angle_bounds(x_l, x_u);
    x_l[1] = 0.0;
    x_u[1] = kInfinity;
    for (int d : {kDown, kUp}) {
      g_l[2 * d] = functions().problem().window.min_N;
      g_u[2 * d] = kInfinity;
      g_l[2 * d + 1] = -kInfinity;
      g_u[2 * d + 1] = functions().problem().window.max_N;
    }
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    x[0] = start_deg();
    x[1] = start_t_N_;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = x[1];
    return true;
  }
  bool eval_grad_f(Index, const Number*, bool, Number* grad) override {
    grad[0] = 0.0;
    grad[1] = 1.0;
    return true;
  }
  bool eval_g(Index, const Number* x, bool new_x, Index, Number* g) override {
    return evaluate(x, new_x, [&](const AngleState& s) {
      for (int d : {kDown, kUp}) {
        g[2 * d] = functions().lower_contact_N(s, d) + x[1];
        g[2 * d + 1] = functions().upper_contact_N(s, d) - x[1];
      }
    });
  }
  bool eval_jac_g(Index, const Number* x, bool new_x, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < 8; ++k) {
        rows[k] = k / 2;
        cols[k] = k % 2;
      }
      return true;
    }
    return evaluate(x, new_x, [&](const AngleState& s) {
      for (int d : {kDown, kUp}) {
        values[4 * d + 0] = functions().lower_contact_gradient_N_per_deg(s, d);  // row 2d, angle
        values[4 * d + 1] = 1.0;                                                 // row 2d, t
        values[4 * d + 2] = functions().upper_contact_gradient_N_per_deg(s, d);  // row 2d+1, angle
        values[4 * d + 3] = -1.0;                                                // row 2d+1, t
      }
    });
  }

 private:
  double start_t_N_;
};

void set_common_options(Ipopt::OptionsList& options, bool print) {
  options.SetIntegerValue("print_level", print ? 5 : 0);
  options.SetStringValue("sb", print ? "no" : "yes");
  options.SetNumericValue("tol", 1e-10);
  options.SetNumericValue("constr_viol_tol", 1e-8);
  // Ipopt relaxes all bounds by this factor times max(1, |bound|); the default 1e-8 would let a
  // 180 N limit be exceeded by 1.8e-6 N.
  options.SetNumericValue("bound_relax_factor", 1e-10);
  options.SetIntegerValue("max_iter", 500);
}

// The equalisation problem's options. Its scaled objective's gradient is about twice the distance
// to the root in deg (see EqualisationSolver::run()), so tol 1e-10 asks for the angle to 5e-11 deg:
// often below the round-off of the Kriging means (m_down - m_up jitters by 2e-5 N at n = 10 in
// bench_kriging_gbench, by 2e-7 N at n = 100), where Ipopt wandered to max_iter or a failed
// restoration. An iterate within 1e-4 (5e-5 (s/|D'|)^2 deg, s the rms slope: about 5e-5 deg where
// the local slope is about s; far below any root_sd_deg or campaign tolerance) and inside the
// window by pantopt's own 1e-6 N ends the solve as Solved_To_Acceptable_Level after Ipopt's 15
// acceptable iterates or a failed line search.
void set_equalisation_options(Ipopt::OptionsList& options, double objective_scale) {
  options.SetStringValue("hessian_approximation", "exact");
  options.SetNumericValue("obj_scaling_factor", objective_scale);
  options.SetNumericValue("acceptable_tol", 1e-4);
  options.SetNumericValue("acceptable_constr_viol_tol", kFeasibilityToleranceN);
}

// The least-violation problem's options, as they were when each solve had its own application
// (limited-memory Hessian, Ipopt's acceptable level but 1e-8; the objective t is in N): the
// equalisation options set on the shared application must not reach it.
void set_least_violation_options(Ipopt::OptionsList& options) {
  options.SetStringValue("hessian_approximation", "limited-memory");
  options.SetNumericValue("obj_scaling_factor", 1.0);
  options.SetNumericValue("acceptable_tol", 1e-8);
  options.SetNumericValue("acceptable_constr_viol_tol", 1e-2);  // Ipopt's default
}

SolveOutcome outcome_of(Ipopt::IpoptApplication& app, Ipopt::ApplicationReturnStatus status,
                        const AngleNlp& nlp, double start_deg) {
  nlp.rethrow_callback_error();
  SolveOutcome outcome;
  outcome.start_deg = start_deg;
  outcome.angle_deg = nlp.solution_deg().value_or(start_deg);
  outcome.status = status_text(status);
  outcome.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = app.Statistics();
  if (Ipopt::IsValid(statistics)) outcome.iterations = statistics->IterationCount();
  return outcome;
}

// Whether a solve got as far as Ipopt's algorithm: only then may the next start re-solve the same
// problem object (ReOptimizeTNLP throws INVALID_WARMSTART outside Ipopt's own try block otherwise).
bool built_algorithm(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Invalid_Option:
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Unrecoverable_Exception:
    case Ipopt::NonIpopt_Exception_Thrown:
    case Ipopt::Insufficient_Memory:
    case Ipopt::Internal_Error:
      return false;
    default:
      return true;
  }
}

// Runs an Ipopt call; an Ipopt exception that escapes it becomes a pantopt::Error.
template <typename Call>
Ipopt::ApplicationReturnStatus guarded(const char* what, Call call) {
  try {
    return call();
  } catch (const Ipopt::IpoptException& e) {
    throw Error(std::string("equalisation: Ipopt failed in the ") + what +
                " solve: " + e.Message() +
                " (check the Ipopt installation and its linear solver; rerun with print_ipopt for "
                "Ipopt's log)");
  }
}

}  // namespace

struct IpoptSession::State {
  const EqualisationFunctions& functions;
  IpoptSettings settings;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  // Null until the first start, and again after a solve that never reached Ipopt's algorithm.
  Ipopt::SmartPtr<EqualisationNlp> equalisation;
};

static std::atomic<long> equalisation_solve_count{0};  // see equalisation_solves_in_process()

IpoptSession::IpoptSession(const EqualisationFunctions& functions, const IpoptSettings& settings)
    : state_(new State{functions, settings, IpoptApplicationFactory(), nullptr}) {
  Ipopt::OptionsList& options = *state_->app->Options();
  set_common_options(options, settings.print);
  set_equalisation_options(options, settings.objective_scale);
  for (const auto& [name, value] : settings.string_options)
    if (!options.SetStringValue(name, value))
      throw Error("equalisation: Ipopt refused the option " + name + " = \"" + value + "\"");
  if (state_->app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw Error("equalisation: Ipopt could not be initialised (check the Ipopt installation)");
  }
}

IpoptSession::~IpoptSession() = default;

SolveOutcome IpoptSession::solve_equalisation(double start_deg) {
  State& s = *state_;
  ++equalisation_solve_count;
  Ipopt::ApplicationReturnStatus status;
  if (Ipopt::IsNull(s.equalisation)) {
    s.equalisation = new EqualisationNlp(s.functions, start_deg);
    status = guarded("equalisation", [&] {
      return s.app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(s.equalisation)));
    });
  } else {
    s.equalisation->restart(start_deg);
    status = guarded("equalisation", [&] {
      return s.app->ReOptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(s.equalisation)));
    });
  }
  const Ipopt::SmartPtr<EqualisationNlp> solved = s.equalisation;
  if (!built_algorithm(status)) s.equalisation = nullptr;  // the next start begins anew
  return outcome_of(*s.app, status, *solved, start_deg);
}

SolveOutcome IpoptSession::solve_least_violation(double start_deg) {
  State& s = *state_;
  // Start t above the violation at the start so that the start is strictly feasible in t.
  const double start_t_N = s.functions.violation_N(s.functions.at(start_deg)) + 1.0;
  Ipopt::SmartPtr<LeastViolationNlp> nlp = new LeastViolationNlp(s.functions, start_deg, start_t_N);
  Ipopt::OptionsList& options = *s.app->Options();
  set_least_violation_options(options);
  const Ipopt::ApplicationReturnStatus status = guarded("least-violation", [&] {
    return s.app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
  });
  // The application now holds the least-violation problem: a later equalisation start begins a
  // new OptimizeTNLP.
  s.equalisation = nullptr;
  set_equalisation_options(options, s.settings.objective_scale);
  return outcome_of(*s.app, status, *nlp, start_deg);
}

long IpoptSession::equalisation_solves_in_process() { return equalisation_solve_count.load(); }

}  // namespace pantopt::optimize::detail
