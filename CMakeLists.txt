cmake_minimum_required(VERSION 3.22)
project(coral VERSION 0.1.0 DESCRIPTION "Coupled Offshore Response Analysis Library" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CORAL_BUILD_TESTS "Build the test suite" ON)
option(CORAL_BUILD_BENCH "Build the benchmarks" ON)
option(CORAL_WERROR "Treat warnings as errors" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 false positives in libstdc++ string/variant code (GCC bugs 105329, 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict -Wno-maybe-uninitialized)
endif()
if(CORAL_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options iostreams filesystem system)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)  # all transforms (Welch spectra, IRFs, QTF synthesis)

# SuiteSparse (Debian's 5.x ships no CMake config): CHOLMOD and UMFPACK for the sparse
# line and coupled-system factorisations, symbolic analysis reused between steps.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(ss_lib cholmod umfpack amd colamd camd ccolamd suitesparseconfig)
  find_library(SUITESPARSE_${ss_lib}_LIBRARY ${ss_lib} REQUIRED)
  list(APPEND SUITESPARSE_LIBRARIES ${SUITESPARSE_${ss_lib}_LIBRARY})
endforeach()
add_library(SuiteSparse::SuiteSparse INTERFACE IMPORTED)
target_include_directories(SuiteSparse::SuiteSparse INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(SuiteSparse::SuiteSparse INTERFACE ${SUITESPARSE_LIBRARIES})

# Where the third-party reference data lives (beside the checkout, never copied in).
set(CORAL_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "shared reference data folder")

add_subdirectory(lib)
add_subdirectory(apps)

if(CORAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CORAL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
