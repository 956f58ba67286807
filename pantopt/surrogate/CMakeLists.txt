pantopt_layer(surrogate
  SOURCES
    builder.cpp
    detail/loo_statistics.cpp
    detail/polynomial_basis.cpp
    detail/unit_box.cpp
    kriging.cpp
    kriging/blas.cpp
    kriging/conditioning.cpp
    kriging/cross_correlation.cpp
    kriging/hyperparameter_search.cpp
    kriging/likelihood.cpp
    kriging/prediction.cpp
    kriging/subset.cpp
    polynomial.cpp
    sample_set.cpp
    surrogate.cpp
    surrogate_options.cpp
  PUBLIC_DEPS pantopt::core
  PRIVATE_DEPS Eigen3::Eigen Ceres::ceres
)
# The batch prediction's kernel loops vectorise (libmvec's exp, sqrt) only without errno and, with
# GCC, OpenMP's simd pragmas (no OpenMP runtime); the rest of the project keeps the defaults.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_property(SOURCE kriging/cross_correlation.cpp APPEND PROPERTY COMPILE_OPTIONS -fno-math-errno)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_property(SOURCE kriging/cross_correlation.cpp APPEND PROPERTY COMPILE_OPTIONS -fopenmp-simd)
endif()
# OFF compiles those loops once, for the baseline ISA only: the clone a CPU without AVX2 runs,
# which the sanitizer build of scripts/test.sh tests this way on any machine.
option(PANTOPT_KERNEL_CLONES "Compile the kernel loops for the baseline and for x86-64-v3 (AVX2)" ON)
if(NOT PANTOPT_KERNEL_CLONES)
  set_property(SOURCE kriging/cross_correlation.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               PANTOPT_NO_KERNEL_CLONES)
endif()
# OpenBLAS's multithreaded LAPACK for the Kriging's Cholesky factor and triangular inverses when
# the library is found (Debian: libopenblas-dev); Eigen's own kernels otherwise.
option(PANTOPT_OPENBLAS "Factorise large Kriging correlation matrices with OpenBLAS" ON)
if(PANTOPT_OPENBLAS)
  find_library(PANTOPT_OPENBLAS_LIBRARY NAMES openblas)
  if(PANTOPT_OPENBLAS_LIBRARY)
    target_link_libraries(pantopt_surrogate PRIVATE ${PANTOPT_OPENBLAS_LIBRARY})
    set_property(SOURCE kriging/blas.cpp APPEND PROPERTY COMPILE_DEFINITIONS
                 PANTOPT_WITH_OPENBLAS)
  else()
    message(WARNING "OpenBLAS not found (Debian: libopenblas-dev): the Kriging factorises with "
                    "Eigen's own kernels, about 2x slower fits and predictions at n = 1000-2000")
  endif()
endif()
