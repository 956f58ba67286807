#include "pantopt/app/optimum_report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "pantopt/core/number_text.hpp"

namespace pantopt::app {
namespace {

nlohmann::json per_direction(double downstream, double upstream) {
  return {{"downstream", downstream}, {"upstream", upstream}};
}

// JSON has no infinity: an undefined root sd (flat mismatch) is written as null.
nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json broken_limits_json(const std::vector<optimize::BrokenLimit>& broken) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& b : broken)
    list.push_back({{"direction", to_string(b.direction)},
                    {"limit", optimize::to_string(b.limit)},
                    {"contact_N", b.contact_N},
                    {"limit_N", b.limit_N},
                    {"by_N", b.by_N},
                    {"message", b.message}});
  return list;
}

}  // namespace

nlohmann::json to_json(const optimize::Optimum& optimum, const std::string& model, double speed_kmh,
                       double static_uplift_N) {
  return {{"angle_deg", optimum.angle_deg},
          {"uplift_N", per_direction(optimum.down.uplift_N, optimum.up.uplift_N)},
          {"uplift_sd_N", per_direction(optimum.down.uplift_sd_N, optimum.up.uplift_sd_N)},
          {"contact_N", per_direction(optimum.down.contact_N, optimum.up.contact_N)},
          {"window_N", {optimum.window.min_N, optimum.window.max_N}},
          {"window_extrapolated", optimum.window.extrapolated},
          {"feasible", optimum.feasible},
          {"status", optimum.status},
          {"model", model},
          {"speed_kmh", speed_kmh},
          {"static_uplift_N", static_uplift_N},
          {"mismatch_N", optimum.mismatch_N},
          {"mismatch_sd_N", optimum.mismatch_sd_N},
          {"root_sd_deg", finite_or_null(optimum.root_sd_deg)},
          {"active_constraints", optimum.active_constraints},
          {"broken_limits", broken_limits_json(optimum.broken_limits)},
          {"violation_N", optimum.violation_N}};
}

bool has_empty_window(const optimize::Optimum& optimum) {
  return !optimum.feasible && optimum.window.min_N > optimum.window.max_N;
}

void print_optimum(std::ostream& out, const optimize::Optimum& optimum, double speed_kmh) {
  out << std::fixed << std::setprecision(3);
  if (optimum.feasible)
    out << "optimal baffle angle " << optimum.angle_deg << " deg (sd " << optimum.root_sd_deg
        << " deg) at " << format_round_trip(speed_kmh) << " km/h\n";
  else
    out << "INFEASIBLE: no baffle angle keeps both directions inside the window; least-violating "
           "angle "
        << optimum.angle_deg << " deg at " << format_round_trip(speed_kmh) << " km/h\n";
  out << std::setprecision(2);
  out << "  window " << optimum.window.min_N << " - " << optimum.window.max_N << " N"
      << (has_empty_window(optimum) ? " (empty: its min is above its max, so no angle meets it)"
                                    : "")
      << (optimum.window.extrapolated ? " (extrapolated beyond the speeds it is given for)" : "")
      << "\n";
  out << "  downstream uplift " << optimum.down.uplift_N << " +/- " << optimum.down.uplift_sd_N
      << " N, contact " << optimum.down.contact_N << " N\n";
  out << "  upstream   uplift " << optimum.up.uplift_N << " +/- " << optimum.up.uplift_sd_N
      << " N, contact " << optimum.up.contact_N << " N\n";
  out << "  mismatch " << optimum.mismatch_N << " +/- " << optimum.mismatch_sd_N << " N; Ipopt "
      << optimum.status << "\n";
  for (const auto& active : optimum.active_constraints) out << "  active: " << active << "\n";
  for (const auto& broken : optimum.broken_limits) out << "  broken: " << broken.message << "\n";
  out.unsetf(std::ios::floatfield);
}

void add_in_force(nlohmann::json& document, const ContactWindow& window,
                  const StaticUplift& static_uplift, double speed_kmh) {
  const WindowLimits limits = window.limits_at(speed_kmh);
  document["window"] = {{"kind", to_string(window.kind())},
                        {"describe", window.describe()},
                        {"min_N", limits.min_N},
                        {"max_N", limits.max_N},
                        {"extrapolated", limits.extrapolated}};
  document["static_uplift"] = {{"kind", static_uplift.is_constant() ? "constant" : "table"},
                               {"describe", static_uplift.describe()},
                               {"extrapolated", static_uplift.extrapolates(speed_kmh)}};
}

void print_in_force(std::ostream& out, const ContactWindow& window,
                    const StaticUplift& static_uplift, double speed_kmh) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(2) << "  static uplift " << static_uplift.at(speed_kmh)
       << " N";
  if (!static_uplift.is_constant())
    text << " at " << format_compact(speed_kmh) << " km/h (" << static_uplift.describe()
         << (static_uplift.extrapolates(speed_kmh) ? "; outside its speeds, the nearest row held"
                                                   : "")
         << ")";
  text << "\n  window in force: " << window.describe();
  if (window.kind() == ContactWindow::Kind::table && window.limits_at(speed_kmh).extrapolated)
    text << " (outside its speeds, the nearest row held)";
  out << text.str() << "\n";
}

void add_basis(nlohmann::json& document, const AnswerBasis& basis) {
  if (basis.problem_source != "defaults") {
    document["problem_source"] = basis.problem_source;
    document["problem_overrides"] = basis.problem_overrides;
  }
  if (basis.speed_model) add_speed_model(document, *basis.speed_model);
}

void add_speed_model(nlohmann::json& document, const SpeedModelBasis& m) {
  document["speed_model"] = m.kind;
  document["stored_speeds_kmh"] = m.stored_speeds_kmh;
  document["air_density_kg_m3"] = m.air_density_kg_m3;
  document["extrapolated"] = m.extrapolated;
  document["assumptions"] = m.assumptions;
}

void add_band(nlohmann::json& document, const std::optional<AngleBand>& band, bool contiguous) {
  document["band_deg"] =
      band ? nlohmann::json::array({band->min_deg, band->max_deg}) : nlohmann::json(nullptr);
  document["band_contiguous"] = contiguous;
}

void print_basis(std::ostream& out, const AnswerBasis& basis) {
  out << "  problem: " << basis.problem_source;
  if (!basis.problem_text.empty()) out << " (" << basis.problem_text << ")";
  if (!basis.problem_overrides.empty()) {
    out << "; given on the command line:";
    for (const auto& o : basis.problem_overrides) out << " " << o;
  }
  out << "\n";
  if (basis.speed_model) print_speed_model(out, *basis.speed_model);
}

void print_speed_model(std::ostream& out, const SpeedModelBasis& m) {
  std::string speeds;
  for (double v : m.stored_speeds_kmh) speeds += (speeds.empty() ? "" : ", ") + format_compact(v);
  out << "  speed model: uplift coefficient U/q over "
      << (m.kind == "one-speed" ? "the angle" : "angle and speed") << " (" << m.kind
      << "), stored speeds " << speeds << " km/h, rho " << format_compact(m.air_density_kg_m3)
      << " kg/m^3" << (m.extrapolated ? ", EXTRAPOLATED in speed" : "") << "\n";
  for (const auto& a : m.assumptions) out << "  assumption: " << a << "\n";
}

}  // namespace pantopt::app
