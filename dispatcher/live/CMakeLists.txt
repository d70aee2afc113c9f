# dispatcher/live: live dispatch - the simulator's core with the robots in the loop (the
# embedding API, live_dispatcher.h) and the JSON-lines protocol of `fleetplan serve`.
add_library(fleetplan_live
  durable_session.cc
  fleet_reader.cc
  journal.cc
  line_batches.cc
  live_dispatcher.cc
  protocol.cc
  session_snapshot.cc
)
target_link_libraries(fleetplan_live
  PUBLIC fleetplan_sim fleetplan_io fleetplan_pipeline fleetplan_model
         nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog Boost::headers
  PRIVATE fleetplan_warnings)
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_live)
