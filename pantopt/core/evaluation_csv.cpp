#include "pantopt/core/evaluation_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/input_file.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/terminal_text.hpp"

namespace pantopt {
namespace {

// The columns of a table; the ones after "source" are those of an export (the full rows of a
// store), optional on reading.
const std::array<const char*, 16> kFixedColumns = {
    "direction", "angle_deg",   "speed_kmh", "uplift_N",       "baffle_lift_N", "source",
    "campaign",  "fingerprint", "status",    "message",        "started_at",    "finished_at",
    "run_dir",   "job_id",      "attempt",   "components_json"};
const std::array<const char*, 4> kRequiredColumns = {"direction", "angle_deg", "speed_kmh",
                                                     "uplift_N"};

struct Record {
  int line = 0;  // where the record starts, 1-based
  std::vector<std::string> fields;
};

// Splits CSV text into records: '#' first on a record's line makes the line a comment, blank lines
// are skipped, fields may be quoted ("a, ""b""" = a, "b") and then span lines. Unquoted fields
// are trimmed of blanks.
class CsvReader {
 public:
  CsvReader(std::string text, std::string name) : text_(std::move(text)), name_(std::move(name)) {
    pos_ = utf8_bom_size(text_);
  }

  std::optional<Record> next() {
    skip_comments_and_blank_lines();
    if (pos_ >= text_.size()) return std::nullopt;
    Record record;
    record.line = line_;
    while (true) {
      record.fields.push_back(field(record.line));
      if (pos_ >= text_.size()) break;
      const char c = text_[pos_++];
      if (c == ',') continue;
      if (c == '\r' && pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
      ++line_;
      break;
    }
    return record;
  }

 private:
  static bool blank(char c) { return c == ' ' || c == '\t'; }
  bool at_line_end() const {
    return pos_ >= text_.size() || text_[pos_] == '\n' || text_[pos_] == '\r';
  }

  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) ++pos_;
    ++line_;
  }

  void skip_comments_and_blank_lines() {
    while (pos_ < text_.size()) {
      std::size_t p = pos_;
      while (p < text_.size() && blank(text_[p])) ++p;
      const bool empty = p >= text_.size() || text_[p] == '\n' || text_[p] == '\r';
      if (!empty && text_[p] != '#') return;
      skip_line();
    }
  }

  // Reads one field and stops before the ',' or line end that follows it.
  std::string field(int record_line) {
    while (pos_ < text_.size() && blank(text_[pos_])) ++pos_;
    std::string value;
    if (pos_ < text_.size() && text_[pos_] == '"') {
      ++pos_;
      while (true) {
        if (pos_ >= text_.size())
          throw Error(name_ + ":" + std::to_string(record_line) + ": quoted field is not closed");
        const char c = text_[pos_++];
        if (c == '"') {
          if (pos_ < text_.size() && text_[pos_] == '"') {
            value += '"';
            ++pos_;
            continue;
          }
          break;
        }
        if (c == '\n') ++line_;
        value += c;
      }
      while (pos_ < text_.size() && blank(text_[pos_])) ++pos_;
      if (pos_ < text_.size() && text_[pos_] != ',' && !at_line_end())
        throw Error(name_ + ":" + std::to_string(line_) + ": text after the closing quote of " +
                    quoted_value(value));
      return value;
    }
    while (pos_ < text_.size() && text_[pos_] != ',' && !at_line_end()) value += text_[pos_++];
    while (!value.empty() && blank(value.back())) value.pop_back();
    return value;
  }

  std::string text_;
  std::string name_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

// Maps a data row's fields to evaluations, naming file, line, column and value in errors.
class RowParser {
 public:
  RowParser(const Record& header, std::string name, std::string default_source)
      : name_(std::move(name)), default_source_(std::move(default_source)) {
    for (std::size_t i = 0; i < header.fields.size(); ++i) {
      const std::string& column = header.fields[i];
      if (column.empty())
        throw Error(at(header.line) + "header column " + std::to_string(i + 1) + " has no name");
      if (!columns_.emplace(column, i).second)
        throw Error(at(header.line) + "header names column " + quoted_value(column) + " twice");
    }
    for (const char* required : kRequiredColumns)
      if (!columns_.count(required))
        throw Error(at(header.line) + "header lacks required column '" + required + "'");
    names_ = header.fields;
  }

