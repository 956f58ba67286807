#include "pantopt/pantograph/aero_model.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/pantograph/baffle_aero.hpp"
#include "pantopt/pantograph/data_paths.hpp"
#include "pantopt/pantograph/frame_aero.hpp"

namespace pantopt::pantograph {
namespace {

constexpr const char* kPackedNames[AeroModelParameters::kCount] = {
    "frame.log10_critical_reynolds",
    "strips.lift_area_m2",
    "strips.drag_area_m2",
    "panhead.downstream.lift_area_m2",
    "panhead.downstream.drag_area_m2",
    "panhead.upstream.lift_area_m2",
    "panhead.upstream.drag_area_m2",
    "base.drag_area_m2",
    "baffle.downstream.offset_deg",
    "baffle.downstream.effective_area_m2",
    "baffle.upstream.offset_deg",
    "baffle.upstream.effective_area_m2",
    "baffle.stall_positive_deg",
    "baffle.stall_negative_deg"};

void require_finite(double value, const std::string& field) {
  if (!std::isfinite(value)) {
    throw Error("model parameter " + field + " is " + format_full_precision(value) +
                ", expected a finite number");
  }
}

void require_positive(double value, const std::string& field) {
  require_finite(value, field);
  if (value <= 0.0) {
    throw Error("model parameter " + field + " is " + format_full_precision(value) +
                ", expected a positive number");
  }
}

constexpr int kDown = index(Direction::downstream);
constexpr int kUp = index(Direction::upstream);

}  // namespace

std::array<double, AeroModelParameters::kCount> AeroModelParameters::pack() const {
  return {std::log10(frame_cd.critical_reynolds),
          strips.lift_area_m2,
          strips.drag_area_m2,
          panhead[kDown].lift_area_m2,
          panhead[kDown].drag_area_m2,
          panhead[kUp].lift_area_m2,
          panhead[kUp].drag_area_m2,
          base_drag_area_m2,
          baffle[kDown].offset_deg,
          baffle[kDown].effective_area_m2,
          baffle[kUp].offset_deg,
          baffle[kUp].effective_area_m2,
          stall_positive_deg,
          stall_negative_deg};
}

AeroModelParameters AeroModelParameters::with_packed(const std::array<double, kCount>& v) const {
  AeroModelParameters p = *this;
  p.frame_cd.critical_reynolds = std::pow(10.0, v[0]);
  p.strips = {v[1], v[2]};
  p.panhead[kDown] = {v[3], v[4]};
  p.panhead[kUp] = {v[5], v[6]};
  p.base_drag_area_m2 = v[7];
  p.baffle[kDown] = {v[8], v[9]};
  p.baffle[kUp] = {v[10], v[11]};
  p.stall_positive_deg = v[12];
  p.stall_negative_deg = v[13];
  return p;
}

const char* AeroModelParameters::packed_name(int i) {
  if (i < 0 || i >= kCount)
    throw Error("model parameter index " + std::to_string(i) + " out of range [0, " +
                std::to_string(kCount) + ")");
  return kPackedNames[i];
}

std::string AeroModelParameters::canonical_text() const {
  std::string text = "name=" + name + ";geometry=" + geometry +
                     ";frame.subcritical_cd=" + format_full_precision(frame_cd.subcritical_cd) +
                     ";frame.supercritical_cd=" + format_full_precision(frame_cd.supercritical_cd) +
                     ";frame.steepness=" + format_full_precision(frame_cd.steepness);
  const auto values = pack();
  for (int i = 0; i < kCount; ++i) {
    text += ";" + std::string(kPackedNames[i]) + "=" + format_full_precision(values[i]);
  }
  return text;
}

void validate(const AeroModelParameters& p) {
  if (p.name.empty()) throw Error("model parameters have an empty name");
  if (p.geometry.empty()) throw Error("model parameters name no geometry file");
  require_positive(p.frame_cd.subcritical_cd, "frame.subcritical_cd");
  require_positive(p.frame_cd.supercritical_cd, "frame.supercritical_cd");
  require_positive(p.frame_cd.steepness, "frame.steepness");
  require_positive(p.frame_cd.critical_reynolds, "frame.critical_reynolds");
  if (!(p.frame_cd.subcritical_cd > p.frame_cd.supercritical_cd)) {
    throw Error("model parameter frame.subcritical_cd (" +
                format_full_precision(p.frame_cd.subcritical_cd) +
                ") must exceed frame.supercritical_cd (" +
                format_full_precision(p.frame_cd.supercritical_cd) +
                "): the drag crisis lowers Cd");
  }
  const auto values = p.pack();
  for (int i = 0; i < AeroModelParameters::kCount; ++i) require_finite(values[i], kPackedNames[i]);
  for (int i : {2, 4, 6, 7, 9, 11, 12, 13}) require_positive(values[i], kPackedNames[i]);
}

struct AeroModel::Frame {
  std::string geometry_path;
  Kinematics kinematics;
  double raising_angle_rad;
  std::vector<FrameTube> tubes;

