// docs/json.md is the contract of pantopt's JSON outputs: one table per document, a row per field
// (path, type, unit, presence, meaning). This test reads the tables, runs every subcommand with
// JSON output on small stores (the built-in model's campaign at one and at two speeds, a
// pipeline with failing points, one whose every point fails, the paper's imported table) and
// checks both ways:
//  - every field of every output is documented for that document, with its type;
//  - every `always` field is there wherever the object holding it is, and every documented field
//    (optional ones too) occurs in at least one of the outputs;
//  - every document of the contract is exercised here (or is part of one that is), and each
//    carries format_version 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/campaign_workspace.hpp"
#include "support/paper_campaign.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

const std::string kContractPath = std::string(PANTOPT_DATA_DIR) + "/../docs/json.md";

// ---- the contract, as docs/json.md writes it ----------------------------------------------------

struct Row {
  std::string path;  // "answers[].broken_limits[].by_N"
  std::set<std::string> types;
  bool always = true;
  std::string fields_of;  // "object, the fields of `ID`": the document whose fields it has
  int line = 0;
};

struct Document {
  std::vector<std::string> includes;  // "Includes: `ID`."
  std::vector<Row> rows;
};

using Contract = std::map<std::string, Document>;

// Cells of a Markdown table row, split at unescaped '|', trimmed.
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  cells.push_back(cell);
  for (auto& c : cells) {
    const auto first = c.find_first_not_of(' ');
    const auto last = c.find_last_not_of(' ');
    c = first == std::string::npos ? "" : c.substr(first, last - first + 1);
  }
  // "| a | b |" -> "", a, b, "": drop the outer empty cells.
  if (!cells.empty() && cells.front().empty()) cells.erase(cells.begin());
  if (!cells.empty() && cells.back().empty()) cells.pop_back();
  return cells;
}

std::string first_code_span(const std::string& text) {
  const auto open = text.find('`');
  const auto close = open == std::string::npos ? open : text.find('`', open + 1);
  return close == std::string::npos ? "" : text.substr(open + 1, close - open - 1);
}

Contract read_contract() {
  const std::set<std::string> known_types{"number", "integer", "string", "boolean",
                                          "object", "array",   "null"};
  Contract contract;
  std::string current;
  int number = 0;
  for (const auto& line : split_lines(read_text(kContractPath))) {
    ++number;
    const std::string where = "docs/json.md:" + std::to_string(number) + ": ";
    if (line.rfind("### `", 0) == 0) {
      current = first_code_span(line);
      EXPECT_EQ(contract.count(current), 0u) << where << "document '" << current << "' twice";
      contract[current];
    } else if (line.rfind("## ", 0) == 0) {
      current.clear();  // a section's prose until its next document heading
    } else if (line.rfind("Includes: `", 0) == 0 && !current.empty()) {
      contract[current].includes.push_back(first_code_span(line));
    } else if (line.rfind("| `", 0) == 0) {
      EXPECT_FALSE(current.empty()) << where << "a table row outside a document: " << line;
      if (current.empty()) continue;
      const auto cells = cells_of(line);
      EXPECT_EQ(cells.size(), 5u) << where << "expected Path | Type | Unit | Presence | Meaning";
      if (cells.size() != 5u) continue;
      Row row;
      row.line = number;
      row.path = first_code_span(cells[0]);
      std::string type_text = cells[1];
      const auto comma = type_text.find(", the fields of `");
      if (comma != std::string::npos) {
        row.fields_of = first_code_span(type_text.substr(comma));
        type_text = type_text.substr(0, comma);
      }
      std::istringstream words(type_text);
      for (std::string word; words >> word;)
        if (word != "or") {
          EXPECT_EQ(known_types.count(word), 1u) << where << "unknown type '" << word << "'";
          row.types.insert(word);
        }
      EXPECT_TRUE(cells[3] == "always" || cells[3] == "optional")
          << where << "presence is 'always' or 'optional', not '" << cells[3] << "'";
      row.always = cells[3] == "always";
      EXPECT_FALSE(cells[4].empty()) << where << "no meaning for " << row.path;
      contract[current].rows.push_back(row);
    }
  }
  return contract;
}

