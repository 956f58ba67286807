# Benchmarks (not run by CI): bench_kriging times a Kriging fit and prediction on CSV data; see
# bench/README.md and bench/run_kriging_bench.sh for the comparison with the peer libraries.
add_executable(bench_kriging kriging_bench.cpp)
target_link_libraries(bench_kriging PRIVATE pantopt::surrogate pantopt::core CLI11::CLI11
                                            nlohmann_json::nlohmann_json pantopt_warnings)
# Google Benchmark (Debian's libbenchmark-dev) of the likelihood, a fit, batch prediction, one
# Ipopt solve and one refinement step; built only when the library is found.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_kriging_gbench kriging_gbench.cpp)
  target_link_libraries(bench_kriging_gbench PRIVATE pantopt::doe pantopt::optimize
                        pantopt::surrogate pantopt::core Eigen3::Eigen benchmark::benchmark
                        pantopt_warnings)
endif()
