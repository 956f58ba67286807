#include "pantopt/doe/campaign/campaign_spec.hpp"

#include <toml++/toml.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "pantopt/core/did_you_mean.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/text_hash.hpp"
#include "pantopt/pantograph/component_statics_evaluator.hpp"
#include "pantopt/pantograph/model_evaluator.hpp"

namespace pantopt {
namespace {

namespace fs = std::filesystem;

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

// One table of the campaign file: typed, checked reads, with errors that name the file, the line,
// the table and the key.
class Table {
 public:
  Table(std::string file, const toml::table* table, std::string name)
      : file_(std::move(file)), table_(table), name_(std::move(name)) {}

  bool present() const { return table_ != nullptr; }
  bool has(const std::string& key) const { return node(key) != nullptr; }
  const toml::node* node(const std::string& key) const {
    return table_ ? table_->get(key) : nullptr;
  }

  [[noreturn]] void fail(const toml::source_region& where, const std::string& message) const {
    std::string location = file_;
    if (where.begin.line > 0) location += ":" + std::to_string(where.begin.line);
    throw Error(location + ": [" + name_ + "] " + message);
  }
  [[noreturn]] void fail_at(const std::string& key, const std::string& message) const {
    const toml::node* n = node(key);
    fail(n ? n->source() : where(), message);
  }
  // Where the table starts (line 0 when it is not in the file).
  toml::source_region where() const { return table_ ? table_->source() : toml::source_region{}; }

  // Every key must be one of `allowed`.
  void check_keys(const std::vector<std::string>& allowed) const {
    if (!table_) return;
    for (const auto& [key, value] : *table_) {
      const std::string name(key.str());
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        fail(key.source(), "unknown key '" + name + "'" + name_hint(name, allowed));
    }
  }

  void require(const std::string& key, const std::string& what) const {
    if (has(key)) return;
    if (!present())
      throw Error(file_ + ": missing table [" + name_ + "] (it needs " + key + ": " + what + ")");
    fail(where(), "missing required key '" + key + "' (" + what + ")");
  }

  std::optional<double> number(const std::string& key) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    return as_number(*n, key);
  }
  double number(const std::string& key, double fallback) const {
    return number(key).value_or(fallback);
  }
  double as_number(const toml::node& n, const std::string& what) const {
    double value = 0.0;
    if (auto i = n.as_integer())
      value = static_cast<double>(i->get());
    else if (auto f = n.as_floating_point())
      value = f->get();
    else
      fail(n.source(), what + " must be a number, got " + type_name(n));
    if (!std::isfinite(value)) fail(n.source(), what + " must be a finite number");
    return value;
  }

  std::optional<std::int64_t> integer(const std::string& key, std::int64_t min,
                                      std::int64_t max) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* i = n->as_integer();
    if (!i) fail(n->source(), key + " must be an integer, got " + type_name(*n));
    const std::int64_t value = i->get();
    if (value < min || value > max)
      fail(n->source(),
           key + " must be " +
               (max == std::numeric_limits<int>::max()
                    ? "at least " + std::to_string(min)
                    : "between " + std::to_string(min) + " and " + std::to_string(max)) +
               ", got " + std::to_string(value));
    return value;
  }
  int count(const std::string& key, int min, int fallback) const {
    return static_cast<int>(integer(key, min, std::numeric_limits<int>::max()).value_or(fallback));
  }

