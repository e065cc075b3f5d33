add_executable(seastrip seastrip_main.cpp hydro2d_command.cpp)
target_link_libraries(seastrip PRIVATE seastrip::io seastrip::bem2d CLI11::CLI11)
