# libFuzzer targets (PANTOPT_FUZZ=ON with clang; run by scripts/fuzz.sh). Each reads one input
# format from bytes; a crash, a sanitizer report or an exception other than pantopt::Error is a
# finding. Seeds: fuzz/corpus/<target>/.
function(pantopt_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS} pantopt_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

pantopt_fuzz_target(fuzz_campaign_file SOURCES campaign_file_fuzz.cpp LIBS pantopt::doe)
pantopt_fuzz_target(fuzz_evaluation_csv SOURCES evaluation_csv_fuzz.cpp LIBS pantopt::core)
pantopt_fuzz_target(fuzz_json_result SOURCES json_result_fuzz.cpp LIBS pantopt::core)
