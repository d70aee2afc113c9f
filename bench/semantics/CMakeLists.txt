# bench_semantics: `fleetplan check` over whole benchmark folders (README.md beside this file).
add_executable(bench_semantics bench_semantics.cc)
target_link_libraries(bench_semantics PRIVATE fleetplan_check Boost::program_options nlohmann_json::nlohmann_json spdlog::spdlog
                      fleetplan_warnings)
target_include_directories(bench_semantics PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_semantics PRIVATE
  FLEETPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  FLEETPLAN_BINARY="$<TARGET_FILE:fleetplan>")
add_dependencies(bench_semantics fleetplan)
