# A program that uses an installed seastrip the way a downstream project would:
#   cmake -S tests/install -B build/consumer -DCMAKE_PREFIX_PATH=<install prefix>
# (tests/install/run.sh does this, and builds the same program with pkg-config).
cmake_minimum_required(VERSION 3.25)
project(seastrip_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(seastrip 0.2 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE seastrip::seastrip)