  explicit Frame(const std::string& path)
      : geometry_path(path),
        kinematics(load_geometry(path)),
        raising_angle_rad(
            kinematics.raising_angle_for_height(kinematics.geometry().working_height_m)),
        tubes(frame_tubes(kinematics, raising_angle_rad)) {
    const PantographGeometry& g = kinematics.geometry();
    for (const char* name : {"panhead", "baffles", "base"}) {
      if (g.component(name).body != (std::string(name) == "base" ? Body::base : Body::panhead)) {
        throw Error("geometry " + path + ": component '" + name + "' must be on the " +
                    (std::string(name) == "base" ? "base" : "panhead") + " for the built-in model");
      }
    }
    if (tubes.empty()) {
      throw Error("geometry " + path +
                  " gives no frame member a tube_diameter_m: the built-in model needs the tubes");
    }
  }
};

AeroModel::AeroModel(AeroModelParameters parameters, const std::string& geometry_dir)
    : parameters_(std::move(parameters)) {
  validate(parameters_);
  const std::string& file = parameters_.geometry;
  const std::string dir = geometry_dir.empty() ? pantopt_data_dir() : geometry_dir;
  frame_ = std::make_unique<const Frame>(file.front() == '/' ? file : dir + "/" + file);
}

AeroModel::~AeroModel() = default;
AeroModel::AeroModel(AeroModel&&) noexcept = default;
AeroModel& AeroModel::operator=(AeroModel&&) noexcept = default;

const std::string& AeroModel::geometry_path() const { return frame_->geometry_path; }

AeroModelOutput AeroModel::evaluate(const DesignPoint& point) const {
  return evaluate(point, parameters_.pack());
}

AeroModelOutput AeroModel::evaluate(
    const DesignPoint& point, const std::array<double, AeroModelParameters::kCount>& packed) const {
  if (!std::isfinite(point.speed_kmh) || point.speed_kmh <= 0.0) {
    throw Error("model: speed " + format_full_precision(point.speed_kmh) +
                " km/h is not a positive number");
  }
  if (point.angle_deg &&
      !(std::isfinite(*point.angle_deg) && std::abs(*point.angle_deg) <= kMaxAbsAngle_deg)) {
    throw Error("model: baffle angle " + format_full_precision(*point.angle_deg) +
                " deg is outside the model's range [-30, 30] deg");
  }
  const AeroModelParameters p = parameters_.with_packed(packed);
  const Direction direction = point.direction;
  const double sign = flow_sign(direction);
  AeroModelOutput out;
  out.q_Pa = dynamic_pressure_Pa(point.speed_kmh);
  const double q = out.q_Pa;

  double frame_drag_N = 0.0;
  for (const FrameTube& tube : frame_->tubes) {
    const ComponentLoad load = tube_load(tube, sign * point.speed_kmh / 3.6, p.frame_cd).load;
    out.loads[tube.component] = load;
    frame_drag_N += sign * load.Fx_N;
  }
  const ForceAreas& head = p.panhead[index(direction)];
  out.strip_lift_N = q * p.strips.lift_area_m2;
  out.strip_drag_N = q * p.strips.drag_area_m2;
  out.panhead_lift_N = q * head.lift_area_m2;
  out.panhead_drag_N = q * head.drag_area_m2;
  out.loads["panhead"] = {sign * (out.strip_drag_N + out.panhead_drag_N),
                          out.strip_lift_N + out.panhead_lift_N, 0.0};
  const double base_drag_N = q * p.base_drag_area_m2;
  out.loads["base"] = {sign * base_drag_N, 0.0, 0.0};
  if (point.angle_deg) {
    const BaffleWing& wing = p.baffle[index(direction)];
    out.alpha_eff_deg = effective_angle_deg(sign, *point.angle_deg, wing.offset_deg);
    out.baffle_lift_N =
        baffle_lift_N(q, sign, *point.angle_deg, wing.offset_deg, wing.effective_area_m2,
                      p.stall_positive_deg, p.stall_negative_deg);
    out.loads["baffles"] = {0.0, out.baffle_lift_N, 0.0};
  }
  out.drag_N = frame_drag_N + out.strip_drag_N + out.panhead_drag_N + base_drag_N;

  out.statics = uplift_at_raising_angle(frame_->kinematics, out.loads, frame_->raising_angle_rad);
  out.uplift_N = out.statics.uplift_N;
  double baffle_share_N = 0.0;
  for (const ComponentContribution& c : out.statics.contributions) {
    if (c.name == "baffles") baffle_share_N += c.uplift_N;
    for (const FrameTube& tube : frame_->tubes) {
      if (tube.component == c.name) out.frame_uplift_N += c.uplift_N;
    }
  }
  out.no_baffle_uplift_N = out.uplift_N - baffle_share_N;
  return out;
}

}  // namespace pantopt::pantograph
