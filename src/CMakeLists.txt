# One library per module; links express the one-way dependencies
# (core <- geometry, waves <- bem2d <- strip <- memory <- timedomain; geometry <- roll;
# bem2d, roll <- motions2d <- timedomain; roll <- strip; io reads and writes them).
function(seastrip_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(seastrip_${name} ${ARG_SOURCES})
  add_library(seastrip::${name} ALIAS seastrip_${name})
  target_include_directories(seastrip_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(seastrip_${name} PUBLIC ${ARG_DEPENDS})
endfunction()

seastrip_module(core SOURCES core/error.cpp core/quadrature.cpp DEPENDS fmt::fmt)

add_library(seastrip_waves INTERFACE)
add_library(seastrip::waves ALIAS seastrip_waves)
target_include_directories(seastrip_waves INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(seastrip_waves INTERFACE seastrip::core)

seastrip_module(geometry SOURCES geometry/section.cpp geometry/hull.cpp geometry/hydrostatics.cpp DEPENDS seastrip::core)

seastrip_module(bem2d
  SOURCES bem2d/exponential_integral.cpp bem2d/green_function.cpp bem2d/section_solver.cpp
  DEPENDS seastrip::geometry seastrip::waves Eigen3::Eigen)
if(SEASTRIP_OPENMP)
  target_link_libraries(seastrip_bem2d PUBLIC OpenMP::OpenMP_CXX)
endif()

seastrip_module(roll SOURCES roll/ikeda.cpp DEPENDS seastrip::geometry)

seastrip_module(motions2d
  SOURCES motions2d/section_body.cpp motions2d/beam_sea_motions.cpp
  DEPENDS seastrip::bem2d seastrip::roll Boost::headers)

seastrip_module(strip
  SOURCES strip/ship.cpp strip/seakeeping.cpp strip/ship_roll_damping.cpp strip/irregular.cpp strip/loads.cpp
  DEPENDS seastrip::bem2d seastrip::roll Boost::headers)
if(SEASTRIP_OPENMP)
  target_link_libraries(seastrip_strip PUBLIC OpenMP::OpenMP_CXX)
endif()

seastrip_module(memory SOURCES memory/retardation.cpp memory/state_space.cpp memory/ship_memory.cpp memory/strip_memory.cpp DEPENDS seastrip::bem2d seastrip::strip)

seastrip_module(timedomain
  SOURCES timedomain/wetted_section.cpp timedomain/simulation.cpp timedomain/ship_simulation.cpp timedomain/ship_wetted_hull.cpp
  DEPENDS seastrip::memory seastrip::motions2d)

seastrip_module(io
  SOURCES io/atomic_file.cpp io/section_csv.cpp io/hydro2d_output.cpp io/hydro2d_case.cpp io/toml_case_reader.cpp io/netcdf_writer.cpp
    io/motions2d_case.cpp io/motions2d_output.cpp io/simulate2d_case.cpp io/simulate2d_output.cpp io/hull_files.cpp io/ship_case.cpp io/strip_output.cpp io/ship_simulation_output.cpp io/ship_setup.cpp
  DEPENDS seastrip::timedomain seastrip::motions2d seastrip::strip seastrip::bem2d netCDF::netcdf)
target_link_libraries(seastrip_io PRIVATE tomlplusplus::tomlplusplus)

# Complex multiply/divide without the C99 Annex G inf/NaN recovery (libgcc __muldc3/__divdc3):
# the kernels never produce infinities on purpose, and the recovery code costs ~10 % here.
target_compile_options(seastrip_bem2d PRIVATE -fcx-fortran-rules)

# `#pragma omp simd` reductions in the time-stepping kernels (memory convolutions) vectorise
# without the OpenMP runtime, also in builds with SEASTRIP_OPENMP off.
target_compile_options(seastrip_timedomain PRIVATE -fopenmp-simd)
