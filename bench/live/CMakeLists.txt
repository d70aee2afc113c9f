# bench_live: the crash test of `fleetplan serve --state` at benchmark size (docs/live.md,
# "Durable state"). The session generator and the harness are compiled into the tests too.
add_executable(bench_live bench_live.cc live_session.cc crash_harness.cc server_process.cc)
target_include_directories(bench_live PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_live PRIVATE FLEETPLAN_BINARY="$<TARGET_FILE:fleetplan>")
target_link_libraries(bench_live PRIVATE fleetplan_live Boost::program_options
                      nlohmann_json::nlohmann_json Threads::Threads fleetplan_warnings)
add_dependencies(bench_live fleetplan)