  StoredEvaluation parse(const Record& row) const {
    if (row.fields.size() != names_.size())
      throw Error(at(row.line) + std::to_string(row.fields.size()) +
                  " fields, but the header has " + std::to_string(names_.size()) + " columns");
    StoredEvaluation stored;
    Evaluation& e = stored.evaluation;
    e.status = EvaluationStatus::ok;
    if (has("status")) {
      try {
        e.status = parse_evaluation_status(cell(row, "status"));
      } catch (const Error& error) {
        throw Error(at(row.line) + "column 'status': " + error.what());
      }
    }
    const std::string& direction = cell(row, "direction");
    if (direction.empty()) throw Error(at(row.line) + "column 'direction' is empty");
    try {
      e.point.direction = parse_direction(direction);
    } catch (const Error& error) {
      throw Error(at(row.line) + "column 'direction': " + error.what());
    }
    e.point.angle_deg = optional_number(row, "angle_deg");
    if (e.point.angle_deg)
      check_plausible(row, "angle_deg", angle_out_of_range(*e.point.angle_deg));
    e.point.speed_kmh = required_number(row, "speed_kmh");
    check_plausible(row, "speed_kmh", speed_out_of_range(e.point.speed_kmh));
    // Only an ok row must have an uplift; a failed or pending one may have none.
    e.uplift_N = e.status == EvaluationStatus::ok ? required_number(row, "uplift_N")
                                                  : optional_number(row, "uplift_N");
    if (has("baffle_lift_N")) e.baffle_lift_N = optional_number(row, "baffle_lift_N");
    e.source = has("source") ? cell(row, "source") : "";
    // An exported table (it has the fingerprint column) is taken as it is.
    if (e.source.empty() && !has("fingerprint")) e.source = default_source_;
    if (has("campaign")) stored.campaign = cell(row, "campaign");
    if (has("fingerprint")) stored.fingerprint = cell(row, "fingerprint");
    if (has("message")) e.message = cell(row, "message");
    if (has("started_at")) e.started_at = cell(row, "started_at");
    if (has("finished_at")) e.finished_at = cell(row, "finished_at");
    if (has("run_dir")) e.run_dir = cell(row, "run_dir");
    if (has("job_id")) e.job_id = cell(row, "job_id");
    if (has("components_json")) e.components_json = cell(row, "components_json");
    if (has("attempt")) {
      const std::optional<double> attempt = optional_number(row, "attempt");
      if (attempt && !(*attempt >= 1.0 && *attempt <= 1e9 && std::floor(*attempt) == *attempt))
        throw Error(at(row.line) + "column 'attempt': " + quoted_value(cell(row, "attempt")) +
                    " is not a whole number >= 1");
      if (attempt) e.attempt = static_cast<int>(*attempt);
    }
    for (const std::string& column : names_) {
      if (is_table_column(column)) continue;
      if (const std::optional<double> value = optional_number(row, column))
        e.outputs[column] = *value;
    }
    return stored;
  }

 private:
  bool has(const char* column) const { return columns_.count(column) > 0; }

  std::string at(int line) const { return name_ + ":" + std::to_string(line) + ": "; }

  const std::string& cell(const Record& row, const std::string& column) const {
    return row.fields[columns_.at(column)];
  }

  std::optional<double> optional_number(const Record& row, const std::string& column) const {
    const std::string& text = cell(row, column);
    if (text.empty()) return std::nullopt;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    if (*first == '+') ++first;
    double value = 0.0;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last)
      throw Error(at(row.line) + "column " + quoted_value(column) + ": " + quoted_value(text) +
                  " is not a number");
    if (!std::isfinite(value))
      throw Error(at(row.line) + "column " + quoted_value(column) + ": " + quoted_value(text) +
                  " is not a finite number");
    return value;
  }

  // Throws naming the row and column when `out_of_range` (angle_out_of_range(), ...) says why.
  void check_plausible(const Record& row, const std::string& column,
                       const std::string& out_of_range) const {
    if (!out_of_range.empty())
      throw Error(at(row.line) + "column '" + column + "': " + out_of_range);
  }

  double required_number(const Record& row, const std::string& column) const {
    const std::optional<double> value = optional_number(row, column);
    if (!value) throw Error(at(row.line) + "column '" + column + "' is empty");
    return *value;
  }

  std::string name_;
  std::string default_source_;
  std::vector<std::string> names_;
  std::map<std::string, std::size_t> columns_;
};

}  // namespace

std::vector<TableRow> read_table_rows_csv(std::istream& in, const std::string& name) {
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(name + ": cannot read evaluations");
  CsvReader reader(text.str(), name);
  const std::optional<Record> header = reader.next();
  if (!header) throw Error(name + ": no header line (expected direction,angle_deg,speed_kmh,...)");
  const RowParser parser(*header, name, std::filesystem::path(name).filename().string());
  std::vector<TableRow> rows;
  while (const std::optional<Record> row = reader.next())
    rows.push_back({parser.parse(*row), name + ":" + std::to_string(row->line)});
  return rows;
}

std::vector<StoredEvaluation> read_stored_evaluations_csv(std::istream& in,
                                                          const std::string& name) {
  std::vector<StoredEvaluation> rows;
  for (auto& row : read_table_rows_csv(in, name)) rows.push_back(std::move(row.stored));
  return rows;
}

std::vector<StoredEvaluation> read_stored_evaluations_csv(const std::string& path) {
  std::istringstream in(read_input_file(path, "evaluations table"));
  return read_stored_evaluations_csv(in, path);
}

std::vector<Evaluation> read_evaluations_csv(std::istream& in, const std::string& name) {
  std::vector<Evaluation> evaluations;
  for (auto& row : read_stored_evaluations_csv(in, name))
    evaluations.push_back(std::move(row.evaluation));
  return evaluations;
}