  std::optional<std::string> string(const std::string& key) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* s = n->as_string();
    if (!s) fail(n->source(), key + " must be a string, got " + type_name(*n));
    return s->get();
  }

  // A string that must be one of `names`.
  std::optional<std::string> choice(const std::string& key,
                                    const std::vector<std::string>& names) const {
    auto value = string(key);
    if (value && std::find(names.begin(), names.end(), *value) == names.end())
      fail_at(key, key + " \"" + *value + "\" is not known" + name_hint(*value, names));
    return value;
  }

  const toml::array& array(const std::string& key, const std::string& expected) const {
    const toml::node* n = node(key);
    if (!n) fail(where(), "missing required key '" + key + "' (" + expected + ")");
    const auto* a = n->as_array();
    if (!a) fail(n->source(), key + " must be " + expected + ", got " + type_name(*n));
    return *a;
  }

  std::vector<double> numbers(const std::string& key, const std::string& expected) const {
    std::vector<double> values;
    for (const toml::node& element : array(key, expected)) {
      if (!element.is_number())
        fail(element.source(),
             key + " must be " + expected + ", got an element that is " + type_name(element));
      values.push_back(as_number(element, key));
    }
    return values;
  }

  // A sub-table (an inline table such as direction_names = {...}).
  Table sub_table(const std::string& key) const {
    const toml::node* n = node(key);
    if (n && !n->is_table()) fail_at(key, key + " must be a table, got " + type_name(*n));
    return Table(file_, n ? n->as_table() : nullptr, name_ + "." + key);
  }
  const toml::table* raw() const { return table_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  const toml::table* table_;
  std::string name_;
};

const std::vector<std::string> kCommandKeys = {"argv",         "direction_names", "timeout_s",
                                               "kill_grace_s", "retries",         "env",
                                               "result_file",  "geometry"};

// Every table of a campaign file and its keys.
const std::map<std::string, std::vector<std::string>>& table_keys() {
  static const std::map<std::string, std::vector<std::string>> keys = [] {
    std::vector<std::string> evaluator = {"kind", "case", "parameters"};
    evaluator.insert(evaluator.end(), kCommandKeys.begin(), kCommandKeys.end());
    return std::map<std::string, std::vector<std::string>>{
        {"campaign", {"name", "store", "work_dir"}},
        {"problem",
         {"angle_deg", "directions", "speed_kmh", "static_uplift_N", "window", "window_N",
          "window_lower_N"}},
        {"evaluator", evaluator},
        {"executor", {"kind", "max_parallel"}},
        {"design", {"kind", "angles_deg", "points", "seed"}},
        {"refine", {"criterion", "tolerance_deg", "max_evaluations", "batch"}},
        {"surrogate", {"model", "kernel", "trend", "nugget"}}};
  }();
  return keys;
}

Table table_of(const toml::table& root, const std::string& file, const std::string& name) {
  const toml::node* n = root.get(name);
  if (n && !n->is_table())
    throw Error(file + ":" + std::to_string(n->source().begin.line) + ": '" + name +
                "' must be a table [" + name + "], got " + type_name(*n));
  return Table(file, n ? n->as_table() : nullptr, name);
}

void check_root(const toml::table& root, const std::string& file) {
  std::vector<std::string> tables;
  for (const auto& [table, keys] : table_keys()) tables.push_back(table);
  for (const auto& [key, value] : root) {
    const std::string name(key.str());
    const std::string where = file + ":" + std::to_string(key.source().begin.line) + ": ";
    if (table_keys().count(name)) continue;
    if (value.is_table())
      throw Error(where + "unknown table [" + name + "]" + name_hint(name, tables));
    std::string homes;
    for (const auto& [table, keys] : table_keys())
      if (std::find(keys.begin(), keys.end(), name) != keys.end())
        homes += (homes.empty() ? "[" : " or [") + table + "]";
    throw Error(where + "key '" + name + "' is outside any table (" +
                (homes.empty() ? "keys go in tables such as [campaign] and [problem]"
                               : "it belongs in " + homes) +
                ")");
  }
}

std::string absolute(const fs::path& base, const std::string& path) {
  return (base / fs::path(path)).lexically_normal().string();
}

void read_campaign(const Table& t, const fs::path& dir, CampaignSpec& spec) {
  t.check_keys(table_keys().at("campaign"));
  t.require("name", "the campaign's name in the results store");
  spec.name = *t.string("name");
  if (spec.name.empty()) t.fail_at("name", "name must not be empty");
  const std::string store = t.string("store").value_or(spec.name + ".db");
  if (store.empty()) t.fail_at("store", "store must name a file");
  spec.store_path = absolute(dir, store);
  if (auto work = t.string("work_dir")) {
    if (work->empty()) t.fail_at("work_dir", "work_dir must name a folder");
    spec.work_dir = absolute(dir, *work);
  } else {
    fs::path store_path(spec.store_path);
    spec.work_dir = (store_path.parent_path() / (store_path.stem().string() + ".work")).string();
  }
}

