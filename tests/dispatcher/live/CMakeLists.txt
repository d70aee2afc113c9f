# Live mode: the LiveDispatcher API and the JSON-lines protocol in process, and
# `fleetplan serve` end to end through a pipe.
fleetplan_add_test(live_test
  SOURCES live_dispatcher_test.cc protocol_test.cc live_world_test.cc line_batches_test.cc
  LIBS fleetplan_live)
fleetplan_add_test(serve_test
  SOURCES serve_test.cc
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(serve_test fleetplan)
# Durable state: the journal, restarts, and the crash test (the executable killed and restarted;
# the generator and the harness are bench/live's).
fleetplan_add_test(durable_test
  SOURCES durable_test.cc ${PROJECT_SOURCE_DIR}/bench/live/live_session.cc
          ${PROJECT_SOURCE_DIR}/bench/live/crash_harness.cc
          ${PROJECT_SOURCE_DIR}/bench/live/server_process.cc
  LIBS fleetplan_live nlohmann_json::nlohmann_json Threads::Threads)
add_dependencies(durable_test fleetplan)
# Compaction: sessions replayed with and without it (the generator is bench/live's).
fleetplan_add_test(compaction_test
  SOURCES compaction_test.cc ${PROJECT_SOURCE_DIR}/bench/live/live_session.cc
  LIBS fleetplan_live nlohmann_json::nlohmann_json)