// ---- a document's schema: the contract's rows expanded into a tree of fields -------------------

struct Node {
  std::set<std::string> types;
  bool always = true;
  std::string origin;  // "ID: path" of the row that documents it
  // Field names; "[]" for an array's elements, "*" for any field of a by-name object.
  std::map<std::string, std::unique_ptr<Node>> children;

  Node& child(const std::string& key) {
    auto& slot = children[key];
    if (!slot) slot = std::make_unique<Node>();
    return *slot;
  }
};

std::vector<std::string> segments(const std::string& path) {
  std::vector<std::string> result;
  std::istringstream parts(path);
  for (std::string part; std::getline(parts, part, '.');) {
    std::size_t brackets = 0;
    while (part.size() >= 2 && part.compare(part.size() - 2, 2, "[]") == 0) {
      part.resize(part.size() - 2);
      ++brackets;
    }
    result.push_back(part);
    for (std::size_t i = 0; i < brackets; ++i) result.push_back("[]");
  }
  return result;
}

// Adds document `id`'s rows (and those of the documents it includes) under `at`. A document's
// format_version belongs to its top level only: not where another document has its fields.
void expand(const Contract& contract, const std::string& id, Node& at, bool top,
            std::set<std::string>& open_ids) {
  const auto found = contract.find(id);
  if (found == contract.end()) {
    ADD_FAILURE() << "docs/json.md refers to a document `" << id << "` it does not have";
    return;
  }
  if (!open_ids.insert(id).second) {
    ADD_FAILURE() << "docs/json.md: document `" << id << "` includes itself";
    return;
  }
  for (const auto& included : found->second.includes)
    expand(contract, included, at, false, open_ids);
  for (const Row& row : found->second.rows) {
    if (!top && row.path == "format_version") continue;
    Node* node = &at;
    for (const auto& s : segments(row.path)) node = &node->child(s);
    node->types = row.types;
    node->always = row.always;
    node->origin = id + ": " + row.path;
    if (!row.fields_of.empty()) expand(contract, row.fields_of, *node, false, open_ids);
  }
  open_ids.erase(id);
}

std::string type_of(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "integer";
    case json::value_t::number_float:
      return "number";
    case json::value_t::string:
      return "string";
    case json::value_t::array:
      return "array";
    default:
      return "object";
  }
}

struct Findings {
  std::vector<std::string> problems;
  std::set<std::string> seen;  // origins of the rows that occurred in some output
};

void check(const json& value, const Node& node, const std::string& path, Findings& findings) {
  findings.seen.insert(node.origin);
  const std::string type = type_of(value);
  // An integer is also a number.
  if (node.types.count(type) == 0 && !(type == "integer" && node.types.count("number"))) {
    findings.problems.push_back(path + ": " + type + " " + value.dump() + ", documented as " +
                                json(node.types).dump() + " (" + node.origin + ")");
  }
  if (value.is_object()) {
    const auto any = node.children.find("*");
    for (const auto& [key, item] : value.items()) {
      const auto named = node.children.find(key);
      const Node* documented = named != node.children.end() && key != "[]" && key != "*"
                                   ? named->second.get()
                                   : (any != node.children.end() ? any->second.get() : nullptr);
      if (documented == nullptr)
        findings.problems.push_back(path + "." + key + ": not documented");
      else
        check(item, *documented, path + "." + key, findings);
    }
    for (const auto& [key, child] : node.children)
      if (key != "[]" && key != "*" && child->always && !value.contains(key))
        findings.problems.push_back(path + "." + key + ": missing (documented as always there, " +
                                    child->origin + ")");
  } else if (value.is_array()) {
    const auto element = node.children.find("[]");
    for (const auto& item : value) {
      if (element == node.children.end()) {
        findings.problems.push_back(path + "[]: not documented");
        break;
      }
      check(item, *element->second, path + "[]", findings);
    }
  }
}

