fleetplan_add_test(dispatcher_model_test
  SOURCES road_map_test.cc action_graph_test.cc robot_test.cc
  LIBS fleetplan_model)
