# The main example of `seastrip simulate` is compiled in from the example files themselves, so the
# built-in case and examples/s175 cannot drift apart.
set(main_example_case_file ${PROJECT_SOURCE_DIR}/examples/s175/simulate_irregular.toml)
set(main_example_hull_file ${PROJECT_SOURCE_DIR}/examples/s175/s175.seaway)
file(READ ${main_example_case_file} SEASTRIP_MAIN_EXAMPLE_CASE)
file(READ ${main_example_hull_file} SEASTRIP_MAIN_EXAMPLE_HULL)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${main_example_case_file} ${main_example_hull_file})
configure_file(embedded_examples.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cpp @ONLY)

add_executable(seastrip seastrip_main.cpp hydro2d_command.cpp motions2d_command.cpp simulate2d_command.cpp ship_commands.cpp
               ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cpp)
target_include_directories(seastrip PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seastrip PRIVATE seastrip::io seastrip::strip seastrip::timedomain seastrip::motions2d seastrip::bem2d CLI11::CLI11)
