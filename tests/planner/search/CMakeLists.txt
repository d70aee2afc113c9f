fleetplan_add_test(search_test
  SOURCES state_test.cc search_test.cc open_list_test.cc
  LIBS fleetplan_search)

# Golden plans on real files: needs the parser, grounder and validator.
if(TARGET fleetplan_pddl AND TARGET fleetplan_ground AND TARGET fleetplan_validate)
  fleetplan_add_test(search_golden_test
    SOURCES golden_plans_test.cc
    LIBS fleetplan_search fleetplan_ground fleetplan_pddl fleetplan_validate)
endif()
