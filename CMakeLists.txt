cmake_minimum_required(VERSION 3.25)
project(fleetplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The executable lands in <build>/bin/fleetplan whatever the build folder is called.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FLEETPLAN_WERROR "Treat warnings as errors" OFF)
option(FLEETPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLEETPLAN_BUILD_BENCH "Build the benchmark runners" ON)
include(cmake/Sanitizers.cmake)  # FLEETPLAN_SANITIZE
include(cmake/Fuzz.cmake)        # FLEETPLAN_FUZZ (clang)

# Every dependency comes from Debian's packages; nothing is downloaded.
find_package(Boost 1.74 REQUIRED COMPONENTS program_options serialization)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

add_library(fleetplan_warnings INTERFACE)
target_compile_options(fleetplan_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105651).
  target_compile_options(fleetplan_warnings INTERFACE -Wno-restrict)
endif()
if(FLEETPLAN_WERROR)
  target_compile_options(fleetplan_warnings INTERFACE -Werror)
endif()

add_subdirectory(planner)
add_subdirectory(dispatcher)

if(FLEETPLAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FLEETPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# cmake --install: libraries, headers and the executable, exported as find_package(fleetplan).
include(cmake/Install.cmake)
