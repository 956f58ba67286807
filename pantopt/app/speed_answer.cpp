#include "pantopt/app/speed_answer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pantopt/app/number_checks.hpp"
#include "pantopt/core/direction.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/speed.hpp"
#include "pantopt/doe/direction_models.hpp"

namespace pantopt::app {
namespace {

std::pair<double, double> parse_angle_range(const std::string& text) {
  const auto colon = text.find(':', 1);  // skip a leading minus sign
  if (colon != std::string::npos) {
    const auto lo = parse_finite_number(text.substr(0, colon));
    const auto hi = parse_finite_number(text.substr(colon + 1));
    if (lo && hi && *lo < *hi) {
      for (const double angle : {*lo, *hi}) {
        const std::string out_of_range = angle_out_of_range(angle);
        if (!out_of_range.empty()) throw Error("'" + text + "': an angle " + out_of_range);
      }
      return {*lo, *hi};
    }
  }
  throw Error("'" + text + "': expected MIN:MAX in deg with MIN < MAX, e.g. -17:17");
}

// "stored speeds (250-400 km/h)", or "speeds evaluated in both directions (250-300 km/h)" when a
// direction's range is narrower than the store's.
std::string evaluated_speeds_text(const doe::SpeedModels& models) {
  const auto& stored = models.stored_speeds_kmh();
  const auto [lowest, highest] = models.evaluated_range_kmh();
  const auto range = [](double from, double to) {
    return format_compact(from) + (same_speed(from, to) ? "" : "-" + format_compact(to)) + " km/h";
  };
  if (lowest > highest + kSpeedToleranceKmh)  // the directions' speeds do not overlap
    return "speeds evaluated in both directions (none: the stored speeds are " +
           range(stored.front(), stored.back()) + ")";
  const bool both = same_speed(lowest, stored.front()) && same_speed(highest, stored.back());
  return std::string(both ? "stored speeds (" : "speeds evaluated in both directions (") +
         range(lowest, highest) + ")";
}

// The evaluations' baffle speeds are V alone: the per-speed model applies.
bool only_at_speed(const std::vector<double>& stored_speeds_kmh, double speed_kmh) {
  return stored_speeds_kmh.empty() ||
         (stored_speeds_kmh.size() == 1 && same_speed(stored_speeds_kmh.front(), speed_kmh));
}

std::string problem_text(const StaticUplift& static_uplift, const ContactWindow& window,
                         double angle_min, double angle_max) {
  return "static uplift " + static_uplift.describe() + ", window " + window.describe() +
         ", angles " + format_compact(angle_min) + ".." + format_compact(angle_max) + " deg";
}

}  // namespace

void add_speed_model_options(CLI::App& command, ProblemOptions& options) {
  command
      .add_option("--air-density", options.air_density_kg_m3,
                  "Air density in kg/m^3 for the uplift-coefficient model over speed (default: the "
                  "campaign's air_density_kg_m3, else 1.225), from " +
                      format_compact(pantograph::kMinAirDensity_kg_m3) + " to " +
                      format_compact(pantograph::kMaxAirDensity_kg_m3))
      ->transform(
          number_from_to(pantograph::kMinAirDensity_kg_m3, pantograph::kMaxAirDensity_kg_m3))
      ->capture_default_str();
  command
      .add_option("--noise-over-speed", options.noise_over_speed,
                  "How the evaluations' noise varies with speed, for the uplift-coefficient model "
                  "over speed when it fits a nugget: force (constant in N) or coefficient "
                  "(proportional to the dynamic pressure) (default: the campaign's "
                  "noise_over_speed, else force)")
      ->check(CLI::IsMember(doe::speed_noise_names()))
      ->capture_default_str();
}

void add_problem_options(CLI::App& command, ProblemOptions& options) {
  command
      .add_option(
          "--static-uplift", options.static_uplift,
          "Static uplift: N (>= 0), or a table over speed SPEED=N,SPEED=N,... in km/h and N "
          "(e.g. 200=70,350=80), interpolated, held outside (default: the campaign's, else "
          "the paper's)")
      ->check(parsed_by(StaticUplift::parse, "static uplift"))
      ->capture_default_str();
  command
      .add_option("--window", options.window,
                  "Contact-force window: MIN:MAX in N, en50367-ac[:LOWER], or a table over speed "
                  "SPEED=MIN:MAX,SPEED=MIN:MAX,... (e.g. 200=110:160,400=110:180), interpolated, "
                  "held outside (default: the campaign's, else the paper's)")
      ->check(parsed_by(ContactWindow::parse, "contact window"))
      ->capture_default_str();
  command
      .add_option("--angles", options.angles,
                  "Baffle angle bounds MIN:MAX in deg (default: the campaign's, else the paper's)")
      ->check(parsed_by(parse_angle_range, "angle range"))
      ->capture_default_str();
  add_speed_model_options(command, options);
  command
      .add_option("--robust", options.robust_k,
                  "Hold mean contact +/- K predictive sd inside the window in each direction, "
                  "K from 0 to " +
                      format_compact(kMaxRobustK) + " (default 0: the mean)")
      ->transform(number_from_to(0.0, kMaxRobustK))
      ->capture_default_str();
}

GivenProblem check_given_problem(const ProblemOptions& options, const StudyOptions& study) {
  GivenProblem given;
  if (study.was_given("--static-uplift")) {
    try {
      given.static_uplift = StaticUplift::parse(options.static_uplift);
    } catch (const Error& e) {
      throw Error(std::string("--static-uplift: ") + e.what());
    }
  }
  if (study.was_given("--window")) given.window = ContactWindow::parse(options.window);
  if (study.was_given("--angles")) given.angles_deg = parse_angle_range(options.angles);
  return given;
}

ResolvedProblem resolve_problem(const GivenProblem& given, const ProblemOptions& options,
                                const StudyOptions& study, const StudyProblem& stored,
                                const std::vector<std::string>& override_names) {
  ResolvedProblem result;
  result.static_uplift = given.static_uplift.value_or(stored.problem.static_uplift);
  result.window = given.window.value_or(stored.problem.window);
  result.air_density_kg_m3 = study.was_given("--air-density") ? options.air_density_kg_m3
                                                              : stored.problem.air_density_kg_m3;
  result.noise_over_speed = study.was_given("--noise-over-speed")
                                ? doe::parse_speed_noise(options.noise_over_speed)
                                : stored.problem.noise_over_speed;
  const auto [angle_min, angle_max] = given.angles_deg.value_or(
      std::pair<double, double>{stored.problem.angle_min_deg, stored.problem.angle_max_deg});
  result.angle_min_deg = angle_min;
  result.angle_max_deg = angle_max;
  result.surrogate = surrogate_options(study, stored);
  result.trend_given = study.was_given("--trend");
  result.print_ipopt = options.verbose_ipopt;
  result.robust_k = options.robust_k;
  result.basis.problem_source = stored.source;
  result.basis.problem_text =
      problem_text(result.static_uplift, result.window, angle_min, angle_max);
  if (result.robust_k > 0.0)
    result.basis.problem_text += ", robust K=" + format_compact(result.robust_k) +
                                 ": contact +/- " + format_compact(result.robust_k) +
                                 " sd in the window";
  if (stored.campaign)
    for (const auto& option : override_names)
      if (study.was_given(option)) result.basis.problem_overrides.push_back(option);
  return result;
}

std::optional<AngleBand> SpeedAnswer::band(bool* contiguous) const {
  const optimize::EqualisationSolver solver(problem, *models[index(Direction::downstream)],
                                            *models[index(Direction::upstream)]);
  const double lo = problem.angle_min_deg, hi = problem.angle_max_deg;
  const auto angle_at = [&](int i) {
    return i == kBandGridIntervals ? hi : lo + (hi - lo) * i / kBandGridIntervals;
  };
  const auto inside = [&](double angle_deg) { return solver.at(angle_deg).feasible; };
  std::vector<char> on_grid(kBandGridIntervals + 1);
  // The outermost inside angles: grid angles, and the answer's own angle when it is inside (a
  // window touched at the equal-uplift angle alone can leave no grid angle inside).
  std::optional<double> first_deg, last_deg;
  const auto take = [&](double angle_deg) {
    if (!first_deg || angle_deg < *first_deg) first_deg = angle_deg;
    if (!last_deg || angle_deg > *last_deg) last_deg = angle_deg;
  };
  for (int i = 0; i <= kBandGridIntervals; ++i)
    if ((on_grid[i] = inside(angle_at(i)))) take(angle_at(i));
  const double own_deg = std::clamp(optimum.angle_deg, lo, hi);
  if (optimum.feasible && inside(own_deg)) take(own_deg);
  if (contiguous) *contiguous = true;
  if (!first_deg) return std::nullopt;

  // Bisection between an inside angle and the outside grid angle next to it (none beyond a bound).
  const auto edge = [&](double in_deg, double out_deg) {
    while (std::abs(out_deg - in_deg) > kBandEdgeToleranceDeg) {
      const double mid = 0.5 * (in_deg + out_deg);
      (inside(mid) ? in_deg : out_deg) = mid;
    }
    return in_deg;
  };
  // Every grid angle below the lowest or above the highest inside angle is outside.
  int below = -1, above = kBandGridIntervals + 1;
  for (int i = 0; i <= kBandGridIntervals; ++i) {
    if (angle_at(i) < *first_deg) below = i;
    if (angle_at(i) > *last_deg && above > kBandGridIntervals) above = i;
  }
  AngleBand band;
  band.min_deg = below < 0 ? lo : edge(*first_deg, angle_at(below));
  band.max_deg = above > kBandGridIntervals ? hi : edge(*last_deg, angle_at(above));
  if (contiguous)
    for (int i = 0; i <= kBandGridIntervals; ++i)
      if (angle_at(i) > band.min_deg && angle_at(i) < band.max_deg && !on_grid[i])
        *contiguous = false;
  return band;
}

nlohmann::json SpeedAnswer::to_json(const std::string& model_name) const {
  auto document = app::to_json(optimum, model_name, speed_kmh, problem.static_uplift_N);
  add_in_force(document, window, static_uplift, speed_kmh);
  add_basis(document, basis);
  if (problem.robust_k > 0.0) document["robust_k"] = problem.robust_k;  // K = 0: today's keys
  return document;
}

SpeedAnswers::SpeedAnswers(std::vector<Evaluation> evaluations, ResolvedProblem problem)
    : evaluations_(std::move(evaluations)),
      stored_speeds_kmh_(doe::stored_speeds_kmh(evaluations_)),
      problem_(std::move(problem)) {}

SpeedAnswer SpeedAnswers::models_at(double speed_kmh, std::ostream& warnings) {
  SpeedAnswer answer;
  answer.speed_kmh = speed_kmh;
  answer.basis = problem_.basis;
  if (only_at_speed(stored_speeds_kmh_, speed_kmh)) {
    auto per_speed = doe::fit_direction_models(evaluations_, speed_kmh, problem_.surrogate);
    for (Direction d : kDirections) answer.models[index(d)] = std::move(per_speed.models[index(d)]);
  } else {
    if (!speed_models_) {
      doe::SpeedModelSettings settings;
      settings.surrogate = problem_.surrogate;
      // The (angle, speed) model's trend: linear unless --trend says otherwise.
      if (problem_.trend_given) settings.trend_with_speed = problem_.surrogate.trend;
      settings.air_density_kg_m3 = problem_.air_density_kg_m3;
      settings.noise = problem_.noise_over_speed;
      speed_models_ = doe::fit_speed_models(evaluations_, settings);
    }
    const auto& speed_models = *speed_models_;
    for (Direction d : kDirections) answer.models[index(d)] = speed_models.at_speed(d, speed_kmh);
    SpeedModelBasis speed_basis;
    speed_basis.kind = doe::to_string(speed_models.kind());
    speed_basis.stored_speeds_kmh = speed_models.stored_speeds_kmh();
    speed_basis.air_density_kg_m3 = speed_models.air_density_kg_m3();
    speed_basis.extrapolated = speed_models.extrapolates(speed_kmh);
    speed_basis.evaluated_speeds = evaluated_speeds_text(speed_models);
    speed_basis.assumptions = speed_models.assumptions();
    if (speed_basis.extrapolated)
      warnings << "pantopt: warning: " << format_compact(speed_kmh) << " km/h is outside the "
               << speed_basis.evaluated_speeds
               << ": the uplift coefficient is extrapolated in speed\n";
    answer.basis.speed_model = std::move(speed_basis);
  }

  return answer;
}

SpeedAnswer SpeedAnswers::at(double speed_kmh, std::ostream& warnings) {
  SpeedAnswer answer = models_at(speed_kmh, warnings);
  answer.problem.angle_min_deg = problem_.angle_min_deg;
  answer.problem.angle_max_deg = problem_.angle_max_deg;
  answer.problem.static_uplift_N = problem_.static_uplift.at(speed_kmh);
  answer.problem.window = problem_.window.limits_at(speed_kmh);
  answer.window = problem_.window;
  answer.static_uplift = problem_.static_uplift;
  answer.problem.print_ipopt = problem_.print_ipopt;
  answer.problem.robust_k = problem_.robust_k;
  answer.optimum =
      optimize::EqualisationSolver(answer.problem, *answer.models[index(Direction::downstream)],
                                   *answer.models[index(Direction::upstream)])
          .run();
  return answer;
}

}  // namespace pantopt::app