// Every node of the tree has a row (an intermediate path like `a` of `a.b` is documented too).
void expect_rows_for_all(const Node& node, const std::string& path) {
  for (const auto& [key, child] : node.children) {
    const std::string child_path = key == "[]" ? path + "[]" : path + "." + key;
    EXPECT_FALSE(child->origin.empty()) << "docs/json.md documents fields under " << child_path
                                        << " but not " << child_path << " itself";
    expect_rows_for_all(*child, child_path);
  }
}

// ---- the outputs ----------------------------------------------------------------------------

struct Output {
  std::string document;  // the contract's ID
  std::string command;   // for messages
  json value;
};

class Outputs {
 public:
  explicit Outputs(const CliWorkspace& work) : work_(work) {}

  // Runs pantopt; expects `exit_status`; its stdout is one document `id`. Returns it.
  json run(const std::string& id, const std::vector<std::string>& args, int exit_status = 0) {
    const CliResult r = work_.run(args);
    std::string command = "pantopt";
    for (const auto& a : args) command += " " + a;
    EXPECT_EQ(r.exit_status, exit_status) << command << "\n" << r.err;
    last_err_ = r.err;
    json value;
    try {
      value = json::parse(r.out);
    } catch (const json::exception& e) {
      ADD_FAILURE() << command << ": stdout is not one JSON document (" << e.what() << "):\n"
                    << r.out;
      return nullptr;
    }
    outputs_.push_back({id, command, value});
    return value;
  }

  // The progress lines of the last run (its stderr), each a document `log EVENT`.
  void add_log_lines_of_last_run() {
    for (const auto& line : split_lines(last_err_)) {
      if (line.empty() || line[0] != '{') continue;  // warnings are text
      const json event = json::parse(line);
      outputs_.push_back(
          {"log " + event.value("event", std::string("?")), "log line " + line, event});
    }
  }

  const std::vector<Output>& all() const { return outputs_; }

 private:
  const CliWorkspace& work_;
  std::string last_err_;
  std::vector<Output> outputs_;
};

// A Python pipeline whose every evaluation fails, for a campaign that stops before its first fit.
const char* const kAlwaysFails = "sys.stderr.write('mesh failed\\n')\nsys.exit(1)\n";
// Fails at 17 deg (both directions); the campaign verifies without those points.
const char* const kFailsAt17 =
    "if angle == 17:\n    sys.stderr.write('diverged\\n')\n    sys.exit(1)\n";

// Uplifts scaled by (v/350)^2, the upstream curve drifting with speed: exact for the first 18
// calls (counted in noisy.calls beside the script), then with repeatable noise of sd 2 N
// (Python's random seeded by the point's text and the draw in argv[4]).
const char* const kNoisyOverSpeed =
    "import json, math, os, random, sys\n"
    "angle_text, direction, speed_text, draw = sys.argv[1:5]\n"
    "angle, v = float(angle_text), float(speed_text)\n"
    "q = (v / 350.0) ** 2\n"
    "if direction == 'down':\n"
    "    uplift = q * (12.0 + 6.5 * angle + 0.08 * angle ** 2)\n"
    "else:\n"
    "    uplift = q * (80.0 - 60.0 * math.tanh((angle + 0.004 * (v - 300.0)) / 12.0))\n"
    "calls_path = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'noisy.calls')\n"
    "with open(calls_path, 'a') as calls:\n"
    "    calls.write(angle_text + '\\n')\n"
    "with open(calls_path) as calls:\n"
    "    call = sum(1 for _ in calls)\n"
    "if call > 18:\n"
    "    seed = ' '.join([angle_text, direction, speed_text, draw])\n"
    "    uplift += 2.0 * random.Random(seed).gauss(0.0, 1.0)\n"
    "print(json.dumps({'uplift_N': uplift}))\n";

