#include "pantopt/optimize/equalisation.hpp"

#include <utility>

namespace pantopt::optimize {

EqualisationSolver::EqualisationSolver(EqualisationProblem problem, const surrogate::Surrogate& down,
                                       const surrogate::Surrogate& up)
    : problem_(std::move(problem)), down_(down), up_(up) {}

}  // namespace pantopt::optimize
