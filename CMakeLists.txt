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

# Headers sit beside their sources under pantopt/<layer>/ and are included by their path from the
# repository root, "pantopt/<layer>/<file>.hpp": the include names the file on disk.
# Warnings as errors on the project's own code only (not on third-party headers).
add_library(pantopt_warnings INTERFACE)
target_compile_options(pantopt_warnings INTERFACE -Wall -Wextra -Werror)

# pantopt_layer(NAME SOURCES... DEPS ...): one static library target per layer, pantopt::NAME.
function(pantopt_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(pantopt_${name} STATIC ${L_SOURCES})
  add_library(pantopt::${name} ALIAS pantopt_${name})
  target_include_directories(pantopt_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(pantopt_${name} PUBLIC ${L_PUBLIC_DEPS} PRIVATE pantopt_warnings ${L_PRIVATE_DEPS})
endfunction()

set(PANTOPT_DATA_DIR ${CMAKE_SOURCE_DIR}/data)

add_subdirectory(pantopt/core)
add_subdirectory(pantopt/pantograph)
add_subdirectory(pantopt/surrogate)
add_subdirectory(pantopt/optimize)
add_subdirectory(pantopt/doe)
add_subdirectory(pantopt/app)

option(PANTOPT_BUILD_BENCH "Build the benchmarks in bench/ (not run by CI)" ON)
if(PANTOPT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
