cmake_minimum_required(VERSION 3.25)
project(seastrip VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Ship and floating-body motions in waves: 2D BEM, strip theory, time domain")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent static libraries, so that they can be linked into shared objects too
# (language bindings, plug-ins).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(SEASTRIP_BUILD_TESTS "Build the unit and validation tests" ON)
option(SEASTRIP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SEASTRIP_OPENMP "Parallelise over frequencies with OpenMP" ON)

# All dependencies come from Debian 12 packages (scripts/install-deps.sh); nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(netCDF REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math root finding
if(SEASTRIP_OPENMP)
  find_package(OpenMP REQUIRED)
else()
  add_compile_options(-Wno-unknown-pragmas)  # the OpenMP pragmas are simply serial then
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

include(GNUInstallDirs)
add_subdirectory(src)
add_subdirectory(apps)

if(SEASTRIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEASTRIP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
