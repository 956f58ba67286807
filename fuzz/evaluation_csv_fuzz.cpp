// libFuzzer target: an evaluation table (CSV) through read_evaluations_csv(); a table that reads
// is written back with write_evaluations_csv() and read again, which must give the same rows,
// with the reader's rule for an empty source (evaluation_csv.hpp): a table with a fingerprint
// column (an export) keeps it empty, the plain table written back gives it the file's name.
// Malformed input raises pantopt::Error; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/core/evaluation_csv.hpp"

namespace {

constexpr const char* kName = "fuzz.csv";

bool same(const pantopt::Evaluation& a, const pantopt::Evaluation& b) {
  const std::string source_back = a.source.empty() ? kName : a.source;
  return a.point.key() == b.point.key() && a.uplift_N == b.uplift_N &&
         a.baffle_lift_N == b.baffle_lift_N && a.outputs == b.outputs && b.source == source_back;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<pantopt::Evaluation> rows;
  try {
    rows = pantopt::read_evaluations_csv(in, kName);
  } catch (const pantopt::Error&) {
    return 0;
  }
  std::ostringstream out;
  try {
    pantopt::write_evaluations_csv(out, rows);
  } catch (const pantopt::Error&) {
    return 0;  // e.g. an output column named like a fixed one: refused, not written
  }
  std::istringstream again(out.str());
  const std::vector<pantopt::Evaluation> back = pantopt::read_evaluations_csv(again, kName);
  if (back.size() != rows.size()) std::abort();
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (!same(rows[i], back[i])) std::abort();
  return 0;
}
