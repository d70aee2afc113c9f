# libFuzzer targets for the readers of user input (configure with -DFLEETPLAN_FUZZ=ON and clang;
# see cmake/Fuzz.cmake, and .ci/fuzz to build and run them). Nothing is built otherwise.
#   fuzz_pddl_domain     parse_domain + the domain's semantic pass
#   fuzz_pddl_problem    parse_problem + build_task against the bundled domain it names
#   fuzz_plan_reader     read_plan + validate_plan against a bundled task
#   fuzz_scenario_reader the scenario reader (dispatcher/io), when that library exists
#   fuzz_live_events     JSON lines into live mode's LiveSession (dispatcher/live)
# pddl.dict is the keyword dictionary for the PDDL targets (-dict=).
if(NOT FLEETPLAN_FUZZ)
  return()
endif()

add_library(fleetplan_fuzz_support STATIC fuzz_support.cc)
target_link_libraries(fleetplan_fuzz_support PUBLIC fleetplan_pddl PRIVATE fleetplan_warnings)
target_compile_definitions(fleetplan_fuzz_support PRIVATE
  FLEETPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

fleetplan_add_fuzzer(fuzz_pddl_domain SOURCES fuzz_pddl_domain.cc LIBS fleetplan_fuzz_support)
fleetplan_add_fuzzer(fuzz_pddl_problem SOURCES fuzz_pddl_problem.cc LIBS fleetplan_fuzz_support)
fleetplan_add_fuzzer(fuzz_plan_reader SOURCES fuzz_plan_reader.cc
  LIBS fleetplan_fuzz_support fleetplan_validate)

# Slot for the scenario / live-event reader (dispatcher/io, issue 6): the target exists once its
# library does. A live-event (JSON lines) fuzzer goes here too, beside fuzz_scenario_reader.
if(TARGET fleetplan_io)
  fleetplan_add_fuzzer(fuzz_scenario_reader SOURCES fuzz_scenario_reader.cc
    LIBS fleetplan_fuzz_support fleetplan_io)
endif()

if(TARGET fleetplan_live)
  fleetplan_add_fuzzer(fuzz_live_events SOURCES fuzz_live_events.cc
    LIBS fleetplan_fuzz_support fleetplan_live)
endif()

# The names .ci/fuzz builds and runs, in <build>/fuzz/targets.txt.
set(targets fuzz_pddl_domain fuzz_pddl_problem fuzz_plan_reader)
if(TARGET fuzz_scenario_reader)
  list(APPEND targets fuzz_scenario_reader)
endif()
if(TARGET fuzz_live_events)
  list(APPEND targets fuzz_live_events)
endif()
list(JOIN targets "\n" targets_text)
file(WRITE ${CMAKE_BINARY_DIR}/fuzz/targets.txt "${targets_text}\n")
