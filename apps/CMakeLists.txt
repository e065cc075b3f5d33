add_executable(seastrip seastrip_main.cpp hydro2d_command.cpp motions2d_command.cpp simulate2d_command.cpp ship_commands.cpp)
target_link_libraries(seastrip PRIVATE seastrip::io seastrip::strip seastrip::timedomain seastrip::motions2d seastrip::bem2d CLI11::CLI11)
