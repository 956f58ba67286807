#include "pantopt/doe/design.hpp"

#include <algorithm>
#include <boost/random/sobol.hpp>
#include <boost/random/uniform_01.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>

#include "pantopt/core/error.hpp"

namespace pantopt::doe {
namespace {

void check_box(const InputBox& box, int points, const char* design) {
  if (box.lower.empty() || box.lower.size() != box.upper.size())
    throw Error(std::string(design) +
                " design: the input box needs one lower and upper bound per input");
  for (std::size_t j = 0; j < box.lower.size(); ++j)
    if (!(box.lower[j] < box.upper[j]))
      throw Error(std::string(design) + " design: input " + std::to_string(j) +
                  " has lower bound >= upper bound");
  if (points < 1)
    throw Error(std::string(design) + " design: needs at least 1 point, got " +
                std::to_string(points));
}

std::vector<double> to_box(const InputBox& box, const std::vector<double>& unit) {
  std::vector<double> row(unit.size());
  for (std::size_t j = 0; j < unit.size(); ++j)
    row[j] = box.lower[j] + unit[j] * (box.upper[j] - box.lower[j]);
  return row;
}

double min_pairwise_distance(const DesignRows& unit_rows) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < unit_rows.size(); ++a)
    for (std::size_t b = a + 1; b < unit_rows.size(); ++b) {
      double d2 = 0.0;
      for (std::size_t j = 0; j < unit_rows[a].size(); ++j)
        d2 += (unit_rows[a][j] - unit_rows[b][j]) * (unit_rows[a][j] - unit_rows[b][j]);
      best = std::min(best, d2);
    }
  return std::sqrt(best);
}

}  // namespace

DesignRows grid_design(const InputBox& box, int levels) {
  check_box(box, levels, "grid");
  const std::size_t dim = box.lower.size();
  const double step = levels > 1 ? 1.0 / (levels - 1) : 0.0;
  std::size_t total = 1;
  for (std::size_t j = 0; j < dim; ++j) total *= static_cast<std::size_t>(levels);
  DesignRows rows;
  rows.reserve(total);
  for (std::size_t index = 0; index < total; ++index) {
    std::vector<double> unit(dim);
    std::size_t rest = index;
    for (std::size_t j = 0; j < dim; ++j) {
      unit[j] = levels > 1 ? static_cast<double>(rest % levels) * step : 0.5;
      rest /= levels;
    }
    rows.push_back(to_box(box, unit));
  }
  return rows;
}

DesignRows latin_hypercube_design(const InputBox& box, int points, unsigned seed, int candidates) {
  check_box(box, points, "Latin hypercube");
  const std::size_t dim = box.lower.size();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  DesignRows best;
  double best_distance = -1.0;
  for (int c = 0; c < std::max(1, candidates); ++c) {
    DesignRows unit(points, std::vector<double>(dim));
    for (std::size_t j = 0; j < dim; ++j) {
      std::vector<int> strata(points);
      std::iota(strata.begin(), strata.end(), 0);
      std::shuffle(strata.begin(), strata.end(), rng);
      for (int i = 0; i < points; ++i) unit[i][j] = (strata[i] + jitter(rng)) / points;
    }
    const double distance = points > 1 ? min_pairwise_distance(unit) : 0.0;
    if (distance > best_distance) {
      best_distance = distance;
      best = std::move(unit);
    }
  }
  for (auto& row : best) row = to_box(box, row);
  return best;
}

DesignRows sobol_design(const InputBox& box, int points) {
  check_box(box, points, "Sobol");
  const std::size_t dim = box.lower.size();
  boost::random::sobol engine(dim);
  boost::random::uniform_01<double> unit01;
  DesignRows rows;
  rows.reserve(points);
  for (int i = 0; i < points; ++i) {
    std::vector<double> unit(dim);
    for (std::size_t j = 0; j < dim; ++j) unit[j] = unit01(engine);
    rows.push_back(to_box(box, unit));
  }
  return rows;
}

}  // namespace pantopt::doe