void read_window(const Table& t, ProblemSpec& problem) {
  const bool fixed = t.has("window_N");
  const bool named = t.has("window");
  if (fixed && named)
    t.fail_at("window", "give either window_N = [min, max] or window = \"en50367-ac\", not both");
  if (!fixed && !named)
    t.fail(t.where(),
           "missing required key 'window_N' (the contact-force window [min, max] in N) or "
           "'window' (\"en50367-ac\")");
  if (t.has("window_lower_N") && fixed)
    t.fail_at("window_lower_N",
              "window_lower_N goes with window = \"en50367-ac\"; window_N "
              "already gives the lower limit");
  // Only ContactWindow's own errors get the key and line here; the table reads report theirs.
  const auto make = [&](const char* key, const auto& build) {
    try {
      problem.window = build();
    } catch (const Error& e) {
      t.fail_at(key, e.what());
    }
  };
  if (fixed) {
    const std::string expected = "an array of two numbers [min, max] in N";
    const std::vector<double> limits = t.numbers("window_N", expected);
    if (limits.size() != 2)
      t.fail_at("window_N", "window_N must be " + expected + ", got " +
                                std::to_string(limits.size()) + " numbers");
    make("window_N", [&] { return ContactWindow::fixed(limits[0], limits[1]); });
    return;
  }
  const std::string rule = *t.string("window");
  if (t.has("window_lower_N")) {
    if (rule != "en50367-ac")
      t.fail_at("window_lower_N", "window_lower_N goes with window = \"en50367-ac\" only");
    const double lower_N = *t.number("window_lower_N");
    make("window_lower_N", [&] { return ContactWindow::en50367_ac(lower_N); });
  } else {
    make("window", [&] { return ContactWindow::parse(rule); });
  }
}

void read_problem(const Table& t, ProblemSpec& problem) {
  t.check_keys(table_keys().at("problem"));
  t.require("angle_deg", "the baffle angle range [min, max] in degrees");
  const std::string bounds = "an array of two numbers [min, max]";
  const std::vector<double> angles = t.numbers("angle_deg", bounds);
  if (angles.size() != 2)
    t.fail_at("angle_deg", "angle_deg must be " + bounds + ", got " +
                               std::to_string(angles.size()) + " numbers");
  if (!(angles[0] < angles[1]))
    t.fail_at("angle_deg", "angle_deg [min, max]: min " + format_compact(angles[0]) +
                               " must be below max " + format_compact(angles[1]));
  problem.angle_min_deg = angles[0];
  problem.angle_max_deg = angles[1];

  if (t.has("directions")) {
    problem.directions.clear();
    const std::string expected = "an array of direction names (\"downstream\", \"upstream\")";
    for (const toml::node& element : t.array("directions", expected)) {
      const auto* s = element.as_string();
      if (!s)
        t.fail(element.source(),
               "directions must be " + expected + ", got an element that is " + type_name(element));
      Direction d{};
      try {
        d = parse_direction(s->get());
      } catch (const Error& e) {
        t.fail(element.source(), std::string("directions: ") + e.what());
      }
      if (std::find(problem.directions.begin(), problem.directions.end(), d) !=
          problem.directions.end())
        t.fail(element.source(), "directions: " + to_string(d) + " is given twice");
      problem.directions.push_back(d);
    }
    if (problem.directions.empty()) t.fail_at("directions", "directions must not be empty");
  }

  t.require("speed_kmh", "the train speed in km/h, a number or an array of numbers");
  const toml::node& speed = *t.node("speed_kmh");
  if (speed.is_array())
    problem.speeds_kmh = t.numbers("speed_kmh", "a number or an array of numbers (km/h)");
  else if (speed.is_number())
    problem.speeds_kmh = {t.as_number(speed, "speed_kmh")};
  else
    t.fail_at("speed_kmh",
              "speed_kmh must be a number or an array of numbers (km/h), got " + type_name(speed));
  if (problem.speeds_kmh.empty()) t.fail_at("speed_kmh", "speed_kmh must not be an empty array");
  for (std::size_t i = 0; i < problem.speeds_kmh.size(); ++i) {
    if (!(problem.speeds_kmh[i] > 0.0))
      t.fail_at("speed_kmh",
                "speed_kmh must be positive, got " + format_compact(problem.speeds_kmh[i]));
    for (std::size_t j = 0; j < i; ++j)
      if (problem.speeds_kmh[j] == problem.speeds_kmh[i])
        t.fail_at("speed_kmh",
                  "speed_kmh: " + format_compact(problem.speeds_kmh[i]) + " is given twice");
  }

  t.require("static_uplift_N", "the static contact force in N");
  problem.static_uplift_N = *t.number("static_uplift_N");
  read_window(t, problem);
}

