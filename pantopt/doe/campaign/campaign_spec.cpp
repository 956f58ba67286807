#include "pantopt/doe/campaign/campaign_spec.hpp"

#include <algorithm>
#include <filesystem>

#include "pantopt/core/did_you_mean.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/input_file.hpp"
#include "pantopt/core/text_hash.hpp"
#include "pantopt/doe/campaign/detail/campaign_tables.hpp"
#include "pantopt/pantograph/component_statics_evaluator.hpp"
#include "pantopt/pantograph/model_evaluator.hpp"

namespace pantopt::doe {
namespace campaign_file {

const std::map<std::string, std::vector<std::string>>& table_keys() {
  static const std::map<std::string, std::vector<std::string>> keys = {
      {"campaign", campaign_table_keys()},   {"problem", problem_table_keys()},
      {"evaluator", evaluator_table_keys()}, {"executor", executor_table_keys()},
      {"design", design_table_keys()},       {"refine", refine_table_keys()},
      {"surrogate", surrogate_table_keys()}};
  return keys;
}

}  // namespace campaign_file

namespace {

namespace fs = std::filesystem;
using campaign_file::table_keys;
using campaign_file::TomlTable;
using campaign_file::type_name;

TomlTable table_of(const toml::table& root, const std::string& file, const std::string& name) {
  const toml::node* n = root.get(name);
  if (n && !n->is_table())
    throw Error(file + ":" + std::to_string(n->source().begin.line) + ": '" + name +
                "' must be a table [" + name + "], got " + type_name(*n));
  return TomlTable(file, n ? n->as_table() : nullptr, name);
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
  namespace cf = campaign_file;
  cf::read_campaign_table(table_of(root, file, "campaign"), spec.campaign_dir, spec);
  cf::read_problem_table(table_of(root, file, "problem"), spec.problem);
  cf::read_evaluator_table(table_of(root, file, "evaluator"), spec.campaign_dir, spec.evaluator);
  cf::read_executor_table(table_of(root, file, "executor"), spec.executor);
  cf::read_design_table(table_of(root, file, "design"), spec.problem, spec.design);
  cf::read_refine_table(table_of(root, file, "refine"), table_of(root, file, "problem"),
                        spec.problem, spec.executor, spec.refine);
  cf::read_surrogate_table(table_of(root, file, "surrogate"), spec.surrogate);
  return spec;
}

CampaignSpec load_campaign_spec(const std::string& path) {
  const std::string text = read_input_file(path, "campaign file");
  const fs::path parent = fs::path(path).parent_path();
  return parse_campaign_spec(text, path, parent.empty() ? "." : parent.string());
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

}  // namespace pantopt::doe
