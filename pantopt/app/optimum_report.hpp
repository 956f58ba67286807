// JSON and text forms of an equalisation Optimum, shared by `pantopt optimize` and `pantopt run`.
//
// JSON fields: angle_deg, uplift_N {downstream, upstream}, uplift_sd_N {...}, contact_N {...},
// window_N [min, max], window_extrapolated, feasible, status, model, speed_kmh, static_uplift_N,
// mismatch_N, mismatch_sd_N, root_sd_deg, active_constraints, broken_limits ([{direction, limit
// ("min" | "max"), contact_N, limit_N, by_N, message}]), violation_N; docs/json.md has them all.
// Every answer of optimize, sweep and run adds what it was held to at its speed (add_in_force()):
// window {kind ("fixed" | "en50367-ac" | "table"), describe, min_N, max_N, extrapolated} and
// static_uplift {kind ("constant" | "table"), describe, extrapolated} beside static_uplift_N, the
// static uplift at that speed; the text forms print them with print_in_force().
//
// `pantopt optimize` adds what the answer rests on (AnswerBasis, add_basis()), each key only when
// it says something beyond today's per-speed answer to the paper's defaults:
//   problem_source ("campaign NAME") and problem_overrides (the options given that replaced the
//   campaign's values) when a campaign's file gave the problem;
//   speed_model ("one-speed" | "angle-and-speed"), stored_speeds_kmh, air_density_kg_m3,
//   extrapolated (the speed lies outside the speeds evaluated in both directions) and assumptions
//   (sentences; the v^2 scaling for one stored speed, empty otherwise) when the uplift at the speed
//   comes from the uplift-coefficient model (doe/speed_model.hpp) instead of evaluations at that
//   speed alone.
//
// `pantopt sweep` adds, per speed, the band of angles inside the window (add_band()): band_deg
// [min, max] or null when no angle within the bounds is inside, and band_contiguous (false when
// some angle between the band's edges is outside).
//
// Example:
//   #include <iostream>
//   optimize::Optimum optimum;  // from optimize::EqualisationSolver::run()
//   nlohmann::json document = to_json(optimum, "kriging", 350.0, 80.0);
//   AnswerBasis basis;
//   basis.problem_source = "campaign paper-350";
//   add_basis(document, basis);
//   std::cout << document.dump(2) << "\n";
//   add_in_force(document, ContactWindow::parse("200=110:160,400=110:180"),
//                StaticUplift::parse("200=70,350=80"), 350.0);
//   print_optimum(std::cout, optimum, 350.0);
//   print_in_force(std::cout, ContactWindow::paper_default(), StaticUplift::constant(80.0), 350.0);
//   print_basis(std::cout, basis);
//   add_band(document, AngleBand{-3.0, 12.5}, true);
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "pantopt/core/contact_window.hpp"
#include "pantopt/core/static_uplift.hpp"
#include "pantopt/optimize/equalisation.hpp"

namespace pantopt::app {

nlohmann::json to_json(const optimize::Optimum& optimum, const std::string& model, double speed_kmh,
                       double static_uplift_N);
void print_optimum(std::ostream& out, const optimize::Optimum& optimum, double speed_kmh);
// The window of the answer holds no contact force (its min above its max, the answer infeasible;
// a window empty by less than the solver's feasibility tolerance is reached, and is not this).
bool has_empty_window(const optimize::Optimum& optimum);

// The window and the static uplift in force at speed_kmh: JSON keys "window" and "static_uplift"
// (see the top of this file); text lines "  static uplift 75.00 N at 300 km/h (table over ...)"
// and "  window in force: table over ... (held outside its speeds)".
void add_in_force(nlohmann::json& document, const ContactWindow& window,
                  const StaticUplift& static_uplift, double speed_kmh);
void print_in_force(std::ostream& out, const ContactWindow& window,
                    const StaticUplift& static_uplift, double speed_kmh);

// How the uplift at the requested speed was modelled, when not from evaluations there alone.
struct SpeedModelBasis {
  std::string kind;  // doe::to_string(SpeedModelKind): "one-speed" | "angle-and-speed"
  std::vector<double> stored_speeds_kmh;
  double air_density_kg_m3 = 0.0;
  bool extrapolated = false;
  // What `extrapolated` is judged against, for warnings: "stored speeds (250-400 km/h)", or
  // "speeds evaluated in both directions (250-300 km/h)" when a direction's range is narrower.
  std::string evaluated_speeds;
  std::vector<std::string> assumptions;
};

struct AnswerBasis {
  // "defaults" or "campaign NAME"; written to JSON only when it is a campaign.
  std::string problem_source = "defaults";
  std::vector<std::string> problem_overrides;  // e.g. "--static-uplift"
  std::string problem_text;                    // "static uplift 70 N, window ..., angles ..."
  std::optional<SpeedModelBasis> speed_model;
};

void add_basis(nlohmann::json& document, const AnswerBasis& basis);
// speed_model, stored_speeds_kmh, air_density_kg_m3, extrapolated, assumptions.
void add_speed_model(nlohmann::json& document, const SpeedModelBasis& model);

// A closed range of baffle angles, in deg.
struct AngleBand {
  double min_deg = 0.0;
  double max_deg = 0.0;
};

// Adds band_deg ([min, max], or null without a band) and band_contiguous.
void add_band(nlohmann::json& document, const std::optional<AngleBand>& band, bool contiguous);
// Lines "  problem: ...", "  speed model: ..." and one "  assumption: ..." per assumption.
void print_basis(std::ostream& out, const AnswerBasis& basis);
// The speed model line and its assumptions, as print_basis() ends.
void print_speed_model(std::ostream& out, const SpeedModelBasis& model);

}  // namespace pantopt::app
