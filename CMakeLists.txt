cmake_minimum_required(VERSION 3.25)
project(granpipe VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every library can go into a shared object (a Python module) as well as the executables.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GRANPIPE_WERROR "Treat warnings as errors" OFF)
option(GRANPIPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRANPIPE_NATIVE "Optimise for the build machine (-march=native)" OFF)
option(GRANPIPE_BUILD_RENDER "Figures (Cairo, PLplot); OFF: `granpipe plot` says so, exit 3" ON)
option(GRANPIPE_BUILD_BENCH "The bench suite of `granpipe bench` and the Google Benchmark \
microbenchmarks of bench/" ON)
include(CTest)  # BUILD_TESTING: the tests of tests/ (GoogleTest)
include(GNUInstallDirs)
option(GRANPIPE_FUZZ "Build the parser fuzz harnesses (clang++, libFuzzer; tests/fuzz)" OFF)
# Debian's interpreter, which has the apt packages the Python tests and the Python module
# import (yaml, numpy, pandas, vtk), ahead of any other python3 on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
# The Python module `granpipe` (python/, docs/python.md): on by default when pybind11 and
# Python's headers are there. Not in a sanitizer or fuzz build: a module built with ASan
# cannot be loaded into a python that was not (the ASan runtime must come first).
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND Python3_Development.Module_FOUND AND NOT GRANPIPE_SANITIZE
   AND NOT GRANPIPE_FUZZ)
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(GRANPIPE_BUILD_PYTHON "The Python module granpipe (pybind11; python/)" ${python_default})
if(GRANPIPE_BUILD_PYTHON AND (GRANPIPE_SANITIZE OR GRANPIPE_FUZZ))
  message(FATAL_ERROR "GRANPIPE_BUILD_PYTHON: a module built with the sanitizers cannot be "
                      "loaded into a plain python; build it without GRANPIPE_SANITIZE/FUZZ")
endif()
if(GRANPIPE_BUILD_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "GRANPIPE_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev)")
endif()

# Flags shared by every target of the project.
add_library(granpipe_flags INTERFACE)
target_compile_options(granpipe_flags INTERFACE -Wall -Wextra -Wshadow -Wpedantic)
if(GRANPIPE_WERROR)
  target_compile_options(granpipe_flags INTERFACE -Werror)
endif()
if(GRANPIPE_SANITIZE)
  # GCC 12 warns "may be used uninitialized" inside libstdc++'s <regex> when the
  # sanitizers' instrumentation changes inlining (a known false positive); the release
  # build keeps the warning.
  target_compile_options(granpipe_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=undefined
                                                  -Wno-maybe-uninitialized)
  target_link_options(granpipe_flags INTERFACE -fsanitize=address,undefined)
endif()
# Fuzzing: every library instrumented for libFuzzer's coverage and checked by ASan + UBSan;
# the harnesses of tests/fuzz link libFuzzer itself.
if(GRANPIPE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRANPIPE_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(granpipe_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                  -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(granpipe_flags INTERFACE -fsanitize=address,undefined)
endif()
if(GRANPIPE_NATIVE)
  target_compile_options(granpipe_flags INTERFACE -march=native)
endif()
# Bit-for-bit reproducibility: no FMA contraction, so results do not depend on the
# compiler's choice of fused multiply-adds.
target_compile_options(granpipe_flags INTERFACE -ffp-contract=off)
# Position-independent code without the cost of symbol interposition: calls inside a
# library may be inlined as in an executable (no library of granpipe is meant to be
# interposed).
target_compile_options(granpipe_flags INTERFACE -fno-semantic-interposition)
target_compile_definitions(granpipe_flags INTERFACE GRANPIPE_VERSION="${PROJECT_VERSION}")

find_package(PkgConfig REQUIRED)
find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# MPI (OpenMPI of Debian) for `granpipe sweep` under mpirun: only src/run/sweep_ranks_mpi.cpp
# uses it; without it a sweep runs in one process (sweep_ranks_serial.cpp).
find_package(MPI COMPONENTS CXX QUIET)
option(GRANPIPE_WITH_MPI "granpipe sweep spreads its members over mpirun's ranks" ${MPI_CXX_FOUND})
if(GRANPIPE_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "GRANPIPE_WITH_MPI=ON, but no MPI found (apt-get install libopenmpi-dev)")
endif()
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
# HDF5's C library (io/h5md_trajectory), through pkg-config as the other C libraries:
# FindHDF5's C component would need the C language enabled here and in every consumer.
pkg_check_modules(HDF5C REQUIRED IMPORTED_TARGET hdf5)
if(GRANPIPE_BUILD_RENDER)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
endif()
if(GRANPIPE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()

# One target per layer folder, linked as the table of ARCHITECTURE.md says.
include(cmake/GranpipeLayers.cmake)
add_subdirectory(src)
if(GRANPIPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GRANPIPE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
# The CMake package, the man page and the bash completion (`make install`).
include(cmake/GranpipeInstall.cmake)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
