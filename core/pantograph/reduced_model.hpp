// ReducedModel: pantopt's built-in pantograph model, a physically structured reduced model of the
// aerodynamic uplift at the contact (not a curve fit):
//
//   uplift = (q / q_ref) * (no-baffle uplift of the direction + lift of the baffle at q_ref)
//
// with q = rho v^2 / 2 (rho = 1.225 kg/m^3), q_ref at the reference speed (350 km/h), and the
// baffle's lift from a thin wing with an effective angle of attack per direction and a smooth stall
// (see baffle_aero.hpp). The paper observes that the baffle's lift goes entirely into the uplift.
// Eight parameters, calibrated by calibrate_reduced_model() (calibration.hpp), stored in
// data/models/reduced-350.toml (reduced_model_file.hpp).
//
//   ReducedModel model(load_reduced_model_parameters(default_model_parameters_path()));
//   ReducedModelOutput out = model.evaluate({4.75, Direction::upstream, 350.0});
//   // out.uplift_N, out.baffle_lift_N, out.q_Pa, out.alpha_eff_deg
#pragma once

#include <array>
#include <optional>
#include <string>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/direction.hpp"
#include "pantopt/core/pantograph/baffle_aero.hpp"

namespace pantopt {

// What the flow sees of the set angle: +1 knuckle-downstream, -1 knuckle-upstream (reversed).
inline constexpr double flow_sign(Direction direction) {
  return direction == Direction::downstream ? 1.0 : -1.0;
}

struct ReducedModelDirection {
  double no_baffle_uplift_N = 0.0;  // uplift without a baffle, at the reference speed
  double offset_deg = 0.0;          // camber/installation offset of the effective angle of attack
  double effective_area_m2 = 0.0;   // planform area x lift-slope efficiency of the thin wing
};

struct ReducedModelParameters {
  static constexpr int kCount = 8;  // calibrated values, in pack() order

  std::string name = "reduced-thin-wing";
  double reference_speed_kmh = 350.0;               // q_ref's speed (fixed, not calibrated)
  std::array<ReducedModelDirection, 2> directions;  // indexed by index(Direction)
  double stall_positive_deg = 0.0;  // smooth-stall angle for positive effective angles
  double stall_negative_deg = 0.0;  // ... and for negative ones

  const ReducedModelDirection& of(Direction direction) const {
    return directions[index(direction)];
  }

  // [U0_down, offset_down, area_down, U0_up, offset_up, area_up, stall_pos, stall_neg]
  std::array<double, kCount> pack() const;
  static ReducedModelParameters unpack(const std::array<double, kCount>& values);
  static const char* packed_name(int i);  // "downstream.offset_deg", ...

  // Every value at full precision, one "key=value;" each: what the fingerprint hashes.
  std::string canonical_text() const;
};

// Throws pantopt::Error naming the field when a value is not finite or an area, stall angle or the
// reference speed is not positive.
void validate(const ReducedModelParameters& parameters);

// The model's equations on a packed parameter vector (ReducedModelParameters::pack() order), for
// T = double or a Ceres Jet.
template <typename T>
T packed_baffle_lift_N(const T* p, Direction direction, double angle_deg, double q_Pa) {
  const int o = 3 * index(direction);
  return baffle_lift_N(q_Pa, flow_sign(direction), angle_deg, p[o + 1], p[o + 2], p[6], p[7]);
}

template <typename T>
T packed_uplift_N(const T* p, Direction direction, const std::optional<double>& angle_deg,
                  double q_Pa, double q_ref_Pa) {
  const T no_baffle_N = (q_Pa / q_ref_Pa) * p[3 * index(direction)];
  if (!angle_deg) return no_baffle_N;
  return no_baffle_N + packed_baffle_lift_N(p, direction, *angle_deg, q_Pa);
}

struct ReducedModelOutput {
  double q_Pa = 0.0;
  std::optional<double> alpha_eff_deg;  // empty without a baffle
  double no_baffle_uplift_N = 0.0;      // at this speed
  double baffle_lift_N = 0.0;           // 0 without a baffle
  double uplift_N = 0.0;
};

class ReducedModel {
 public:
  static constexpr double kMaxAbsAngle_deg = 30.0;

  explicit ReducedModel(ReducedModelParameters parameters);  // validates

  // Throws pantopt::Error when the angle is outside [-30, 30] deg or the speed is not positive.
  ReducedModelOutput evaluate(const DesignPoint& point) const;

  const ReducedModelParameters& parameters() const { return parameters_; }

 private:
  ReducedModelParameters parameters_;
  std::array<double, ReducedModelParameters::kCount> packed_;
  double q_ref_Pa_;
};

}  // namespace pantopt
