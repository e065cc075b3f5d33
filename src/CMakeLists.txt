# One library per module; links express the one-way dependencies
# (core <- geometry, waves <- bem2d <- strip <- memory <- timedomain; geometry <- roll;
# bem2d, roll <- motions2d <- timedomain; roll <- strip; core <- hydrodb;
# timedomain, strip, hydrodb <- scenario <- io).
include(GNUInstallDirs)

function(seastrip_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(seastrip_${name} ${ARG_SOURCES})
  add_library(seastrip::${name} ALIAS seastrip_${name})
  set_target_properties(seastrip_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(seastrip_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(seastrip_${name} PUBLIC ${ARG_DEPENDS})
  set_property(GLOBAL APPEND PROPERTY SEASTRIP_MODULES seastrip_${name})
endfunction()

# The version and `git describe`, refreshed at every build (cmake/write_version.cmake).
set(version_source ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
set(version_command ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${version_source}
    -DVERSION=${PROJECT_VERSION} -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/core/version.cpp.in
    -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake)
execute_process(COMMAND ${version_command})
add_custom_target(seastrip_version COMMAND ${version_command} BYPRODUCTS ${version_source}
                  COMMENT "Version: git describe" VERBATIM)

seastrip_module(core SOURCES core/error.cpp core/limits.cpp core/vector_lanes.cpp core/quadrature.cpp ${version_source} DEPENDS fmt::fmt)
add_dependencies(seastrip_core seastrip_version)

add_library(seastrip_waves INTERFACE)
add_library(seastrip::waves ALIAS seastrip_waves)
set_target_properties(seastrip_waves PROPERTIES EXPORT_NAME waves)
target_include_directories(seastrip_waves INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(seastrip_waves INTERFACE seastrip::core)
set_property(GLOBAL APPEND PROPERTY SEASTRIP_MODULES seastrip_waves)

# A rigid body's frequency-domain hydrodynamic database (from a 3D panel code or the strips).
seastrip_module(hydrodb SOURCES hydrodb/database.cpp DEPENDS seastrip::core Eigen3::Eigen)

seastrip_module(geometry SOURCES geometry/section.cpp geometry/hull.cpp geometry/hydrostatics.cpp DEPENDS seastrip::core)

seastrip_module(bem2d
  SOURCES bem2d/exponential_integral.cpp bem2d/green_function.cpp bem2d/finite_depth_green_function.cpp bem2d/section_solver.cpp bem2d/influence_lu.cpp bem2d/real_lu_kernel.cpp bem2d/drift.cpp bem2d/hull_pressure.cpp
  DEPENDS seastrip::geometry seastrip::waves Eigen3::Eigen Boost::headers)
if(SEASTRIP_OPENMP)
  target_link_libraries(seastrip_bem2d PUBLIC OpenMP::OpenMP_CXX)
endif()

seastrip_module(roll SOURCES roll/ikeda.cpp DEPENDS seastrip::geometry)

seastrip_module(motions2d
  SOURCES motions2d/section_body.cpp motions2d/beam_sea_motions.cpp
  DEPENDS seastrip::bem2d seastrip::roll Boost::headers)

seastrip_module(strip
  SOURCES strip/ship.cpp strip/frequency_plan.cpp strip/seakeeping.cpp strip/hull_pressure.cpp strip/beam_sea_drift.cpp strip/ship_roll_damping.cpp strip/irregular.cpp strip/loads.cpp strip/added_resistance.cpp strip/hydrodynamics_store.cpp
  DEPENDS seastrip::bem2d seastrip::roll Boost::headers)
if(SEASTRIP_OPENMP)
  target_link_libraries(seastrip_strip PUBLIC OpenMP::OpenMP_CXX)
endif()

seastrip_module(memory SOURCES memory/radiation_kernels.cpp memory/retardation.cpp memory/state_space.cpp memory/ship_memory.cpp memory/strip_memory.cpp memory/database_memory.cpp memory/trig_lanes.cpp
  DEPENDS seastrip::bem2d seastrip::strip seastrip::hydrodb)

seastrip_module(timedomain
  SOURCES timedomain/wetted_section.cpp timedomain/simulation.cpp timedomain/ship_simulation.cpp timedomain/ship_simulator.cpp timedomain/vertical_load_observer.cpp timedomain/ship_wetted_hull.cpp
    timedomain/rigid_body_simulator.cpp timedomain/physics_checks.cpp timedomain/forces/linear_excitation.cpp timedomain/forces/linear_spring_damper.cpp
    timedomain/forces/viscous_roll_damping.cpp timedomain/forces/radiation_convolution.cpp
    timedomain/forces/radiation_state_space.cpp timedomain/forces/wetted_hull.cpp
    timedomain/forces/section_radiation_convolution.cpp timedomain/forces/section_radiation_state_space.cpp
    timedomain/forces/wetted_section_force.cpp timedomain/forces/amplitude_dependent_roll_damping.cpp
  DEPENDS seastrip::memory seastrip::motions2d)

# Typed scenarios and the run policies of every analysis (scenario/*.hpp).
seastrip_module(scenario
  SOURCES scenario/section_scenario.cpp scenario/section_frequency_domain.cpp scenario/section_simulation.cpp
    scenario/ship_scenario.cpp scenario/ship_frequency_domain.cpp scenario/ship_database.cpp scenario/ship_simulation.cpp
    scenario/ship_database_simulation.cpp scenario/sweep_plan.cpp scenario/sweep_units.cpp scenario/sweep_results.cpp
    scenario/sweep_executor.cpp
  DEPENDS seastrip::timedomain seastrip::strip seastrip::motions2d seastrip::hydrodb)
# Sweeps over MPI ranks when CMake finds MPI (libopenmpi-dev); without it, threads alone.
if(SEASTRIP_WITH_MPI)
  target_link_libraries(seastrip_scenario PRIVATE MPI::MPI_CXX)
  target_compile_definitions(seastrip_scenario PRIVATE SEASTRIP_HAVE_MPI)
endif()
if(SEASTRIP_OPENMP)
  target_link_libraries(seastrip_scenario PRIVATE OpenMP::OpenMP_CXX)
endif()

seastrip_module(io
  SOURCES io/atomic_file.cpp io/ranges.cpp io/section_csv.cpp io/hydro2d_output.cpp io/toml_case_reader.cpp io/netcdf_writer.cpp
    io/section_case.cpp io/motions2d_output.cpp io/simulate2d_output.cpp io/hull_files.cpp io/ship_case.cpp io/strip_output.cpp
    io/ship_simulation_output.cpp io/section_reports.cpp io/ship_reports.cpp io/dataset.cpp io/result_datasets.cpp io/wamit_writer.cpp io/wamit_reader.cpp io/netcdf_reader.cpp io/netcdf_header_check.cpp io/netcdf_database.cpp io/input_file.cpp io/sweep_files.cpp io/radiation_cache.cpp io/cache_files.cpp io/strip_hydrodynamics_cache.cpp io/hdf5_diagnostics.cpp
  DEPENDS seastrip::scenario netCDF::netcdf)
# HDF5 (netCDF-4's storage) directly only to quiet its per-thread error printing (io/hdf5_diagnostics.hpp).
target_link_libraries(seastrip_io PRIVATE tomlplusplus::tomlplusplus PkgConfig::HDF5)

# Complex multiply/divide without the C99 Annex G inf/NaN recovery (libgcc __muldc3/__divdc3):
# the kernels never produce infinities on purpose, and the recovery code costs ~10 % here.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(seastrip_bem2d PRIVATE -fcx-fortran-rules)
endif()

# `#pragma omp simd` reductions in the time-stepping kernels (memory convolutions) vectorise
# without the OpenMP runtime, also in builds with SEASTRIP_OPENMP off.
target_compile_options(seastrip_timedomain PRIVATE -fopenmp-simd)

# The whole library as one target: seastrip::seastrip (also for find_package consumers).
add_library(seastrip_all INTERFACE)
add_library(seastrip::seastrip ALIAS seastrip_all)
set_target_properties(seastrip_all PROPERTIES EXPORT_NAME seastrip)
target_link_libraries(seastrip_all INTERFACE seastrip::io seastrip::scenario)
set_property(GLOBAL APPEND PROPERTY SEASTRIP_MODULES seastrip_all)
