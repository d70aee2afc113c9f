# Live mode: the LiveDispatcher API and the JSON-lines protocol in process, and
# `fleetplan serve` end to end through a pipe.
fleetplan_add_test(live_test
  SOURCES live_dispatcher_test.cc protocol_test.cc live_world_test.cc
  LIBS fleetplan_live)
fleetplan_add_test(serve_test
  SOURCES serve_test.cc
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(serve_test fleetplan)
