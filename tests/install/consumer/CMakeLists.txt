# A project outside pantopt that uses an installed pantopt, as a user would:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>   (run by tests/install/install_consumer.sh)
cmake_minimum_required(VERSION 3.20)
project(pantopt_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# PANTOPT_WANTED_VERSION: the version the test expects (the build's project version).
find_package(pantopt ${PANTOPT_WANTED_VERSION} REQUIRED)
message(STATUS "pantopt ${pantopt_VERSION} in ${pantopt_DIR}, data in ${pantopt_DATA_DIR}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pantopt::doe)
