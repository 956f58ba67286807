#include "pantopt/app/fit_summary_json.hpp"

#include <cmath>
#include <iomanip>

namespace pantopt::app {

nlohmann::json to_json(const surrogate::FitSummary& summary) {
  nlohmann::json hyper = nlohmann::json::object();
  for (const auto& [name, value] : summary.hyperparameters) hyper[name] = value;
  return {{"model", summary.model},
          {"samples", summary.samples},
          {"hyperparameters", hyper},
          {"log_likelihood", summary.log_likelihood},
          {"loo_rmse", summary.loo_rmse},
          {"q2", summary.q2},
          {"standardized_loo_residuals", summary.standardized_loo_residuals},
          {"converged", summary.converged},
          {"warnings", summary.warnings}};
}

void print_fit_summary(std::ostream& out, const std::string& title,
                       const surrogate::FitSummary& summary) {
  out << title << ": " << summary.model << ", " << summary.samples << " samples"
      << (summary.converged ? "" : ", NOT CONVERGED") << "\n";
  for (const auto& [name, value] : summary.hyperparameters)
    out << "  " << std::left << std::setw(24) << name << std::setprecision(6) << value << "\n";
  out << "  LOO RMSE " << std::setprecision(4) << summary.loo_rmse << " N, Q2 " << summary.q2
      << ", log-likelihood " << summary.log_likelihood << "\n";
  out << "  standardised LOO residuals:";
  for (double r : summary.standardized_loo_residuals) {
    out << " ";
    if (std::isnan(r))
      out << "-";  // undefined: see the warning
    else
      out << std::setprecision(3) << r;
  }
  out << "\n";
  for (const auto& warning : summary.warnings) out << "  warning: " << warning << "\n";
}

}  // namespace pantopt::app
