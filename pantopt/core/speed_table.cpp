#include "pantopt/core/speed_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace pantopt {

std::vector<std::string> split_list(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (;;) {
    const auto end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? end : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

std::vector<double> parse_number_list(const std::string& text, std::size_t max_count,
                                      const std::string& what) {
  const auto too_many = [&] {
    return Error("more than " + std::to_string(max_count) + " " + what);
  };
  std::vector<double> values;
  if (text.find(':') != std::string::npos) {
    const auto parts = split_list(text, ':');
    if (parts.size() != 3) throw Error("not three numbers");
    std::array<double, 3> v{};
    for (std::size_t i = 0; i < 3; ++i) {
      const auto number = parse_finite_number(parts[i]);
      if (!number) throw Error("'" + parts[i] + "' is not a number");
      v[i] = *number;
    }
    const auto [lo, hi, step] = v;
    if (!(hi >= lo)) throw Error("MAX must be >= MIN");
    if (!(step > 0.0)) throw Error("STEP must be > 0");
    const double steps = std::floor((hi - lo) / step + 1e-9);
    if (steps + 1.0 > static_cast<double>(max_count)) throw too_many();
    const int n = static_cast<int>(steps) + 1;
    for (int i = 0; i < n; ++i) values.push_back(lo + step * i);
    // MAX itself when the last value misses it by rounding only: relative to the numbers' size,
    // and below half a step, so that a step far beyond the range never moves MIN onto MAX.
    const double rounding = std::min(0.5 * step, 1e-9 * std::max({std::abs(lo), std::abs(hi)}));
    if (n > 1 && std::abs(values.back() - hi) <= rounding) values.back() = hi;  // never MIN
    return values;
  }
  const auto parts = split_list(text, ',');
  if (parts.size() > max_count) throw too_many();
  for (const auto& part : parts) {
    const auto number = parse_finite_number(part);
    if (!number) throw Error("'" + part + "' is not a number");
    values.push_back(*number);
  }
  return values;
}

}  // namespace pantopt
