// Space-filling designs over a box of continuous inputs (the baffle angle, later also the speed).
//
// Each returns rows of input values inside [lower, upper]:
//  - grid_design: full factorial, `levels` points per input including both ends;
//  - latin_hypercube_design: maximin Latin hypercube (best of `candidates` random LHS by the
//    smallest pairwise distance in the unit box), deterministic for a seed;
//  - sobol_design: the first n points of the Sobol sequence (Boost.Random), scaled to the box.
//
// Example:
//   InputBox box{{-17.0}, {17.0}};
//   DesignRows rows = latin_hypercube_design(box, 6, /*seed=*/1);
//   rows = grid_design(box, 3);  // -17, 0, 17
#pragma once

#include <vector>

namespace pantopt::doe {

struct InputBox {
  std::vector<double> lower;
  std::vector<double> upper;
};

using DesignRows = std::vector<std::vector<double>>;

DesignRows grid_design(const InputBox& box, int levels);
DesignRows latin_hypercube_design(const InputBox& box, int points, unsigned seed,
                                  int candidates = 200);
DesignRows sobol_design(const InputBox& box, int points);

}  // namespace pantopt::doe
