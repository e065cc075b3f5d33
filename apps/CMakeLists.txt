# The built-in examples are compiled in from the example files themselves, so that the commands'
# defaults and examples/ cannot drift apart.
set(embedded_example_files
  MAIN_EXAMPLE_CASE examples/s175/simulate_irregular.toml
  MAIN_EXAMPLE_HULL examples/s175/s175.seaway
  TRIANGLE_EXAMPLE_CASE examples/triangle-cylinder/triangle.toml
  MIDSHIP_EXAMPLE_SECTION examples/sections/midship.csv)
while(embedded_example_files)
  list(POP_FRONT embedded_example_files variable file)
  file(READ ${PROJECT_SOURCE_DIR}/${file} SEASTRIP_${variable})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${file})
endwhile()
configure_file(embedded_examples.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cpp @ONLY)

add_executable(seastrip seastrip_main.cpp hydro2d_command.cpp motions2d_command.cpp simulate2d_command.cpp ship_commands.cpp sweep_command.cpp
               ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cpp)
target_include_directories(seastrip PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seastrip PRIVATE seastrip::io seastrip::scenario CLI11::CLI11)

install(TARGETS seastrip RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
