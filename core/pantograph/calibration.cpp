#include "pantopt/core/pantograph/calibration.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "pantopt/core/error.hpp"

namespace pantopt {
namespace {

using Packed = std::array<double, ReducedModelParameters::kCount>;

// Physical bounds of the packed parameters (pack() order).
constexpr Packed kLower = {-500.0, -20.0, 1e-5, -500.0, -20.0, 1e-5, 0.5, 0.5};
constexpr Packed kUpper = {500.0, 20.0, 1.0, 500.0, 20.0, 1.0, 90.0, 90.0};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double parse_number(const std::string& text, const std::string& where) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size() && std::isfinite(value)) return value;
  } catch (const std::exception&) {
  }
  throw Error(where + ": '" + text + "' is not a number");
}

// One published number: the model's uplift or baffle lift at a point minus the published value.
struct PublishedResidual {
  template <typename T>
  bool operator()(const T* const p, T* residual) const {
    const T model = baffle_only ? packed_baffle_lift_N(p, direction, angle_deg.value_or(0.0), q_Pa)
                                : packed_uplift_N(p, direction, angle_deg, q_Pa, q_ref_Pa);
    residual[0] = model - published_N;
    return true;
  }

  Direction direction;
  std::optional<double> angle_deg;
  double q_Pa;
  double q_ref_Pa;
  bool baffle_only;
  double published_N;
};

Packed generic_start(const std::vector<PublishedUplift>& rows) {
  Packed start = {0.0, 0.0, 0.01, 0.0, 0.0, 0.01, 20.0, 20.0};
  for (Direction direction : kDirections) {
    for (const PublishedUplift& row : rows) {
      if (row.point.direction == direction && !row.point.angle_deg) {
        start[3 * index(direction)] = row.uplift_N;  // the no-baffle uplift, if published
      }
    }
  }
  return start;
}

void check_rows(const std::vector<PublishedUplift>& rows, double reference_speed_kmh) {
  if (!(reference_speed_kmh > 0.0)) throw Error("calibration reference speed must be positive");
  std::size_t numbers = 0;
  for (const PublishedUplift& row : rows) {
    if (!(row.point.speed_kmh > 0.0)) {
      throw Error("published row (" + row.point.describe() + ") has a non-positive speed");
    }
    numbers += row.baffle_lift_N ? 2 : 1;
  }
  if (numbers < static_cast<std::size_t>(ReducedModelParameters::kCount)) {
    throw Error("calibrating the reduced model needs at least " +
                std::to_string(ReducedModelParameters::kCount) + " published numbers, got " +
                std::to_string(numbers));
  }
  for (Direction direction : kDirections) {
    const bool has_baffle = std::any_of(rows.begin(), rows.end(), [&](const PublishedUplift& r) {
      return r.point.direction == direction && r.point.angle_deg;
    });
    if (!has_baffle) {
      throw Error("calibrating the reduced model needs a published row with a baffle for " +
                  to_string(direction));
    }
  }
}

}  // namespace

std::vector<PublishedUplift> read_published_uplifts(const std::string& csv_path) {
  std::ifstream file(csv_path);
  if (!file) throw Error("cannot open published uplifts " + csv_path);
  std::vector<PublishedUplift> rows;
  std::map<std::string, std::size_t> column;
  int line_number = 0;
  for (std::string line; std::getline(file, line);) {
    ++line_number;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) {
      continue;
    }
    const std::vector<std::string> fields = split_csv_line(line);
    const std::string where = csv_path + ":" + std::to_string(line_number);
    if (column.empty()) {
      for (std::size_t i = 0; i < fields.size(); ++i) column[fields[i]] = i;
      for (const char* name :
           {"direction", "angle_deg", "speed_kmh", "uplift_N", "baffle_lift_N"}) {
        if (!column.count(name)) throw Error(where + ": header lacks column '" + name + "'");
      }
      continue;
    }
    auto field = [&](const std::string& name) {
      const auto it = column.find(name);
      if (it == column.end() || it->second >= fields.size()) return std::string();
      return fields[it->second];
    };
    PublishedUplift row;
    row.point.direction = parse_direction(field("direction"));
    if (!field("angle_deg").empty()) row.point.angle_deg = parse_number(field("angle_deg"), where);
    row.point.speed_kmh = parse_number(field("speed_kmh"), where);
    row.uplift_N = parse_number(field("uplift_N"), where);
    if (!field("baffle_lift_N").empty()) {
      row.baffle_lift_N = parse_number(field("baffle_lift_N"), where);
    }
    row.source = field("source");
    rows.push_back(row);
  }
  if (rows.empty()) throw Error("no published rows in " + csv_path);
  return rows;
}

