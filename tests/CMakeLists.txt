find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: fast (seconds), label "unit". Validation tests: against published data and
# analytic limits, label "validation". Both run by `ctest --preset release`.
function(seastrip_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE seastrip::seastrip GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    SEASTRIP_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    SEASTRIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SEASTRIP_BINARY="$<TARGET_FILE:seastrip>")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

seastrip_test(unit_core unit unit/core/error_test.cpp unit/core/enum_names_test.cpp)
seastrip_test(unit_hydrodb unit unit/hydrodb/database_test.cpp)
seastrip_test(unit_waves unit unit/waves/seeded_sea_test.cpp)
seastrip_test(unit_geometry unit unit/geometry/section_test.cpp unit/geometry/hull_test.cpp)
seastrip_test(unit_bem2d unit
  unit/bem2d/exponential_integral_test.cpp
  unit/bem2d/green_function_test.cpp
  unit/bem2d/finite_depth_green_function_test.cpp
  unit/bem2d/section_solver_test.cpp
  unit/bem2d/hull_pressure_test.cpp
  unit/bem2d/influence_lu_test.cpp
  unit/bem2d/wave_kernel_test.cpp
  unit/bem2d/vector_lanes_test.cpp
  unit/bem2d/real_lu_kernel_test.cpp)
# influence_lu_test, wave_kernel_test, vector_lanes_test and real_lu_kernel_test check private
# parts of src/bem2d.
target_include_directories(unit_bem2d PRIVATE ${PROJECT_SOURCE_DIR}/src)
# Warm solves allocate nothing: counted by replacing malloc in this executable alone (not in the
# AddressSanitizer build, which replaces it itself).
seastrip_test(unit_allocation unit unit/bem2d/solve_allocation_test.cpp support/allocation_counter.cpp)
seastrip_test(unit_roll unit unit/roll/ikeda_test.cpp)
seastrip_test(unit_memory unit unit/memory/retardation_test.cpp unit/memory/ship_memory_test.cpp unit/memory/database_memory_test.cpp
  unit/memory/strip_memory_cache_test.cpp)
seastrip_test(unit_timedomain unit unit/timedomain/wetted_section_test.cpp unit/timedomain/ship_wetted_hull_test.cpp
  unit/timedomain/rigid_body_test.cpp unit/timedomain/section_forces_test.cpp unit/timedomain/convolution_history_test.cpp)
# convolution_history_test checks a private part of src/timedomain.
target_include_directories(unit_timedomain PRIVATE ${PROJECT_SOURCE_DIR}/src)
seastrip_test(unit_motions2d unit unit/motions2d/section_body_test.cpp unit/motions2d/beam_sea_motions_test.cpp)
seastrip_test(unit_strip unit unit/strip/strip_test.cpp unit/strip/loads_test.cpp unit/strip/hull_pressure_test.cpp unit/strip/beam_sea_drift_test.cpp
  unit/strip/hydrodynamics_store_test.cpp)
seastrip_test(unit_scenario unit unit/scenario/scenario_test.cpp unit/scenario/sweep_test.cpp unit/scenario/sweep_pipeline_test.cpp)
seastrip_test(unit_io unit unit/io/section_csv_test.cpp unit/io/hydro2d_case_test.cpp unit/io/cli_test.cpp
  unit/io/motions2d_cli_test.cpp unit/io/hostile_input_test.cpp unit/io/hull_files_test.cpp unit/io/ship_cli_test.cpp unit/io/dataset_test.cpp
  unit/io/wamit_test.cpp unit/io/sweep_files_test.cpp unit/io/radiation_cache_test.cpp unit/io/strip_hydrodynamics_cache_test.cpp)
add_dependencies(unit_io seastrip)

seastrip_test(validation_bem2d validation
  validation/bem2d_vugts1968_test.cpp
  validation/bem2d_identities_test.cpp
  validation/bem2d_irregular_frequency_test.cpp
  validation/bem2d_drift_test.cpp
  validation/bem2d_finite_depth_test.cpp)

seastrip_test(validation_motions2d validation
  validation/roll_ikeda1978_test.cpp
  validation/motions2d_test.cpp)

seastrip_test(validation_memory validation
  validation/memory_kramers_kronig_test.cpp validation/memory_strip_speed_test.cpp)

seastrip_test(validation_timedomain validation
  validation/timedomain_test.cpp)

seastrip_test(validation_strip validation
  validation/strip_wigley_journee1992_test.cpp
  validation/strip_finite_depth_test.cpp)

seastrip_test(validation_timedomain_ship validation
  validation/timedomain_ship_test.cpp)

seastrip_test(validation_hydrodb validation
  validation/hydrodb_hemisphere_test.cpp validation/hydrodb_timedomain_test.cpp)

seastrip_test(validation_sweep validation
  validation/sweep_frequency_grid_test.cpp)

# The installed tree as a downstream project sees it: `cmake --install` into a temporary prefix,
# then tests/install/consumer.cpp built with find_package(seastrip) and with pkg-config, and run.
# `seastrip sweep`: threads, MPI ranks and a killed-and-restarted run give the same tables.
add_test(NAME Sweep.ThreadsRanksAndRestartGiveTheSameTables COMMAND ${PROJECT_SOURCE_DIR}/tests/sweep/run.sh $<TARGET_FILE:seastrip>)
set_tests_properties(Sweep.ThreadsRanksAndRestartGiveTheSameTables PROPERTIES LABELS sweep TIMEOUT 900)

add_test(NAME Install.ConsumerBuildsAndRunsAgainstTheInstalledTree
         COMMAND ${PROJECT_SOURCE_DIR}/tests/install/run.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Install.ConsumerBuildsAndRunsAgainstTheInstalledTree PROPERTIES LABELS install TIMEOUT 600)
if(SEASTRIP_PYTHON)  # the installed Python package imports too
  set_property(TEST Install.ConsumerBuildsAndRunsAgainstTheInstalledTree PROPERTY ENVIRONMENT "SEASTRIP_PYTHON=${Python3_EXECUTABLE}")
endif()

# The C++ examples of the scenario API (examples/library) write the same files as the command
# line on the same cases (CSV byte for byte, netCDF data exactly).
add_test(NAME Examples.LibraryProgramsWriteWhatTheCommandsWrite
         COMMAND ${PROJECT_SOURCE_DIR}/tests/examples/compare.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Examples.LibraryProgramsWriteWhatTheCommandsWrite PROPERTIES LABELS examples TIMEOUT 900)
