cmake_minimum_required(VERSION 3.20)
project(pantopt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(SQLite3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

include(GNUInstallDirs)

# Warnings on the project's own code only (not on third-party headers); as errors with
# PANTOPT_WERROR (CI turns it on, scripts/test.sh). Build-only: never exported or installed.
option(PANTOPT_WERROR "Treat compiler warnings as errors" OFF)
add_library(pantopt_warnings INTERFACE)
target_compile_options(pantopt_warnings INTERFACE -Wall -Wextra $<$<BOOL:${PANTOPT_WERROR}>:-Werror>)

# Sanitizers on every target this project builds (libraries, executable, tests, benchmarks), e.g.
# -DPANTOPT_SANITIZE=address,undefined (scripts/test.sh's second build, build-asan). A finding
# aborts the program, so the test that met it fails. Third-party libraries stay uninstrumented.
set(PANTOPT_SANITIZE "" CACHE STRING "Sanitizers for all targets, e.g. address,undefined")
if(PANTOPT_SANITIZE)
  add_compile_options(-fsanitize=${PANTOPT_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${PANTOPT_SANITIZE})
  # GCC 12 under -fsanitize=address warns "may be used uninitialized" inside std::regex and
  # std::function (libstdc++ headers; GCC documents such false positives of the sanitizers),
  # which -Werror turns into a failed build of the tests that use <regex>.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# PANTOPT_NATIVE: every target this project builds, for this machine's instruction set up to
# AVX2 / FMA (-march=native -mno-avx512f; bench/README.md measures the gain). Off by default, so
# that binaries run on any x86-64. All targets alike, and Eigen's alignment held at 16 bytes:
# Eigen objects built for different alignments must never meet (in this project's layers, or in
# Ceres, which Debian builds for SSE2). AVX-512 is left out (GCC 12 reports its own AVX-512
# headers as maybe uninitialised). With GCC, -Wno-array-bounds: GCC 12 reports Eigen's 4-wide
# packet loop as reading past a Vector2d copied into a VectorXd, a branch the size rules out at
# run time (a known false positive), which -Werror would turn into a failed build.
option(PANTOPT_NATIVE "Build for this machine's CPU (-march=native, without AVX-512)" OFF)
if(PANTOPT_NATIVE)
  add_compile_options(-march=native -mno-avx512f)
  add_compile_definitions(EIGEN_MAX_ALIGN_BYTES=16)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-array-bounds)
  endif()
endif()

# libFuzzer targets in fuzz/ (scripts/fuzz.sh): clang only, in a build directory of their own
# (-DPANTOPT_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++). The layers are built with coverage
# instrumentation, AddressSanitizer and UndefinedBehaviorSanitizer.
option(PANTOPT_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(PANTOPT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PANTOPT_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The version, from project(VERSION), in one generated header: "pantopt/core/version.hpp".
set(PANTOPT_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated)
configure_file(cmake/version.hpp.in ${PANTOPT_GENERATED_INCLUDE_DIR}/pantopt/core/version.hpp @ONLY)

# Headers sit beside their sources under pantopt/<layer>/ and are included by their path from the
# repository root, "pantopt/<layer>/<file>.hpp": the include names the file on disk. Installed,
# the same names resolve under <prefix>/include.
# pantopt_layer(NAME SOURCES... DEPS ...): one static library target per layer, pantopt::NAME,
# installed and exported (cmake/install.cmake).
function(pantopt_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(pantopt_${name} STATIC ${L_SOURCES})
  add_library(pantopt::${name} ALIAS pantopt_${name})
  set_target_properties(pantopt_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(pantopt_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                    $<BUILD_INTERFACE:${PANTOPT_GENERATED_INCLUDE_DIR}>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(pantopt_${name} PUBLIC ${L_PUBLIC_DEPS}
                                        PRIVATE $<BUILD_INTERFACE:pantopt_warnings> ${L_PRIVATE_DEPS})
  set_property(GLOBAL APPEND PROPERTY PANTOPT_LAYER_TARGETS pantopt_${name})
endfunction()

# The data folder: the source tree's data/ for the build tree (compiled in), installed to
# <prefix>/share/pantopt and found there from <prefix>/bin at run time
# (pantopt/pantograph/data_paths.hpp).
set(PANTOPT_DATA_DIR ${PROJECT_SOURCE_DIR}/data)
set(PANTOPT_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/pantopt)
file(RELATIVE_PATH PANTOPT_DATA_DIR_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/pantopt)

add_subdirectory(pantopt/core)
add_subdirectory(pantopt/pantograph)
add_subdirectory(pantopt/surrogate)
add_subdirectory(pantopt/optimize)
add_subdirectory(pantopt/doe)
add_subdirectory(pantopt/app)
# The executable where the README's commands run it: build/app/pantopt.
set_target_properties(pantopt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)

include(cmake/install.cmake)

if(PANTOPT_FUZZ)
  add_subdirectory(fuzz)
endif()

option(PANTOPT_BUILD_BENCH "Build the benchmarks in bench/ (not run by CI)" ON)
if(PANTOPT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(CTest)
# PANTOPT_UNITY_TESTS (scripts/test.sh's build-asan): the app's end-to-end test programs, the
# heaviest to compile, each built from a few unity translation units (about 0.45 times the
# compiler time of one object per file, measured under ASan). Their test files must not define
# helpers of the same name at namespace scope; the other programs' files do, so they stay one
# object per file.
option(PANTOPT_UNITY_TESTS "Unity-build the app's test programs (build-asan)" OFF)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  if(PANTOPT_UNITY_TESTS)
    set_target_properties(test_app_cli test_app_campaign PROPERTIES UNITY_BUILD ON)
  endif()
endif()
