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
option(SEASTRIP_MPI "Run sweeps over MPI ranks when MPI is found" ON)
option(SEASTRIP_PYTHON "Build the Python package (pybind11; on in the release preset)" OFF)
option(SEASTRIP_FUZZ "Build the libFuzzer targets of the readers (clang; the asan preset)" OFF)

# All dependencies come from Debian 12 packages (scripts/install-deps.sh); nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(netCDF REQUIRED)
# HDF5, netCDF-4's storage, by pkg-config (CMake's FindHDF5 needs the C language enabled): io
# quiets its per-thread diagnostics (src/io/hdf5_diagnostics.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
find_package(tomlplusplus 3 REQUIRED)
set(SEASTRIP_WITH_MPI OFF)
if(SEASTRIP_MPI)
  find_package(MPI COMPONENTS CXX)  # optional: `seastrip sweep` over ranks
  if(MPI_CXX_FOUND)
    set(SEASTRIP_WITH_MPI ON)
  endif()
endif()
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math root finding
if(SEASTRIP_OPENMP)
  find_package(OpenMP REQUIRED)
else()
  add_compile_options(-Wno-unknown-pragmas)  # the OpenMP pragmas are simply serial then
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# seastrip parallelises over frequencies, stations and sea states itself; Eigen's own OpenMP
# matrix products would make a result's last bits depend on the thread count (the finite-depth
# influence products are large enough for Eigen to split them), so they stay serial.
add_compile_definitions(EIGEN_DONT_PARALLELIZE)

include(GNUInstallDirs)
if(SEASTRIP_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(src)
add_subdirectory(apps)
if(SEASTRIP_PYTHON)
  add_subdirectory(python)
endif()
if(SEASTRIP_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(examples/library)
endif()
if(SEASTRIP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SEASTRIP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# `cmake --install`: headers, the module libraries, the program, a CMake package
# (find_package(seastrip) gives seastrip::seastrip) and a pkg-config file (seastrip.pc).
include(CMakePackageConfigHelpers)
get_property(seastrip_modules GLOBAL PROPERTY SEASTRIP_MODULES)
install(TARGETS ${seastrip_modules} EXPORT seastripTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/seastrip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(seastrip_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/seastrip)
install(EXPORT seastripTargets NAMESPACE seastrip:: DESTINATION ${seastrip_cmake_dir})
configure_package_config_file(cmake/seastripConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/seastripConfig.cmake
                              INSTALL_DESTINATION ${seastrip_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/seastripConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/seastripConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/seastripConfigVersion.cmake
        DESTINATION ${seastrip_cmake_dir})
set(SEASTRIP_PC_OPENMP "")
if(SEASTRIP_OPENMP)
  set(SEASTRIP_PC_OPENMP "${OpenMP_CXX_FLAGS}")
endif()
set(SEASTRIP_PC_MPI "")
if(SEASTRIP_WITH_MPI)
  list(JOIN MPI_CXX_LIBRARIES " " SEASTRIP_PC_MPI)
endif()
string(REGEX REPLACE "[^/]+" ".." SEASTRIP_PC_UP "${CMAKE_INSTALL_LIBDIR}/pkgconfig")  # back to the prefix
configure_file(cmake/seastrip.pc.in ${CMAKE_CURRENT_BINARY_DIR}/seastrip.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/seastrip.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