CommandSettings read_command(const Table& t, const fs::path& dir) {
  CommandSettings command;
  command.campaign_dir = dir.string();
  t.require("argv",
            "the command to run, an array of strings with placeholders such as "
            "{angle_deg}");
  const std::string expected = "an array of strings";
  for (const toml::node& element : t.array("argv", expected)) {
    const auto* s = element.as_string();
    if (!s)
      t.fail(element.source(),
             "argv must be " + expected + ", got an element that is " + type_name(element));
    command.argv.push_back(s->get());
  }
  if (command.argv.empty()) t.fail_at("argv", "argv must name a program (it is empty)");

  const Table names = t.sub_table("direction_names");
  names.check_keys({"downstream", "upstream"});
  for (Direction d : kDirections) {
    if (auto name = names.string(to_string(d))) {
      if (name->empty()) names.fail_at(to_string(d), to_string(d) + " must not be empty");
      command.direction_names[index(d)] = *name;
    }
  }

  if (auto timeout = t.number("timeout_s")) {
    if (!(*timeout > 0.0))
      t.fail_at("timeout_s",
                "timeout_s must be a positive number of seconds, got " + format_compact(*timeout));
    command.timeout_s = *timeout;
  }
  if (auto grace = t.number("kill_grace_s")) {
    if (*grace < 0.0) t.fail_at("kill_grace_s", "kill_grace_s must not be negative");
    command.kill_grace_s = *grace;
  }
  command.retries = t.count("retries", 0, command.retries);

  const Table env = t.sub_table("env");
  if (env.present()) {
    for (const auto& [key, value] : *env.raw()) {
      const std::string name(key.str());
      const auto* s = value.as_string();
      if (!s)
        env.fail(value.source(),
                 name + " must be a string (quote numbers), got " + type_name(value));
      if (name.empty() || name.find('=') != std::string::npos)
        env.fail(key.source(), "'" + name + "' is not a valid environment variable name");
      command.env[name] = s->get();
    }
  }
  if (auto file = t.string("result_file")) {
    if (file->empty()) t.fail_at("result_file", "result_file must name a file");
    command.result_file = *file;
  }

  try {
    CommandEvaluator check(command);  // placeholders are checked here, with the file's line
  } catch (const Error& e) {
    t.fail_at("argv", e.what());
  }
  return command;
}