void produce_outputs(const CliWorkspace& work, Outputs& outputs) {
  // The built-in model's campaign at 350 km/h, with JSON progress lines; its store's run lock
  // holds the note of a run killed before (run_lock_taken_over).
  work.write("p1.toml", paper_campaign("p1", "speed_kmh = 350"));
  work.write("p1.db.lock", "pid 4242 on cluster-node-7, started 2026-12-17T10:00:00Z\n");
  const json p1 = outputs.run("run --json", {"run", "p1.toml", "--json", "--log-format", "json"});
  EXPECT_TRUE(p1.value("verified", false)) << p1.dump(2);
  outputs.add_log_lines_of_last_run();

  // At two speeds: one document with an answer per speed.
  work.write("two.toml", paper_campaign("two", "speed_kmh = [300, 380]"));
  const json two = outputs.run("run --json (several speeds)", {"run", "two.toml", "--json"});
  EXPECT_EQ(two.value("answers", json::array()).size(), 2u) << two.dump(2);

  // Evaluations that turn noisy over speeds: a speed verified by a fit without a nugget while they
  // were exact is re-opened by a later fit that finds the noise (speed_reopened; draws 0-5 tried
  // with a budget of 60 each re-opened one or two speeds, draws 0-2 with this budget of 36 one).
  work.write("noisy.py", kNoisyOverSpeed);
  work.write("noisy.toml",
             "[campaign]\nname = \"noisy\"\nstore = \"noisy.db\"\n\n"
             "[problem]\nangle_deg = [-17.0, 17.0]\nspeed_kmh = [200, 300, 400]\n"
             "static_uplift_N = 80\nwindow_N = [0, 1000]\n\n"
             "[evaluator]\nkind = \"command\"\n"
             "argv = [\"/usr/bin/python3\", \"{campaign_dir}/noisy.py\", \"{angle_deg}\", "
             "\"{direction}\", \"{speed_kmh}\", \"0\"]\n"
             "direction_names = { downstream = \"down\", upstream = \"up\" }\n\n"
             "[refine]\ntolerance_deg = 0.05\nmax_evaluations = 36\n");
  outputs.run("run --json (several speeds)",
              {"run", "noisy.toml", "--json", "--log-format", "json"});
  const std::size_t logged = outputs.all().size();
  outputs.add_log_lines_of_last_run();
  EXPECT_TRUE(std::any_of(outputs.all().begin() + static_cast<std::ptrdiff_t>(logged),
                          outputs.all().end(),
                          [](const Output& o) { return o.document == "log speed_reopened"; }))
      << "no speed re-opened: the noisy campaign no longer shows the event";

  // A pipeline failing at 17 deg: failed rows with their reasons (run and status).
  work.write("truth.py", pipeline_script(kFailsAt17));
  CampaignText failing;
  failing.name = "failing";
  work.write("failing.toml", failing.text());
  const json with_failures = outputs.run("run --json", {"run", "failing.toml", "--json"});
  EXPECT_EQ(with_failures.value("failed_count", 0), 2) << with_failures.dump(2);
  outputs.run("status --json", {"status", "--store", "failing.db", "--json"});

  // Every evaluation fails: stopped before the first fit (exit 1), the estimate's fields null.
  work.write("broken.py", pipeline_script(kAlwaysFails));
  CampaignText broken;
  broken.name = "broken";
  broken.script = "broken.py";
  broken.design_angles_deg = "[-17, -6, 6, 17]";  // 8 failures: enough to stop on them
  work.write("broken.toml", broken.text());
  const json stopped = outputs.run("run --json", {"run", "broken.toml", "--json"}, 1);
  EXPECT_EQ(stopped.value("stop_code", ""), "too-many-failures") << stopped.dump(2);
  EXPECT_TRUE(stopped.value("angle_deg", json(0)).is_null()) << stopped.dump(2);

  // The paper's table imported: no campaign file, the paper's defaults.
  ASSERT_EQ(work.import_paper("paper.db").exit_status, 0);
  outputs.run("status --json", {"status", "--store", "p1.db", "--json"});
  outputs.run("status --json", {"status", "--store", "paper.db", "--json"});

  // Every row as the store keeps it (failed rows with reasons; the model's rows with outputs).
  outputs.run("export --format json", {"export", "--store", "failing.db", "--format", "json"});
  outputs.run("export --format json", {"export", "--store", "p1.db", "--format", "json"});
  // The surrogates on a grid, at the stored speed and at another (the speed model).
  outputs.run("predict --json", {"predict", "--store", "p1.db", "--angles", "-17:17:1", "--json"});
  outputs.run("predict --json", {"predict", "--store", "p1.db", "--speed", "420", "--json"});

  outputs.run("fit --json", {"fit", "--store", "p1.db", "--json"});
  outputs.run("fit --json", {"fit", "--store", "paper.db", "--model", "linear", "--json"});
  // At a speed not evaluated: the one-speed model's summary, with its v^2 assumption.
  outputs.run("fit --json", {"fit", "--store", "p1.db", "--speed", "420", "--json"});

  outputs.run("optimize --json", {"optimize", "--store", "p1.db", "--json"});
  // Another speed than the stored one (the speed model, extrapolated), robust.
  const json robust = outputs.run("optimize --json", {"optimize", "--store", "p1.db", "--speed",
                                                      "300", "--robust", "1", "--json"});
  EXPECT_EQ(robust.value("speed_model", ""), "one-speed") << robust.dump(2);
  // Infeasible: broken limits as data.
  const json infeasible = outputs.run(
      "optimize --json", {"optimize", "--store", "paper.db", "--window", "110:120", "--json"});
  EXPECT_FALSE(infeasible.value("broken_limits", json::array()).empty()) << infeasible.dump(2);
  // The root beyond the angle bound: an active constraint.
  const json bound = outputs.run(
      "optimize --json", {"optimize", "--store", "paper.db", "--angles", "-17:4", "--json"});
  EXPECT_EQ(bound.value("active_constraints", json::array()), json::array({"angle <= 4 deg"}))
      << bound.dump(2);

  // 300 km/h inside 110-140 N, 420 km/h above it (no band); robust, so robust_k in each answer.
  const json sweep =
      outputs.run("sweep --json", {"sweep", "--store", "p1.db", "--speeds", "300,350,420",
                                   "--window", "110:140", "--robust", "0.5", "--json"});
  ASSERT_EQ(sweep.value("answers", json::array()).size(), 3u) << sweep.dump(2);
  EXPECT_TRUE(sweep["answers"][2].value("band_deg", json(0)).is_null()) << sweep.dump(2);
  EXPECT_TRUE(sweep["answers"][0].value("band_deg", json()).is_array()) << sweep.dump(2);

  outputs.run("eval --json",
              {"eval", "--angle", "4.75", "--direction", "downstream", "--speed", "350", "--json"});
  outputs.run("eval --json", {"eval", "--angle", "none", "--direction", "upstream", "--json"});
  outputs.run("eval --json", {"eval", "--angle", "40", "--direction", "upstream", "--json"}, 1);

  work.write("loads.json",
             R"({"components": {"panhead": {"Fx_N": 700, "Fz_N": -10, "My_Nm": 0},
                                "upper_arm": {"Fx_N": 300, "Fz_N": 5, "My_Nm": 1}}})");
  outputs.run("mbs --json", {"mbs", "--loads", "loads.json", "--json"});
}

