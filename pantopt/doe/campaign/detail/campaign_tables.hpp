// The readers of a campaign file's tables (internal to the campaign file reader), one per table,
// each with its list of keys. parse_campaign_spec() (campaign_spec.cpp) calls them in a fixed order
// (problem before design, executor before refine); a new key goes into its table's key list and
// reader, its field into CampaignSpec (or the type the table reads into) and its row into
// docs/campaign-file.md.
//
//   read_refine_table(TomlTable(file, root["refine"].as_table(), "refine"),
//                     TomlTable(file, root["problem"].as_table(), "problem"), problem, executor,
//                     refine);
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "pantopt/doe/campaign/campaign_spec.hpp"
#include "pantopt/doe/campaign/detail/toml_table.hpp"

namespace pantopt::doe::campaign_file {

// The ranges of the integer settings, so that a typo such as 4294967297 or 2000000 design points
// gets a message instead of an overflow or a run that never ends (docs/campaign-file.md).
inline constexpr int kMaxDesignPoints = 10000;
inline constexpr int kMaxEvaluations = 100000;
inline constexpr int kMaxBatch = 1024;
inline constexpr int kMaxRetries = 100;

// Every table of a campaign file and its keys.
const std::map<std::string, std::vector<std::string>>& table_keys();

const std::vector<std::string>& campaign_table_keys();
const std::vector<std::string>& problem_table_keys();
const std::vector<std::string>& evaluator_table_keys();
const std::vector<std::string>& executor_table_keys();
const std::vector<std::string>& design_table_keys();
const std::vector<std::string>& refine_table_keys();
const std::vector<std::string>& surrogate_table_keys();

// `dir` is the campaign file's folder (absolute); paths in the file resolve against it.
void read_campaign_table(const TomlTable& t, const std::string& dir, CampaignSpec& spec);
void read_problem_table(const TomlTable& t, ProblemSpec& problem);
void read_evaluator_table(const TomlTable& t, const std::string& dir, EvaluatorSpec& evaluator);
void read_executor_table(const TomlTable& t, ExecutorSpec& executor);
void read_design_table(const TomlTable& t, const ProblemSpec& problem, DesignSpec& design);
// batch defaults to executor.max_parallel, max_evaluations to refine's for each of the problem's
// speeds; tolerance_deg, given or the default, must be below the width of the angle range (a range
// too narrow for the default is refused at `problem_table`'s angle_deg).
void read_refine_table(const TomlTable& t, const TomlTable& problem_table,
                       const ProblemSpec& problem, const ExecutorSpec& executor,
                       RefinementSettings& refine);
void read_surrogate_table(const TomlTable& t, surrogate::SurrogateOptions& surrogate);

// `path` as written in the file, made absolute against the campaign file's folder.
inline std::string absolute_path(const std::string& dir, const std::string& path) {
  return (std::filesystem::path(dir) / std::filesystem::path(path)).lexically_normal().string();
}

}  // namespace pantopt::doe::campaign_file
