// Test-set accuracy of Kriging on the d2 benchmark (uplift over angle deg and speed km/h, 200 LHS
// training rows, 5000 test rows), against scikit-learn's GaussianProcessRegressor (Matern-5/2,
// anisotropic, constant mean) which reaches a test RMSE of 0.038 on the same files.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "pantopt/surrogate/kriging.hpp"

namespace pantopt::surrogate {
namespace {

SampleSet read_csv(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  std::getline(in, line);  // header x1,x2,y
  SampleSet data(2);
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string a, b, y;
    std::getline(fields, a, ',');
    std::getline(fields, b, ',');
    std::getline(fields, y, ',');
    data.add({std::stod(a), std::stod(b)}, std::stod(y));
  }
  return data;
}

TEST(KrigingAccuracy, D2TestRmseAsMeasuredAndBelowScikitLearn) {
  const SampleSet train = read_csv(std::string(PANTOPT_DATA_DIR) + "/bench/d2_train_n200.csv");
  const SampleSet test = read_csv(std::string(PANTOPT_DATA_DIR) + "/bench/d2_test.csv");
  ASSERT_EQ(train.size(), 200u);
  ASSERT_EQ(test.size(), 5000u);
  const auto start = std::chrono::steady_clock::now();
  const Kriging model = KrigingBuilder().train_kriging(train);  // Matern-5/2, constant, no nugget
  const double fit_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < test.size(); ++i)
    sum_sq += std::pow(model.predict(test.row(i)).mean - test.outputs[i], 2);
  const double rmse = std::sqrt(sum_sq / static_cast<double>(test.size()));
  const FitSummary s = model.summary();
  std::cout << "d2 n=200: test RMSE " << rmse << ", log-likelihood " << s.log_likelihood
            << ", LOO RMSE " << s.loo_rmse << ", fit " << fit_s << " s\n";
  for (const auto& [name, value] : s.hyperparameters)
    std::cout << "  " << name << " = " << value << "\n";
  // Measured 0.01382 (scikit-learn: 0.038); the bound leaves 9 % for other compilers and flags
  // (the sanitizer build's -O1), not the factor of three a regression could hide in.
  EXPECT_LE(rmse, 0.015);
  EXPECT_TRUE(s.converged);
}

}  // namespace
}  // namespace pantopt::surrogate
