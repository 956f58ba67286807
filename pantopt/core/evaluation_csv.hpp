// Evaluation tables as CSV: import of published or earlier results, export of a store's rows.
//
// The format is the one of data/paper/uplift_350kmh.csv: lines starting with '#' (after blanks) are
// comments, then a header line, then one row per evaluation. Columns direction, angle_deg (empty =
// no baffle), speed_kmh and uplift_N are required; baffle_lift_N and source are optional; any other
// column is a further numeric output (its empty cells = not measured). Fields may be quoted as in
// RFC 4180. Imported rows are status ok, with source = the row's source cell, else the file's name.
//
// An export (write_stored_evaluations_csv, `pantopt export --format csv`) adds the columns
// campaign, fingerprint, status (ok / failed / pending; only ok rows need an uplift_N), message,
// started_at, finished_at, run_dir, job_id, attempt and components_json (JSON text): every field
// of a stored row, so that reading it back and storing the rows under their campaign and
// fingerprint gives the same export again. All of them are optional on reading (absent: status
// ok, attempt 1, the rest empty); a table with a fingerprint column keeps empty source cells empty.
// Errors name the file, line, column and value: "uplift.csv:7: column 'uplift_N': 'abc' is not a
// number".
//
// Example:
//   #include <iostream>
//   std::vector<Evaluation> rows = read_evaluations_csv("data/paper/uplift_350kmh.csv");
//   write_evaluations_csv(std::cout, rows);  // reads back to the same evaluations
//   std::vector<StoredEvaluation> all = read_stored_evaluations_csv("export.csv");
//   write_stored_evaluations_csv(std::cout, all);  // the same text as export.csv
//   #include <sstream>
//   std::istringstream table("direction,angle_deg,speed_kmh,uplift_N\ndownstream,0,350,10\n");
//   std::vector<TableRow> located = read_table_rows_csv(table, "day1.csv");
//   // located[0].where == "day1.csv:2", located[0].stored.evaluation.uplift_N == 10
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "pantopt/core/evaluation.hpp"
#include "pantopt/core/results_store.hpp"

namespace pantopt {

// Throws pantopt::Error when the file cannot be read or a cell is malformed.
std::vector<Evaluation> read_evaluations_csv(const std::string& path);

// Reads from a stream; `name` stands for the file in messages and is the default source.
std::vector<Evaluation> read_evaluations_csv(std::istream& in, const std::string& name);

// Every row with the campaign and fingerprint cells of an export (empty when the table has no
// such column); id and campaign_id are 0.
std::vector<StoredEvaluation> read_stored_evaluations_csv(const std::string& path);
std::vector<StoredEvaluation> read_stored_evaluations_csv(std::istream& in,
                                                          const std::string& name);

// A row of a table and where it is, "uplift.csv:7" (the line it starts on), for messages about it.
struct TableRow {
  StoredEvaluation stored;
  std::string where;
};
// read_stored_evaluations_csv(), each row with its line.
std::vector<TableRow> read_table_rows_csv(std::istream& in, const std::string& name);

// Writes direction, angle_deg, speed_kmh, uplift_N, baffle_lift_N, every output name found in the
// rows (sorted), source. Numbers are written in their shortest exact form, so reading the text
// back gives the same values. Only ok evaluations can be written: a table has no room for the
// reason of a failure (filter with EvaluationFilter::ok_only); an output named like a fixed column
// is refused too.
void write_evaluations_csv(std::ostream& out, const std::vector<Evaluation>& evaluations);

// Writes the export table: campaign, fingerprint, direction, angle_deg, speed_kmh, status,
// uplift_N, baffle_lift_N, every output name found (sorted), source, message, started_at,
// finished_at, run_dir, job_id, attempt, components_json; rows of every status, in their order.
// Numbers in their shortest exact form. Throws for an output named like a fixed column.
void write_stored_evaluations_csv(std::ostream& out, const std::vector<StoredEvaluation>& rows);

// `text` as one CSV field that reads back as it is: quoted (quotes doubled) when it holds a comma,
// a quote or a line break, or starts or ends with a blank; as it is otherwise.
std::string csv_field(const std::string& text);

// True when `name` is one of the tables' own columns (direction, angle_deg, speed_kmh, uplift_N,
// baffle_lift_N, source and the export's columns above): no further output may be named so.
bool is_table_column(const std::string& name);

// The length of a UTF-8 byte order mark at the start of text (Windows editors write one): 3, or 0
// without one. Tables and JSON exports are read after it.
std::size_t utf8_bom_size(std::string_view text);

}  // namespace pantopt
