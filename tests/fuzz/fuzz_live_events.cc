// Fuzzes live mode (docs/live.md): JSON lines -> LiveSession::handle_line -> the LiveDispatcher
// and the engine it shares with the simulator; then the summary (the run's outcomes and
// metrics). handle_line answers a bad line with an error reply and never throws: any exception
// escaping, a crash, a hang, a leak or undefined behaviour is a finding.
//
// The fleet: problems/live/paper-exp1-fleet.yaml; an input whose first line is "#map" runs
// against a small road-map scenario instead (robots stopping mid-trip on a road map, places
// that must be waypoints). Seeds: problems/live/*.jsonl and tests/fuzz/live_seeds/*.jsonl.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "dispatcher/live/fleet_reader.h"
#include "dispatcher/live/protocol.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

constexpr const char* kRoadMapFleet = R"(name: fuzz-road-map
map:
  waypoints:
    - {name: dock, x: 0, y: 0}
    - {name: a, x: 4, y: 0}
    - {name: b, x: 4, y: 3}
    - {name: island, x: 9, y: 9}
  edges:
    - {from: dock, to: a}
    - {from: a, to: b}
locations:
  shelf: b
robots:
  - {name: m1, capabilities: {move: 0.9, pick: 0.5}, position: dock, speed: 2}
  - {name: m2, capabilities: {move: 0.8}, position: a, speed: 1}
  - {name: arm, capabilities: {pick: 1}, position: b, speed: 0, reach: 0.5}
tasks:
  - {id: t0, release: 1, actions: [{name: go, capability: move, at: b, duration: 2}]}
)";

// "#map" first: the road map; "#world": the hospital's planning scenario (its world, goal tasks,
// observe, world, failed with observed facts); else the paper's experiment 1.
const fleetplan::dispatcher::Fleet& fleet(std::string_view text) {
  static const fleetplan::dispatcher::Fleet exp1 = fleetplan::dispatcher::read_fleet_file(
      std::string(FLEETPLAN_SOURCE_DIR) + "/problems/live/paper-exp1-fleet.yaml");
  static const fleetplan::dispatcher::Fleet road =
      fleetplan::dispatcher::read_fleet(kRoadMapFleet, "fuzz-road-map.yaml");
  static const fleetplan::dispatcher::Fleet world = fleetplan::dispatcher::read_fleet_file(
      std::string(FLEETPLAN_SOURCE_DIR) + "/problems/e2e/hospital-world.yaml");
  if (text.substr(0, 4) == "#map") return road;
  if (text.substr(0, 6) == "#world") return world;
  return exp1;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fleetplan::fuzz::as_text(data, size);
  fleetplan::dispatcher::LiveSession session(fleet(text), {});
  std::size_t begin = 0;
  while (begin <= text.size() && !session.ended()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    (void)session.handle_line(text.substr(begin, end - begin));
    begin = end + 1;
  }
  (void)session.summary();
  return 0;
}