TEST(JsonContract, EveryOutputHasExactlyTheDocumentedFields) {
  const Contract contract = read_contract();
  ASSERT_FALSE(contract.empty()) << kContractPath;

  CliWorkspace work;
  Outputs outputs(work);
  produce_outputs(work, outputs);

  std::map<std::string, Node> schemas;
  Findings findings;
  std::set<std::string> exercised;
  for (const Output& output : outputs.all()) {
    SCOPED_TRACE(output.command);
    if (contract.count(output.document) == 0) {
      ADD_FAILURE() << "docs/json.md has no document `" << output.document << "`";
      continue;
    }
    exercised.insert(output.document);
    auto [schema, added] = schemas.try_emplace(output.document);
    if (added) {
      std::set<std::string> open_ids;
      schema->second.types = {"object"};
      schema->second.origin = output.document;
      expand(contract, output.document, schema->second, true, open_ids);
      expect_rows_for_all(schema->second, output.document);
    }
    // Each document carries the format version at its top level.
    EXPECT_EQ(output.value.value("format_version", json()), json(1)) << output.value.dump(2);
    const std::size_t before = findings.problems.size();
    check(output.value, schema->second, output.document, findings);
    for (std::size_t i = before; i < findings.problems.size(); ++i)
      ADD_FAILURE() << findings.problems[i];
  }

  // Every document of the contract is exercised, or has its fields in one that is.
  std::set<std::string> referenced;
  for (const auto& [id, document] : contract) {
    for (const auto& included : document.includes) referenced.insert(included);
    for (const Row& row : document.rows)
      if (!row.fields_of.empty()) referenced.insert(row.fields_of);
  }
  for (const auto& [id, document] : contract)
    EXPECT_TRUE(exercised.count(id) || referenced.count(id))
        << "docs/json.md documents `" << id << "`, which no run of this test produces";

  // Every documented field occurs in some output.
  for (const auto& [id, document] : contract)
    for (const Row& row : document.rows) {
      const bool format_version_of_part = row.path == "format_version" && !exercised.count(id);
      EXPECT_TRUE(findings.seen.count(id + ": " + row.path) || format_version_of_part)
          << "docs/json.md:" << row.line << ": `" << row.path << "` of `" << id
          << "` occurs in no output of this test (" << (row.always ? "always" : "optional") << ")";
    }
}

