#include "pantopt/app/evaluation_json.hpp"

#include <cmath>

#include "pantopt/app/json_format.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/terminal_text.hpp"

namespace pantopt::app {
namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& value) {
  return value ? json(*value) : json(nullptr);
}

const json& field(const json& document, const char* name, const std::string& where) {
  const auto found = document.find(name);
  if (found == document.end()) throw Error(where + ": no field '" + name + "'");
  return *found;
}

std::string text(const json& document, const char* name, const std::string& where) {
  const json& value = field(document, name, where);
  if (!value.is_string()) throw Error(where + ": field '" + name + "' is not a string");
  return value.get<std::string>();
}

std::optional<double> number(const json& document, const char* name, const std::string& where) {
  const json& value = field(document, name, where);
  if (value.is_null()) return std::nullopt;
  if (!value.is_number() || !std::isfinite(value.get<double>()))
    throw Error(where + ": field '" + name + "' is not a finite number or null");
  return value.get<double>();
}

}  // namespace

json evaluation_json(const StoredEvaluation& row) {
  const Evaluation& e = row.evaluation;
  json outputs = json::object();
  for (const auto& [name, value] : e.outputs) outputs[name] = value;
  json components = nullptr;
  if (!e.components_json.empty()) {
    components = json::parse(e.components_json, nullptr, false);
    if (components.is_discarded()) components = e.components_json;  // kept as its text
  }
  return {{"campaign", row.campaign},
          {"fingerprint", row.fingerprint},
          {"angle_deg", optional_number(e.point.angle_deg)},
          {"direction", to_string(e.point.direction)},
          {"speed_kmh", e.point.speed_kmh},
          {"status", to_string(e.status)},
          {"uplift_N", optional_number(e.uplift_N)},
          {"baffle_lift_N", optional_number(e.baffle_lift_N)},
          {"outputs", outputs},
          {"components", components},
          {"source", e.source},
          {"message", e.message},
          {"started_at", e.started_at},
          {"finished_at", e.finished_at},
          {"run_dir", e.run_dir},
          {"job_id", e.job_id.empty() ? json(nullptr) : json(e.job_id)},
          {"attempt", e.attempt}};
}

StoredEvaluation evaluation_from_json(const json& document, const std::string& where) {
  if (!document.is_object()) throw Error(where + ": not a JSON object");
  StoredEvaluation row;
  row.campaign = text(document, "campaign", where);
  row.fingerprint = text(document, "fingerprint", where);
  Evaluation& e = row.evaluation;
  try {
    e.point.direction = parse_direction(text(document, "direction", where));
    e.status = parse_evaluation_status(text(document, "status", where));
  } catch (const Error& error) {
    const std::string message = error.what();
    throw Error(message.rfind(where, 0) == 0 ? message : where + ": " + message);
  }
  // Throws naming the field when `out_of_range` (angle_out_of_range(), ...) says why.
  const auto check_plausible = [&](const char* name, const std::string& out_of_range) {
    if (!out_of_range.empty()) throw Error(where + ": field '" + name + "' " + out_of_range);
  };
  e.point.angle_deg = number(document, "angle_deg", where);
  if (e.point.angle_deg) check_plausible("angle_deg", angle_out_of_range(*e.point.angle_deg));
  const auto speed = number(document, "speed_kmh", where);
  if (!speed) throw Error(where + ": field 'speed_kmh' is null");
  check_plausible("speed_kmh", speed_out_of_range(*speed));
  e.point.speed_kmh = *speed;
  e.uplift_N = number(document, "uplift_N", where);
  if (e.status == EvaluationStatus::ok && !e.uplift_N)
    throw Error(where + ": status ok but uplift_N is null");
  e.baffle_lift_N = number(document, "baffle_lift_N", where);
  const json& outputs = field(document, "outputs", where);
  if (!outputs.is_object()) throw Error(where + ": field 'outputs' is not an object");
  for (const auto& [name, value] : outputs.items()) {
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      throw Error(where + ": output " + quoted_value(name) + " is not a finite number");
    e.outputs[name] = value.get<double>();
  }
  const json& components = field(document, "components", where);
  if (components.is_string())
    e.components_json = components.get<std::string>();
  else if (!components.is_null())
    e.components_json = json_text(components);
  e.source = text(document, "source", where);
  e.message = text(document, "message", where);
  e.started_at = text(document, "started_at", where);
  e.finished_at = text(document, "finished_at", where);
  e.run_dir = text(document, "run_dir", where);
  const json& job_id = field(document, "job_id", where);
  if (job_id.is_string())
    e.job_id = job_id.get<std::string>();
  else if (!job_id.is_null())
    throw Error(where + ": field 'job_id' is not a string or null");
  const json& attempt = field(document, "attempt", where);
  if (!attempt.is_number_integer() || attempt.get<long long>() < 1)
    throw Error(where + ": field 'attempt' is not a whole number >= 1");
  e.attempt = attempt.get<int>();
  return row;
}

}  // namespace pantopt::app
