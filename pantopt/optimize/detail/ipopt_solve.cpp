#include "pantopt/optimize/detail/ipopt_solve.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include <exception>
#include <optional>

#include "pantopt/core/error.hpp"

namespace pantopt::optimize::detail {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr Number kInfinity = 2e19;  // beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19)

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
// (K > 0): rows 2d: contact_d - K s_d >= min, rows 2d+1: contact_d + K s_d <= max.
class EqualisationNlp : public AngleNlp {
 public:
  using AngleNlp::AngleNlp;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 1;
    m = row_count();
    nnz_jac_g = row_count();
    nnz_h_lag = 0;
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

SolveOutcome solve(const Ipopt::SmartPtr<AngleNlp>& nlp, double start_deg, double objective_scale,
                   bool print) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& options = *app->Options();
  options.SetIntegerValue("print_level", print ? 5 : 0);
  options.SetStringValue("sb", print ? "no" : "yes");
  options.SetStringValue("hessian_approximation", "limited-memory");
  options.SetNumericValue("obj_scaling_factor", objective_scale);
  options.SetNumericValue("tol", 1e-10);
  options.SetNumericValue("acceptable_tol", 1e-8);
  options.SetNumericValue("constr_viol_tol", 1e-8);
  // Ipopt relaxes all bounds by this factor times max(1, |bound|); the default 1e-8 would let a
  // 180 N limit be exceeded by 1.8e-6 N.
  options.SetNumericValue("bound_relax_factor", 1e-10);
  options.SetIntegerValue("max_iter", 500);

  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw Error("equalisation: Ipopt could not be initialised (check the Ipopt installation)");
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  nlp->rethrow_callback_error();

  SolveOutcome outcome;
  outcome.start_deg = start_deg;
  outcome.angle_deg = nlp->solution_deg().value_or(start_deg);
  outcome.status = status_text(status);
  outcome.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  return outcome;
}

}  // namespace

SolveOutcome solve_equalisation(const EqualisationFunctions& functions, double start_deg,
                                const IpoptSettings& settings) {
  return solve(new EqualisationNlp(functions, start_deg), start_deg, settings.objective_scale,
               settings.print);
}

SolveOutcome solve_least_violation(const EqualisationFunctions& functions, double start_deg,
                                   const IpoptSettings& settings) {
  // Start t above the violation at the start so that the start is strictly feasible in t.
  const double start_t_N = functions.violation_N(functions.at(start_deg)) + 1.0;
  return solve(new LeastViolationNlp(functions, start_deg, start_t_N), start_deg, 1.0,
               settings.print);
}

}  // namespace pantopt::optimize::detail