std::vector<Evaluation> read_evaluations_csv(const std::string& path) {
  std::vector<Evaluation> evaluations;
  for (auto& row : read_stored_evaluations_csv(path))
    evaluations.push_back(std::move(row.evaluation));
  return evaluations;
}

std::size_t utf8_bom_size(std::string_view text) {
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  return text.substr(0, kByteOrderMark.size()) == kByteOrderMark ? kByteOrderMark.size() : 0;
}

bool is_table_column(const std::string& name) {
  for (const char* fixed : kFixedColumns)
    if (name == fixed) return true;
  return false;
}

namespace {

// The output columns of the rows (sorted); throws for an output named like a fixed column.
std::set<std::string> output_columns(const std::vector<const Evaluation*>& evaluations) {
  std::set<std::string> outputs;
  for (const Evaluation* e : evaluations) {
    for (const auto& entry : e->outputs) {
      if (is_table_column(entry.first))
        throw Error("cannot write " + e->point.describe() + " as CSV: its output '" + entry.first +
                    "' has the name of a fixed column");
      outputs.insert(entry.first);
    }
  }
  return outputs;
}

// csv_field(), and quoted when it starts with '#', which would make the line a comment.
std::string first_field(const std::string& text) {
  if (text.empty() || text.front() != '#') return csv_field(text);
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string optional_cell(const std::optional<double>& value) {
  return value ? format_round_trip(*value) : "";
}

std::string output_cells(const Evaluation& e, const std::set<std::string>& outputs) {
  std::string text;
  for (const std::string& name : outputs) {
    const auto found = e.outputs.find(name);
    text += ',' + (found != e.outputs.end() ? format_round_trip(found->second) : std::string());
  }
  return text;
}

}  // namespace

void write_evaluations_csv(std::ostream& out, const std::vector<Evaluation>& evaluations) {
  std::vector<const Evaluation*> rows;
  for (const Evaluation& e : evaluations) {
    if (!e.ok())
      throw Error("cannot write " + e.point.describe() + " as CSV: its status is " +
                  to_string(e.status) + "; tables hold ok evaluations only");
    rows.push_back(&e);
  }
  const std::set<std::string> outputs = output_columns(rows);
  out << "# Evaluations exported by pantopt. angle_deg empty = no baffle fitted; an empty output "
         "cell = not measured.\n";
  out << "direction,angle_deg,speed_kmh,uplift_N,baffle_lift_N";
  for (const std::string& name : outputs) out << ',' << csv_field(name);
  out << ",source\n";
  for (const Evaluation& e : evaluations) {
    out << to_string(e.point.direction) << ','
        << (e.point.angle_deg ? format_round_trip(*e.point.angle_deg) : "") << ','
        << format_round_trip(e.point.speed_kmh) << ',' << format_round_trip(*e.uplift_N) << ','
        << optional_cell(e.baffle_lift_N) << output_cells(e, outputs) << ',' << csv_field(e.source)
        << '\n';
  }
  if (!out) throw Error("writing evaluations as CSV failed");
}

void write_stored_evaluations_csv(std::ostream& out, const std::vector<StoredEvaluation>& rows) {
  std::vector<const Evaluation*> evaluations;
  for (const StoredEvaluation& row : rows) evaluations.push_back(&row.evaluation);
  const std::set<std::string> outputs = output_columns(evaluations);
  out << "# Evaluations exported by pantopt (every row of the store, for pantopt import). "
         "angle_deg empty = no baffle fitted; an empty output cell = not measured.\n";
  out << "campaign,fingerprint,direction,angle_deg,speed_kmh,status,uplift_N,baffle_lift_N";
  for (const std::string& name : outputs) out << ',' << csv_field(name);
  out << ",source,message,started_at,finished_at,run_dir,job_id,attempt,components_json\n";
  for (const StoredEvaluation& row : rows) {
    const Evaluation& e = row.evaluation;
    out << first_field(row.campaign) << ',' << csv_field(row.fingerprint) << ','
        << to_string(e.point.direction) << ',' << optional_cell(e.point.angle_deg) << ','
        << format_round_trip(e.point.speed_kmh) << ',' << to_string(e.status) << ','
        << optional_cell(e.uplift_N) << ',' << optional_cell(e.baffle_lift_N)
        << output_cells(e, outputs) << ',' << csv_field(e.source) << ',' << csv_field(e.message)
        << ',' << csv_field(e.started_at) << ',' << csv_field(e.finished_at) << ','
        << csv_field(e.run_dir) << ',' << csv_field(e.job_id) << ',' << e.attempt << ','
        << csv_field(e.components_json) << '\n';
  }
  if (!out) throw Error("writing evaluations as CSV failed");
}

std::string csv_field(const std::string& text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  if (text.empty() || (text.find_first_of(",\"\r\n") == std::string::npos && !blank(text.front()) &&
                       !blank(text.back())))
    return text;
  std::string result = "\"";
  for (const char c : text) {
    if (c == '"') result += '"';
    result += c;
  }
  return result + "\"";
}

}  // namespace pantopt