// The checker itself: a field too many, one missing and a wrong type are each found.
TEST(JsonContract, CheckerFindsUndocumentedMissingAndMistypedFields) {
  Contract contract;
  contract["doc"].rows = {{"format_version", {"integer"}, true, "", 1},
                          {"a", {"object"}, true, "", 2},
                          {"a.b", {"number"}, true, "", 3},
                          {"list", {"array"}, true, "", 4},
                          {"list[]", {"string"}, false, "", 5}};
  Node schema;
  schema.types = {"object"};
  std::set<std::string> open_ids;
  expand(contract, "doc", schema, true, open_ids);

  Findings good;
  check(json{{"format_version", 1}, {"a", {{"b", 2.5}}}, {"list", {"x"}}}, schema, "doc", good);
  EXPECT_TRUE(good.problems.empty()) << json(good.problems).dump(2);
  EXPECT_EQ(good.seen.count("doc: list[]"), 1u);

  Findings bad;
  check(json{{"format_version", 1}, {"a", {{"b", "2.5"}}}, {"list", {3}}, {"extra", true}}, schema,
        "doc", bad);
  Findings missing;
  check(json{{"format_version", 1}, {"list", json::array()}}, schema, "doc", missing);
  ASSERT_EQ(bad.problems.size(), 3u) << json(bad.problems).dump(2);
  EXPECT_NE(bad.problems[0].find("doc.a.b: string"), std::string::npos) << bad.problems[0];
  EXPECT_NE(bad.problems[1].find("doc.extra: not documented"), std::string::npos);
  EXPECT_NE(bad.problems[2].find("doc.list[]: integer"), std::string::npos) << bad.problems[2];
  ASSERT_EQ(missing.problems.size(), 1u) << json(missing.problems).dump(2);
  EXPECT_NE(missing.problems[0].find("doc.a: missing"), std::string::npos);
}

}  // namespace
}  // namespace pantopt::test_support
