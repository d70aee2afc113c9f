# FLEETPLAN_SANITIZE: build every target with AddressSanitizer and UndefinedBehaviorSanitizer
# (gcc or clang). A finding stops the program (-fno-sanitize-recover=all) so that ctest reports
# it as a failed test instead of a line in a log nobody reads. LeakSanitizer comes with ASan.
#
# Include this file from the top-level CMakeLists.txt before the first add_subdirectory(): the
# flags are directory-wide and only reach targets defined after them.
include_guard(GLOBAL)

option(FLEETPLAN_SANITIZE "Build with -fsanitize=address,undefined (for CI, slow)" OFF)

# Flags shared with Fuzz.cmake, which instruments the fuzz build the same way.
set(FLEETPLAN_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
# -O1 -g1 after the build type's flags: instrumented code at -O2 -g compiles 2.5x slower (gcc,
# tests/dispatcher/report/json_report_test.cc: 51 s CPU at -O2 -g, 21 s at -O1 -g1, 14 s
# uninstrumented at -O2 -g), and line tables are all a sanitizer's stack trace needs.
set(FLEETPLAN_SANITIZER_CODEGEN -O1 -g1)

if(FLEETPLAN_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "FLEETPLAN_SANITIZE needs gcc or clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(${FLEETPLAN_SANITIZER_FLAGS} ${FLEETPLAN_SANITIZER_CODEGEN})
  add_link_options(-fsanitize=address,undefined)
  message(STATUS "fleetplan: building with ${FLEETPLAN_SANITIZER_FLAGS}")
endif()
