# C++ examples of the scenario API, one per command (docs/user-guide.md, "Using the library").
# tests/examples/compare.sh runs each against the command on the matching example case.
foreach(example hydro2d motions2d simulate2d hydrostatics rao sea simulate)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE seastrip::seastrip)
endforeach()
