# FLEETPLAN_FUZZ: libFuzzer targets for the input readers (tests/fuzz/), clang only.
#
# Every target of the build gets the coverage instrumentation (-fsanitize=fuzzer-no-link) and
# ASan + UBSan, so that the fuzzers see inside the libraries they call; only the fuzz
# executables link libFuzzer's main. Include this file from the top-level CMakeLists.txt before
# the first add_subdirectory(), after Sanitizers.cmake.
include_guard(GLOBAL)
include(${CMAKE_CURRENT_LIST_DIR}/Sanitizers.cmake)

option(FLEETPLAN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

if(FLEETPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FLEETPLAN_FUZZ needs clang (libFuzzer); configure with "
                        "-DCMAKE_CXX_COMPILER=clang++, the compiler is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(NOT FLEETPLAN_SANITIZE)
    add_compile_options(${FLEETPLAN_SANITIZER_FLAGS} ${FLEETPLAN_SANITIZER_CODEGEN})
    add_link_options(-fsanitize=address,undefined)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  message(STATUS "fleetplan: fuzz build (libFuzzer, ASan, UBSan)")
endif()

# fleetplan_add_fuzzer(NAME SOURCES ... LIBS ...): one libFuzzer executable in <build>/fuzz/.
# It finds the bundled domains/problems through FLEETPLAN_SOURCE_DIR, like the tests.
function(fleetplan_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} fleetplan_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE FLEETPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()
