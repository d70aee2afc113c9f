# Regression tests for crashes and hangs the fuzzers found (tests/fuzz, .ci/fuzz): each test
# feeds the input that failed, inline or from inputs/, and asserts the typed error it now gets.
fleetplan_add_test(planner_regressions_test
  SOURCES pddl_regressions_test.cc plan_regressions_test.cc
  LIBS fleetplan_pddl fleetplan_validate)
