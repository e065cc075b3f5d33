find_package(benchmark REQUIRED)
add_executable(bench_bem2d bench_bem2d.cpp)
target_link_libraries(bench_bem2d PRIVATE seastrip::bem2d benchmark::benchmark)