void read_evaluator(const Table& t, const fs::path& dir, EvaluatorSpec& evaluator) {
  t.check_keys(table_keys().at("evaluator"));
  t.require("kind", "\"model\" or \"command\"");
  const std::string kind = *t.choice("kind", {"model", "command", "slurm"});
  if (kind == "slurm")
    t.fail_at("kind",
              "kind \"slurm\" is recognised but not supported by this build of pantopt; use kind = "
              "\"command\" (with [executor] kind = \"local\") or \"model\"");
  if (kind == "model") {
    evaluator.kind = EvaluatorKind::model;
    for (const std::string& key : kCommandKeys)
      if (t.has(key)) t.fail_at(key, key + " applies to kind = \"command\" only");
    evaluator.model_case = t.choice("case", {"paper"}).value_or(evaluator.model_case);
    if (auto parameters = t.string("parameters")) {
      if (parameters->empty()) t.fail_at("parameters", "parameters must name a file");
      evaluator.model_parameters = absolute(dir, *parameters);
    }
    return;
  }
  evaluator.kind = EvaluatorKind::command;
  for (const std::string key : {"case", "parameters"})
    if (t.has(key))
      t.fail_at(key, key + " applies to kind = \"model\" only (pass it to your command in argv)");
  evaluator.command = read_command(t, dir);
  if (auto geometry = t.string("geometry")) {
    if (geometry->empty()) t.fail_at("geometry", "geometry must name a pantograph geometry file");
    evaluator.geometry_path = absolute(dir, *geometry);
  }
}

void read_executor(const Table& t, ExecutorSpec& executor) {
  t.check_keys(table_keys().at("executor"));
  const std::string kind = t.choice("kind", {"local", "slurm"}).value_or("local");
  if (kind == "slurm")
    t.fail_at("kind",
              "kind \"slurm\" is recognised but not supported by this build of pantopt; use "
              "\"local\"");
  executor.max_parallel = t.count("max_parallel", 1, executor.max_parallel);
}

void read_design(const Table& t, const ProblemSpec& problem, DesignSpec& design) {
  t.check_keys(table_keys().at("design"));
  const std::string kind = t.choice("kind", {"explicit", "grid", "lhs", "sobol"})
                               .value_or(t.has("angles_deg") ? "explicit" : "grid");
  if (kind == "explicit") {
    design.kind = DesignKind::explicit_angles;
    t.require("angles_deg", "the initial baffle angles in degrees");
    for (const std::string key : {"points", "seed"})
      if (t.has(key))
        t.fail_at(key, key +
                           " applies to kind = \"grid\", \"lhs\" or \"sobol\"; angles_deg "
                           "lists the points");
    design.angles_deg = t.numbers("angles_deg", "an array of numbers (degrees)");
    if (design.angles_deg.empty()) t.fail_at("angles_deg", "angles_deg must not be empty");
    for (std::size_t i = 0; i < design.angles_deg.size(); ++i) {
      const double a = design.angles_deg[i];
      if (a < problem.angle_min_deg || a > problem.angle_max_deg)
        t.fail_at("angles_deg", "angles_deg: " + format_compact(a) + " is outside [problem] " +
                                    "angle_deg [" + format_compact(problem.angle_min_deg) + ", " +
                                    format_compact(problem.angle_max_deg) + "]");
      for (std::size_t j = 0; j < i; ++j)
        if (design.angles_deg[j] == a)
          t.fail_at("angles_deg", "angles_deg: " + format_compact(a) + " is given twice");
    }
    return;
  }
  if (t.has("angles_deg"))
    t.fail_at("angles_deg", "angles_deg goes with kind = \"explicit\", not \"" + kind + "\"");
  design.kind = kind == "grid"  ? DesignKind::grid
                : kind == "lhs" ? DesignKind::lhs
                                : DesignKind::sobol;
  design.points = t.count("points", kind == "grid" ? 2 : 1, design.points);
  if (t.has("seed") && kind != "lhs")
    t.fail_at("seed", "seed applies to kind = \"lhs\" only (\"" + kind + "\" is deterministic)");
  design.seed =
      static_cast<unsigned>(t.integer("seed", 0, std::int64_t{std::numeric_limits<unsigned>::max()})
                                .value_or(design.seed));
}

void read_refine(const Table& t, const ExecutorSpec& executor, RefineSpec& refine) {
  t.check_keys(table_keys().at("refine"));
  const auto criterion = t.choice("criterion", {"expected-feasibility", "contour-improvement"});
  if (criterion && *criterion == "contour-improvement")
    refine.criterion = doe::RefineCriterion::contour_improvement;
  if (auto tolerance = t.number("tolerance_deg")) {
    if (!(*tolerance > 0.0))
      t.fail_at("tolerance_deg",
                "tolerance_deg must be positive, got " + format_compact(*tolerance));
    refine.tolerance_deg = *tolerance;
  }
  refine.max_evaluations = t.count("max_evaluations", 0, refine.max_evaluations);
  refine.batch = t.count("batch", 1, executor.max_parallel);
}

