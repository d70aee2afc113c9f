# bench_ground: parse + ground the suite, compare operator counts and times with Fast Downward.
if(TARGET fleetplan_pddl AND TARGET fleetplan_ground)
  add_executable(bench_ground bench_ground.cc)
  target_link_libraries(bench_ground PRIVATE fleetplan::planner Boost::program_options
                        spdlog::spdlog nlohmann_json::nlohmann_json fleetplan_warnings)
  target_compile_definitions(bench_ground PRIVATE
    FLEETPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    FLEETPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
