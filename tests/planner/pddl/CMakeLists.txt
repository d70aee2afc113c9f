fleetplan_add_test(planner_pddl_test
  SOURCES
    benchmarks_test.cc
    grammar_domain_test.cc
    grammar_formula_test.cc
    grammar_problem_test.cc
    build_task_test.cc
    signature_test.cc
    semantic_errors_test.cc
    warnings_test.cc
  LIBS fleetplan_pddl)