CalibrationResult calibrate_reduced_model(const std::vector<PublishedUplift>& rows,
                                          double reference_speed_kmh) {
  check_rows(rows, reference_speed_kmh);
  const double q_ref_Pa = dynamic_pressure_Pa(reference_speed_kmh);
  Packed p = generic_start(rows);

  ceres::Problem problem;
  std::vector<CalibrationResidual> residuals;
  std::vector<PublishedResidual> functors;
  for (const PublishedUplift& row : rows) {
    const double q_Pa = dynamic_pressure_Pa(row.point.speed_kmh);
    const Direction direction = row.point.direction;
    functors.push_back({direction, row.point.angle_deg, q_Pa, q_ref_Pa, false, row.uplift_N});
    residuals.push_back({row.point, "uplift_N", row.source, row.uplift_N, 0.0});
    if (row.baffle_lift_N && row.point.angle_deg) {
      functors.push_back(
          {direction, row.point.angle_deg, q_Pa, q_ref_Pa, true, *row.baffle_lift_N});
      residuals.push_back({row.point, "baffle_lift_N", row.source, *row.baffle_lift_N, 0.0});
    }
  }
  for (const PublishedResidual& functor : functors) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PublishedResidual, 1, ReducedModelParameters::kCount>(
            new PublishedResidual(functor)),
        nullptr, p.data());
  }
  for (int i = 0; i < ReducedModelParameters::kCount; ++i) {
    problem.SetParameterLowerBound(p.data(), i, kLower[i]);
    problem.SetParameterUpperBound(p.data(), i, kUpper[i]);
  }

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 1000;
  options.function_tolerance = 1e-15;
  options.gradient_tolerance = 1e-15;
  options.parameter_tolerance = 1e-15;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  CalibrationResult result;
  result.parameters = ReducedModelParameters::unpack(p);
  result.parameters.reference_speed_kmh = reference_speed_kmh;
  result.converged = summary.IsSolutionUsable() && summary.termination_type == ceres::CONVERGENCE;
  result.iterations = static_cast<int>(summary.iterations.size());
  result.solver_report = summary.BriefReport();
  double sum_squares = 0.0;
  for (std::size_t i = 0; i < functors.size(); ++i) {
    double r = 0.0;
    functors[i](p.data(), &r);
    residuals[i].model_N = residuals[i].published_N + r;
    sum_squares += r * r;
    result.max_abs_N = std::max(result.max_abs_N, std::abs(r));
  }
  result.rms_N = std::sqrt(sum_squares / static_cast<double>(functors.size()));
  result.residuals = std::move(residuals);
  return result;
}

std::string format_residual_table(const CalibrationResult& result) {
  std::ostringstream out;
  char line[200];
  std::snprintf(line, sizeof line, "%-10s %7s %6s %-13s %-7s %10s %10s %9s\n", "direction", "angle",
                "km/h", "quantity", "source", "published", "model", "residual");
  out << line;
  for (const CalibrationResidual& r : result.residuals) {
    const std::string angle = r.point.angle_deg ? std::to_string(*r.point.angle_deg) : "none";
    std::snprintf(line, sizeof line, "%-10s %7.7s %6.1f %-13s %-7s %10.2f %10.2f %+9.3f\n",
                  to_string(r.point.direction).c_str(), angle.c_str(), r.point.speed_kmh,
                  r.quantity.c_str(), r.source.c_str(), r.published_N, r.model_N, r.residual_N());
    out << line;
  }
  std::snprintf(line, sizeof line, "rms %.3f N, max |residual| %.3f N over %zu published numbers\n",
                result.rms_N, result.max_abs_N, result.residuals.size());
  out << line;
  return out.str();
}

}  // namespace pantopt