void read_surrogate(const Table& t, SurrogateSpec& surrogate) {
  t.check_keys(table_keys().at("surrogate"));
  surrogate.model = t.choice("model", {"kriging", "linear", "quadratic"}).value_or(surrogate.model);
  surrogate.kernel =
      t.choice("kernel", {"matern52", "gaussian", "auto"}).value_or(surrogate.kernel);
  surrogate.trend =
      t.choice("trend", {"constant", "linear", "quadratic"}).value_or(surrogate.trend);
  const toml::node* nugget = t.node("nugget");
  if (!nugget) return;
  if (nugget->is_number()) {
    const double value = t.as_number(*nugget, "nugget");
    if (!(value > 0.0))
      t.fail_at("nugget",
                "nugget must be \"none\", \"estimated\", \"auto\" or a positive number, got " +
                    format_compact(value));
    surrogate.nugget = "fixed";
    surrogate.nugget_value = value;
    return;
  }
  if (!nugget->is_string())
    t.fail_at("nugget",
              "nugget must be \"none\", \"estimated\", \"auto\" or a positive number, got " +
                  type_name(*nugget));
  surrogate.nugget = *t.choice("nugget", {"none", "estimated", "auto"});
}

}  // namespace

CampaignSpec parse_campaign_spec(const std::string& text, const std::string& file,
                                 const std::string& campaign_dir) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(file));
  } catch (const toml::parse_error& e) {
    throw Error(file + ":" + std::to_string(e.source().begin.line) + ":" +
                std::to_string(e.source().begin.column) +
                ": TOML syntax error: " + std::string(e.description()));
  }
  const fs::path dir = fs::absolute(campaign_dir.empty() ? "." : campaign_dir).lexically_normal();

  CampaignSpec spec;
  spec.file = file;
  spec.campaign_dir = dir.string();
  if (!spec.campaign_dir.empty() && spec.campaign_dir.size() > 1 && spec.campaign_dir.back() == '/')
    spec.campaign_dir.pop_back();
  spec.text = text;
  spec.text_hash = fnv1a64_hex(text);

  check_root(root, file);
  read_campaign(table_of(root, file, "campaign"), spec.campaign_dir, spec);
  read_problem(table_of(root, file, "problem"), spec.problem);
  read_evaluator(table_of(root, file, "evaluator"), spec.campaign_dir, spec.evaluator);
  read_executor(table_of(root, file, "executor"), spec.executor);
  read_design(table_of(root, file, "design"), spec.problem, spec.design);
  read_refine(table_of(root, file, "refine"), spec.executor, spec.refine);
  read_surrogate(table_of(root, file, "surrogate"), spec.surrogate);
  return spec;
}

CampaignSpec load_campaign_spec(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("campaign file '" + path + "' cannot be read: " + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  const fs::path parent = fs::path(path).parent_path();
  return parse_campaign_spec(text.str(), path, parent.empty() ? "." : parent.string());
}

std::unique_ptr<Evaluator> make_evaluator(const EvaluatorSpec& spec) {
  if (spec.kind == EvaluatorKind::command)
    return std::make_unique<pantograph::ComponentStaticsEvaluator>(
        std::make_unique<CommandEvaluator>(spec.command), spec.geometry_path);
  return pantograph::make_model_evaluator(spec.model_parameters);
}

std::string to_string(EvaluatorKind kind) {
  return kind == EvaluatorKind::model ? "model" : "command";
}

std::string to_string(DesignKind kind) {
  switch (kind) {
    case DesignKind::explicit_angles:
      return "explicit";
    case DesignKind::grid:
      return "grid";
    case DesignKind::lhs:
      return "lhs";
    case DesignKind::sobol:
      return "sobol";
  }
  return "unknown";
}

}  // namespace pantopt
