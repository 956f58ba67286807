# Benchmarks (not run by CI): bench_kriging times a Kriging fit and prediction on CSV data; see
# bench/README.md and bench/run_kriging_bench.sh for the comparison with the peer libraries.
add_executable(bench_kriging kriging_bench.cpp)
target_link_libraries(bench_kriging PRIVATE pantopt::surrogate pantopt::core CLI11::CLI11
                                            nlohmann_json::nlohmann_json pantopt_warnings)
# Google Benchmark (Debian's libbenchmark-dev) of the likelihood, a fit, batch prediction, one
# Ipopt solve and one refinement step (bench_kriging_gbench), and of the built-in model's
# evaluations per second (bench_model_gbench); built only when the library is found.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_kriging_gbench kriging_gbench.cpp)
  target_link_libraries(bench_kriging_gbench PRIVATE pantopt::doe pantopt::optimize
                        pantopt::surrogate pantopt::core Eigen3::Eigen benchmark::benchmark
                        pantopt_warnings)
  add_executable(bench_model_gbench model_gbench.cpp)
  target_link_libraries(bench_model_gbench PRIVATE pantopt::pantograph pantopt::core
                        benchmark::benchmark pantopt_warnings)
  target_compile_definitions(bench_model_gbench PRIVATE PANTOPT_DATA_DIR="${PANTOPT_DATA_DIR}")
endif()
