# A project that uses an installed fleetplan, as a user's would (.ci/consumer builds and runs
# it against a fresh `cmake --install`). Not part of the fleetplan build: tests/CMakeLists.txt
# does not add this folder.
cmake_minimum_required(VERSION 3.25)
project(fleetplan_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fleetplan 0.1 REQUIRED)

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE fleetplan::planner fleetplan::dispatcher)
target_compile_definitions(consumer PRIVATE CONSUMER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
