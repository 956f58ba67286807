// bench_kriging: fits pantopt's Kriging (Matern-5/2, constant trend) on a training CSV, predicts
// the mean alone and then mean and variance at the rows of a test CSV (one predict_batch() call
// each), and prints one JSON object with the fit and prediction times, the test RMSE and the
// log-likelihood reached. CSV files have a header line
// and the columns x1..xd,y.
//
//   bench_kriging --train d2_train_n1000.csv --test d2_test.csv --starts 1 [--repeat 5]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/kriging.hpp"

namespace {

using pantopt::surrogate::SampleSet;

SampleSet read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw pantopt::Error("bench_kriging: cannot open " + path);
  std::string line;
  std::getline(in, line);  // header x1..xd,y
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
    if (row.size() < 2 || (!rows.empty() && row.size() != rows.front().size()))
      throw pantopt::Error("bench_kriging: " + path + " line " + std::to_string(rows.size() + 2) +
                           " has " + std::to_string(row.size()) + " columns");
    rows.push_back(row);
  }
  if (rows.empty()) throw pantopt::Error("bench_kriging: " + path + " has no data rows");
  SampleSet data(rows.front().size() - 1);
  for (std::vector<double>& row : rows) {
    const double y = row.back();
    row.pop_back();
    data.add(row, y);
  }
  return data;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Times pantopt's Kriging fit and prediction on CSV data (x1..xd,y)"};
  std::string train_path, test_path;
  int starts = 1;
  app.add_option("--train", train_path, "training CSV")->required();
  app.add_option("--test", test_path, "test CSV (same columns)")->required();
  app.add_option("--starts", starts, "likelihood optimiser starts (the peers use 1)")
      ->check(CLI::PositiveNumber);
  int repeat = 1;
  app.add_option("--repeat", repeat, "time each prediction this many times and report the fastest")
      ->check(CLI::PositiveNumber);
  bool pointwise = false;
  app.add_flag("--pointwise", pointwise, "also time predict() point by point (with gradients)");
  CLI11_PARSE(app, argc, argv);
  try {
    const SampleSet train = read_csv(train_path);
    const SampleSet test = read_csv(test_path);
    if (test.dim != train.dim)
      throw pantopt::Error("bench_kriging: the test file has " + std::to_string(test.dim) +
                           " inputs, the training file " + std::to_string(train.dim));
    pantopt::surrogate::SurrogateOptions options;
    options.kernel = pantopt::surrogate::KernelKind::matern52;
    options.trend = pantopt::surrogate::TrendKind::constant;
    options.starts = starts;
    const pantopt::surrogate::KrigingBuilder builder(options);

    auto start = std::chrono::steady_clock::now();
    const pantopt::surrogate::Kriging model = builder.train_kriging(train);
    const double fit_s = seconds_since(start);

    // Mean alone, then mean and variance, each by one predict_batch() call over the test rows;
    // the RMSE and mean variance come from the second.
    using pantopt::surrogate::PredictOutputs;
    pantopt::surrogate::BatchPrediction means, both;
    double predict_mean_s = 0.0, predict_s = 0.0;
    for (int r = 0; r < repeat; ++r) {
      start = std::chrono::steady_clock::now();
      means = model.predict_batch(test.inputs, test.dim, PredictOutputs::mean);
      const double mean_s = seconds_since(start);
      predict_mean_s = r == 0 ? mean_s : std::min(predict_mean_s, mean_s);
      start = std::chrono::steady_clock::now();
      both = model.predict_batch(test.inputs, test.dim, PredictOutputs::mean_variance);
      const double both_s = seconds_since(start);
      predict_s = r == 0 ? both_s : std::min(predict_s, both_s);
    }
    double pointwise_s = -1.0;
    if (pointwise) {
      start = std::chrono::steady_clock::now();
      for (std::size_t i = 0; i < test.size(); ++i) (void)model.predict(test.row(i));
      pointwise_s = seconds_since(start);
    }
    double squared_error = 0.0, variance_sum = 0.0, mean_difference = 0.0;
    for (std::size_t i = 0; i < test.size(); ++i) {
      squared_error += (both.mean[i] - test.outputs[i]) * (both.mean[i] - test.outputs[i]);
      variance_sum += both.variance[i];
      mean_difference = std::max(mean_difference, std::abs(both.mean[i] - means.mean[i]));
    }

    const pantopt::surrogate::FitSummary summary = model.summary();
    nlohmann::json out = {{"fit_s", fit_s},
                          {"predict_s", predict_s},
                          {"predict_mean_s", predict_mean_s},
                          {"predict_pointwise_s", pointwise_s},
                          {"mean_only_max_difference", mean_difference},
                          {"rmse", std::sqrt(squared_error / static_cast<double>(test.size()))},
                          {"mean_variance", variance_sum / static_cast<double>(test.size())},
                          {"log_likelihood", summary.log_likelihood},
                          {"n", train.size()},
                          {"d", train.dim},
                          {"starts", starts},
                          {"repeat", repeat},
                          {"linear_algebra", pantopt::surrogate::Kriging::linear_algebra()},
                          {"converged", summary.converged}};
    for (const auto& [name, value] : summary.hyperparameters) out["hyper"][name] = value;
    std::cout << out.dump() << "\n";
    return 0;
  } catch (const pantopt::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
