fleetplan_add_test(fleetplan_validate_tests
  SOURCES plan_reader_test.cc validator_test.cc validator_semantics_test.cc
  LIBS fleetplan_validate)

# With the real PDDL front end: the repository's small triples and the reference plans of
# ../shared/baselines (skipped when ../shared is absent).
fleetplan_add_test(fleetplan_validate_corpus_tests
  SOURCES plan_mutations.cc corpus_check.cc local_plans_test.cc baseline_plans_test.cc
  LIBS fleetplan_validate fleetplan_pddl spdlog::spdlog)
