#include "pantopt/pantograph/statics_equilibrium.hpp"

#include <Eigen/Dense>

#include "pantopt/core/error.hpp"
#include "pantopt/pantograph/kinematics_impl.hpp"

namespace pantopt::pantograph {
namespace {

using kinematics_detail::FrameState;
using kinematics_detail::local_to_global;
using kinematics_detail::Vec;

// Equation rows: three per body (Fx, Fz, My about +y).
enum Row {
  lower_arm = 0,
  upper_arm = 3,
  lower_link = 6,
  upper_link = 9,
  balance_arm = 12,
  panhead = 15,
  kRows = 18
};

int row_of(Body body) {
  switch (body) {
    case Body::lower_arm:
      return lower_arm;
    case Body::upper_arm:
      return upper_arm;
    case Body::lower_link:
      return lower_link;
    case Body::upper_link:
      return upper_link;
    case Body::balance_arm:
      return balance_arm;
    case Body::panhead:
      return panhead;
    case Body::base:
      break;
  }
  return -1;
}

// Unknown columns: pins (force on the first body named, minus on the second), then the suspension
// force (up on the panhead), then the wire's reaction on the strip.
enum Column {
  pin_O = 0,
  pin_B = 2,
  pin_K = 4,
  pin_C = 6,
  pin_D = 8,
  pin_P = 10,
  pin_E = 12,
  suspension = 14,
  wire_x = 15,
  wire_z = 16,
  wire_moment = 17
};

class System {
 public:
  System() : A_(Eigen::MatrixXd::Zero(kRows, kRows)), b_(Eigen::VectorXd::Zero(kRows)) {}

  // An unknown force (columns column, column + 1) at point r on body at `row`, with sign.
  void unknown_force(int row, int column, const Vec<double>& r, double sign) {
    A_(row + 0, column) += sign;
    A_(row + 1, column + 1) += sign;
    A_(row + 2, column) += sign * r.z;
    A_(row + 2, column + 1) -= sign * r.x;
  }
  // A pin between two bodies: its force acts on `first`, minus it on `second` (row -1: ground).
  void pin(int first, int second, int column, const Vec<double>& r) {
    unknown_force(first, column, r, 1.0);
    if (second >= 0) unknown_force(second, column, r, -1.0);
  }
  void unknown_vertical(int row, int column, const Vec<double>& r, double sign) {
    A_(row + 1, column) += sign;
    A_(row + 2, column) -= sign * r.x;
  }
  void unknown_moment(int row, int column) { A_(row + 2, column) += 1.0; }
  // A known (aerodynamic) load: A x + loads = 0.
  void load(int row, const Vec<double>& r, const ComponentLoad& l) {
    b_(row + 0) -= l.Fx_N;
    b_(row + 1) -= l.Fz_N;
    b_(row + 2) -= r.z * l.Fx_N - r.x * l.Fz_N + l.My_Nm;
  }

  Eigen::VectorXd solve(double raising_angle_rad) const {
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(A_);
    if (!lu.isInvertible()) {
      throw Error("the frame is at a singular pose at raising angle " +
                  kinematics_detail::degrees_text(raising_angle_rad) +
                  " deg: its joint reactions are not determined");
    }
    return lu.solve(b_);
  }

 private:
  Eigen::MatrixXd A_;
  Eigen::VectorXd b_;
};

}  // namespace

double uplift_by_equilibrium(const Kinematics& kinematics, const ComponentLoads& loads,
                             double raising_angle_rad) {
  const PantographGeometry& g = kinematics.geometry();
  const FrameState<double> s = kinematics_detail::solve_frame(g, raising_angle_rad);
  const Vec<double> O{g.lower_arm_hinge.x_m, g.lower_arm_hinge.z_m};
  const Vec<double> B{g.lower_link_hinge.x_m, g.lower_link_hinge.z_m};

  System system;
  system.pin(lower_arm, -1, pin_O, O);
  system.pin(lower_link, -1, pin_B, B);
  system.pin(upper_arm, lower_arm, pin_K, s.knuckle);
  system.pin(lower_link, upper_arm, pin_C, s.lever_pin);
  system.pin(upper_link, lower_arm, pin_D, s.upper_link_pin_lower);
  system.pin(balance_arm, upper_arm, pin_P, s.head_hinge);
  system.pin(upper_link, balance_arm, pin_E, s.upper_link_pin_balance);
  system.unknown_vertical(panhead, suspension, s.head_support, 1.0);
  system.unknown_vertical(balance_arm, suspension, s.head_support, -1.0);
  system.unknown_force(panhead, wire_x, s.contact, 1.0);
  system.unknown_moment(panhead, wire_moment);

  for (const auto& [name, load] : loads) {
    const ComponentSpec& component = g.component(name);
    if (component.body == Body::base) continue;  // carried by the roof
    const Vec<double> r = local_to_global(s.origin_of(component.body), s.theta_of(component.body),
                                          component.load_point);
    system.load(row_of(component.body), r, load);
  }
  const Eigen::VectorXd x = system.solve(raising_angle_rad);
  return -x(wire_z);
}

}  // namespace pantopt::pantograph
