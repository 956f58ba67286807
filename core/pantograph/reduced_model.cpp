#include "pantopt/core/pantograph/reduced_model.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "pantopt/core/error.hpp"

namespace pantopt {
namespace {

constexpr const char* kPackedNames[ReducedModelParameters::kCount] = {
    "downstream.no_baffle_uplift_N",
    "downstream.offset_deg",
    "downstream.effective_area_m2",
    "upstream.no_baffle_uplift_N",
    "upstream.offset_deg",
    "upstream.effective_area_m2",
    "stall_positive_deg",
    "stall_negative_deg"};

std::string full_precision(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

void require_finite(double value, const std::string& field) {
  if (!std::isfinite(value)) {
    throw Error("reduced model parameter " + field + " is " + full_precision(value) +
                ", expected a finite number");
  }
}

void require_positive(double value, const std::string& field) {
  require_finite(value, field);
  if (value <= 0.0) {
    throw Error("reduced model parameter " + field + " is " + full_precision(value) +
                ", expected a positive number");
  }
}

}  // namespace

std::array<double, ReducedModelParameters::kCount> ReducedModelParameters::pack() const {
  const auto& down = of(Direction::downstream);
  const auto& up = of(Direction::upstream);
  return {down.no_baffle_uplift_N, down.offset_deg,   down.effective_area_m2,
          up.no_baffle_uplift_N,   up.offset_deg,     up.effective_area_m2,
          stall_positive_deg,      stall_negative_deg};
}

ReducedModelParameters ReducedModelParameters::unpack(const std::array<double, kCount>& values) {
  ReducedModelParameters parameters;
  for (Direction direction : kDirections) {
    const int o = 3 * index(direction);
    parameters.directions[index(direction)] = {values[o], values[o + 1], values[o + 2]};
  }
  parameters.stall_positive_deg = values[6];
  parameters.stall_negative_deg = values[7];
  return parameters;
}

const char* ReducedModelParameters::packed_name(int i) {
  if (i < 0 || i >= kCount)
    throw Error("reduced model parameter index " + std::to_string(i) + " out of range [0, " +
                std::to_string(kCount) + ")");
  return kPackedNames[i];
}

std::string ReducedModelParameters::canonical_text() const {
  std::string text = "name=" + name + ";reference_speed_kmh=" + full_precision(reference_speed_kmh);
  const auto values = pack();
  for (int i = 0; i < kCount; ++i) {
    text += ";" + std::string(kPackedNames[i]) + "=" + full_precision(values[i]);
  }
  return text;
}

void validate(const ReducedModelParameters& parameters) {
  if (parameters.name.empty()) throw Error("reduced model parameters have an empty name");
  require_positive(parameters.reference_speed_kmh, "reference_speed_kmh");
  const auto values = parameters.pack();
  for (int i = 0; i < ReducedModelParameters::kCount; ++i)
    require_finite(values[i], kPackedNames[i]);
  for (int i : {2, 5, 6, 7}) require_positive(values[i], kPackedNames[i]);
}

ReducedModel::ReducedModel(ReducedModelParameters parameters)
    : parameters_(std::move(parameters)),
      packed_(parameters_.pack()),
      q_ref_Pa_(dynamic_pressure_Pa(parameters_.reference_speed_kmh)) {
  validate(parameters_);
}

ReducedModelOutput ReducedModel::evaluate(const DesignPoint& point) const {
  if (!std::isfinite(point.speed_kmh) || point.speed_kmh <= 0.0) {
    throw Error("reduced model: speed " + full_precision(point.speed_kmh) +
                " km/h is not a positive number");
  }
  if (point.angle_deg &&
      !(std::isfinite(*point.angle_deg) && std::abs(*point.angle_deg) <= kMaxAbsAngle_deg)) {
    throw Error("reduced model: baffle angle " + full_precision(*point.angle_deg) +
                " deg is outside the model's range [-30, 30] deg");
  }
  ReducedModelOutput out;
  out.q_Pa = dynamic_pressure_Pa(point.speed_kmh);
  const Direction direction = point.direction;
  out.no_baffle_uplift_N =
      packed_uplift_N(packed_.data(), direction, std::nullopt, out.q_Pa, q_ref_Pa_);
  out.uplift_N = packed_uplift_N(packed_.data(), direction, point.angle_deg, out.q_Pa, q_ref_Pa_);
  if (point.angle_deg) {
    out.alpha_eff_deg = effective_angle_deg(flow_sign(direction), *point.angle_deg,
                                            parameters_.of(direction).offset_deg);
    out.baffle_lift_N = packed_baffle_lift_N(packed_.data(), direction, *point.angle_deg, out.q_Pa);
  }
  return out;
}

}  // namespace pantopt
