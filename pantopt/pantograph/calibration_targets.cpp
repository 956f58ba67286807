#include "pantopt/pantograph/calibration_targets.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "pantopt/core/error.hpp"
#include "pantopt/core/input_file.hpp"
#include "pantopt/pantograph/baffle_aero.hpp"

namespace pantopt::pantograph {
namespace {

constexpr double kPaperSpeed_kmh = 350.0;  // every table of the paper is at 350 km/h

constexpr const char* kOutputQuantities[] = {"drag_N", "strip_lift_N", "panhead_lift_N",
                                             "strip_drag_N", "panhead_drag_N"};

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

// A CSV with '#' comment lines and a header: one map column -> text per row, with "FILE:LINE".
struct CsvRow {
  std::map<std::string, std::string> fields;
  std::string where;
  double number(const std::string& column) const { return parse_number(text(column), where); }
  std::string text(const std::string& column) const {
    const auto it = fields.find(column);
    return it == fields.end() ? std::string() : it->second;
  }
};

std::vector<CsvRow> read_csv(const std::string& path, const std::vector<std::string>& required) {
  std::istringstream file(read_input_file(path, "calibration table"));
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
  int line_number = 0;
  for (std::string line; std::getline(file, line);) {
    ++line_number;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) {
      continue;
    }
    const std::vector<std::string> fields = split_csv_line(line);
    const std::string where = path + ":" + std::to_string(line_number);
    if (header.empty()) {
      header = fields;
      for (const std::string& name : required) {
        bool found = false;
        for (const std::string& column : header) found = found || column == name;
        if (!found) throw Error(where + ": header lacks column '" + name + "'");
      }
      continue;
    }
    CsvRow row{{}, where};
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) {
      row.fields[header[i]] = fields[i];
    }
    rows.push_back(row);
  }
  if (rows.empty()) throw Error("no rows in calibration table " + path);
  return rows;
}

CalibrationTarget target(const DesignPoint& point, const std::string& quantity, double value,
                         const std::string& source, double weight = 1.0) {
  return {point, quantity, value, calibration_tolerance(quantity, value), source, weight};
}

}  // namespace

double calibration_tolerance(const std::string& quantity, double value) {
  if (quantity == "uplift_N" || quantity == "strip_lift_N" || quantity == "panhead_lift_N") {
    return 3.0;
  }
  if (quantity == "baffle_lift_N") return 5.0;
  if (quantity == "drag_N" || quantity == "strip_drag_N" || quantity == "panhead_drag_N") {
    return 0.05 * std::abs(value);
  }
  throw Error("unknown calibration quantity '" + quantity +
              "'; known: uplift_N, baffle_lift_N, strip_lift_N, panhead_lift_N, drag_N, "
              "strip_drag_N, panhead_drag_N");
}

std::vector<CalibrationTarget> published_calibration_targets(const std::string& paper_dir) {
  std::vector<CalibrationTarget> targets;
  for (const CsvRow& row :
       read_csv(paper_dir + "/uplift_350kmh.csv",
                {"direction", "angle_deg", "speed_kmh", "uplift_N", "baffle_lift_N"})) {
    DesignPoint point;
    point.direction = parse_direction(row.text("direction"));
    if (!row.text("angle_deg").empty()) point.angle_deg = row.number("angle_deg");
    point.speed_kmh = row.number("speed_kmh");
    const std::string source = row.text("source").empty() ? "uplift" : row.text("source");
    const double weight = source == "table5" ? 2.0 : 1.0;
    targets.push_back(target(point, "uplift_N", row.number("uplift_N"), source, weight));
    if (point.angle_deg && !row.text("baffle_lift_N").empty()) {
      targets.push_back(
          target(point, "baffle_lift_N", row.number("baffle_lift_N"), source, weight));
    }
  }
  // Table 1: the finest mesh (most cells), knuckle-downstream, no baffle.
  const std::vector<CsvRow> mesh = read_csv(
      paper_dir + "/mesh_study.csv",
      {"cells_million", "strip_lift_N", "panhead_lift_N", "strip_drag_N", "panhead_drag_N"});
  const CsvRow* finest = &mesh.front();
  for (const CsvRow& row : mesh) {
    if (row.number("cells_million") > finest->number("cells_million")) finest = &row;
  }
  const DesignPoint down{std::nullopt, Direction::downstream, kPaperSpeed_kmh};
  for (const char* quantity :
       {"strip_lift_N", "panhead_lift_N", "strip_drag_N", "panhead_drag_N"}) {
    targets.push_back(target(down, quantity, finest->number(quantity), "table1"));
  }
  // Table 2: drag coefficient with S = 1 m^2.
  const double q_Pa = dynamic_pressure_Pa(kPaperSpeed_kmh);
  for (const CsvRow& row : read_csv(paper_dir + "/drag_validation.csv", {"direction", "cd_cfd"})) {
    const DesignPoint point{std::nullopt, parse_direction(row.text("direction")), kPaperSpeed_kmh};
    targets.push_back(target(point, "drag_N", row.number("cd_cfd") * q_Pa * 1.0, "table2"));
  }
  return targets;
}

std::vector<CalibrationTarget> calibration_targets_from_evaluations(
    const std::vector<Evaluation>& evaluations, const std::string& source_prefix) {
  std::vector<CalibrationTarget> targets;
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    const Evaluation& e = evaluations[i];
    if (!e.ok()) continue;
    const std::string source = source_prefix + std::to_string(i);
    targets.push_back(target(e.point, "uplift_N", *e.uplift_N, source));
    if (e.point.angle_deg && e.baffle_lift_N) {
      targets.push_back(target(e.point, "baffle_lift_N", *e.baffle_lift_N, source));
    }
    for (const char* quantity : kOutputQuantities) {
      const auto found = e.outputs.find(quantity);
      if (found != e.outputs.end()) {
        targets.push_back(target(e.point, quantity, found->second, source));
      }
    }
  }
  return targets;
}

}  // namespace pantopt::pantograph
