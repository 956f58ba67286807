# Every public header's usage example, compiled (never run): header_examples.py turns the
# `// Example:` block of each header into a function of one generated file per layer, so a stale
# example breaks the build; the ctest `header_examples_present` names headers without one.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(extractor ${CMAKE_CURRENT_SOURCE_DIR}/header_examples.py)
set(generated)
foreach(layer core pantograph surrogate optimize doe app)
  file(GLOB_RECURSE layer_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/pantopt/${layer}/*.hpp)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/examples_${layer}.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND Python3::Interpreter ${extractor} generate --root ${PROJECT_SOURCE_DIR} --layer ${layer}
            --out ${out}
    DEPENDS ${extractor} ${layer_headers}
    COMMENT "Extracting the usage examples of pantopt/${layer}")
  list(APPEND generated ${out})
endforeach()
add_library(pantopt_header_examples OBJECT ${generated})
target_link_libraries(pantopt_header_examples PRIVATE pantopt::app nlohmann_json::nlohmann_json
                                                      CLI11::CLI11)
# Examples declare what they show and do not use all of it.
target_compile_options(pantopt_header_examples PRIVATE -Wall -Wno-unused-variable
                                                       -Wno-unused-but-set-variable)
add_test(NAME header_examples_present
         COMMAND ${Python3_EXECUTABLE} ${extractor} check --root ${PROJECT_SOURCE_DIR})
