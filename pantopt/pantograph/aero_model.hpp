// AeroModel: pantopt's built-in pantograph model, "component loads -> statics -> uplift": the
// aerodynamic loads on every component from the dynamic pressure q = rho v^2 / 2 and coefficients,
// taken through the multibody statics (statics.hpp) to the uplift at the contact strip.
//
//  - frame tubes (components with tube_diameter_m in the geometry): cross-flow principle with a
//    Reynolds-dependent cylinder drag through the drag crisis (frame_aero.hpp); the critical
//    Reynolds number is calibrated, the sub/supercritical Cd and the steepness are fixed;
//  - strips (a fore-aft symmetric pair: one set of coefficients for both directions) and the rest
//    of the panhead (fore-aft asymmetric: per direction), force = q x (C A) in lift and drag; both
//    are carried by the panhead body, whose lift the statics passes 1:1 to the contact;
//  - the baffle: the thin wing of baffle_aero.hpp, its lift on the "baffles" component (1:1);
//  - the base (frame, insulators): a drag area; it reaches the roof and not the contact.
// The running direction only reverses the flow over the same geometry: knuckle-downstream (the
// knuckle trails) has the air moving along +x, from the head towards the knuckle (geometry.hpp's x
// points from the base hinge to the knuckle); knuckle-upstream along -x. The baffle's flow sign
// (+1 downstream) is the same convention. Fourteen calibrated values (aero_calibration.hpp), stored
// in data/models/reduced-350.toml (aero_model_file.hpp).
//
// Example:
//   #include "pantopt/pantograph/aero_model_file.hpp"
//   #include "pantopt/pantograph/data_paths.hpp"
//   AeroModel model(load_aero_model_parameters(default_model_parameters_path()));
//   AeroModelOutput out = model.evaluate({4.75, Direction::upstream, 350.0});
//   // out.uplift_N, out.no_baffle_uplift_N, out.baffle_lift_N, out.drag_N, out.loads
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/direction.hpp"
#include "pantopt/pantograph/component_loads.hpp"
#include "pantopt/pantograph/cylinder_drag.hpp"
#include "pantopt/pantograph/statics.hpp"

namespace pantopt::pantograph {

// The sign of the air's velocity along x: +1 knuckle-downstream, -1 knuckle-upstream.
inline constexpr double flow_sign(Direction direction) {
  return direction == Direction::downstream ? 1.0 : -1.0;
}

// Force coefficient times reference area: force = q x value, in m^2. Lift is +z; drag is along the
// flow (positive for a force that pushes the body downstream).
struct ForceAreas {
  double lift_area_m2 = 0.0;
  double drag_area_m2 = 0.0;
};

struct BaffleWing {
  double offset_deg = 0.0;         // camber/installation offset of the effective angle of attack
  double effective_area_m2 = 0.0;  // planform area x lift-slope efficiency
};

struct AeroModelParameters {
  static constexpr int kCount = 14;  // calibrated values, in pack() order

  std::string name = "component-aero";
  std::string geometry = "pantographs/generic-1600.toml";  // relative to the data folder
  // Frame tubes: critical_reynolds is calibrated (packed as its log10); the rest is fixed.
  CylinderDragCurve frame_cd;
  ForceAreas strips;                  // the strip pair, both directions
  std::array<ForceAreas, 2> panhead;  // the panhead without strips, by index(Direction)
  double base_drag_area_m2 = 0.0;     // base frame and insulators (drag only)
  std::array<BaffleWing, 2> baffle;   // by index(Direction)
  double stall_positive_deg = 0.0;    // the baffle's smooth-stall angle for positive angles
  double stall_negative_deg = 0.0;    // ... and for negative ones

  // [log10 Re_crit, strips lift, strips drag, panhead down lift, down drag, up lift, up drag,
  //  base drag, baffle down offset, down area, up offset, up area, stall+, stall-]
  std::array<double, kCount> pack() const;
  // The calibrated values replaced, the fixed ones (name, geometry, Cd limits) kept.
  AeroModelParameters with_packed(const std::array<double, kCount>& values) const;
  static const char* packed_name(int i);  // "frame.log10_critical_reynolds", ...

  // Every value at full precision, one "key=value;" each: what the fingerprint hashes.
  std::string canonical_text() const;
};

// Throws pantopt::Error naming the field when a value is not finite, or a drag area, baffle area,
// stall angle, Cd or steepness is not positive, or the Cd limits are not subcritical > super.
void validate(const AeroModelParameters& parameters);

struct AeroModelOutput {
  double q_Pa = 0.0;
  std::optional<double> alpha_eff_deg;  // empty without a baffle
  ComponentLoads loads;                 // per component, as the statics takes them
  StaticsResult statics;                // uplift and each component's share
  double frame_uplift_N = 0.0;          // share of the frame tubes
  double strip_lift_N = 0.0;
  double strip_drag_N = 0.0;
  double panhead_lift_N = 0.0;  // without the strips
  double panhead_drag_N = 0.0;
  double drag_N = 0.0;              // whole pantograph along the flow, without the baffle
  double no_baffle_uplift_N = 0.0;  // uplift without the baffle's share
  double baffle_lift_N = 0.0;       // 0 without a baffle
  double uplift_N = 0.0;
};

class AeroModel {
 public:
  static constexpr double kMaxAbsAngle_deg = 30.0;

  // Validates, loads the geometry (relative to geometry_dir, the data folder if empty) and poses
  // the frame at its working height. Throws pantopt::Error.
  explicit AeroModel(AeroModelParameters parameters, const std::string& geometry_dir = "");
  ~AeroModel();
  AeroModel(AeroModel&&) noexcept;
  AeroModel& operator=(AeroModel&&) noexcept;

  // Throws pantopt::Error when the angle is outside [-30, 30] deg or the speed is not positive.
  AeroModelOutput evaluate(const DesignPoint& point) const;

  // The same model with other calibrated values, sharing the posed geometry (for calibration).
  AeroModelOutput evaluate(const DesignPoint& point,
                           const std::array<double, AeroModelParameters::kCount>& packed) const;

  const AeroModelParameters& parameters() const { return parameters_; }
  const std::string& geometry_path() const;

 private:
  struct Frame;
  AeroModelParameters parameters_;
  std::unique_ptr<const Frame> frame_;
};

}  // namespace pantopt::pantograph
