// Live mode on a road map with robots that leave, fail and move: regressions of two internal
// errors ("location '' ... is not a waypoint of the road map") - a `position` report, and a
// robot leaving mid-trip, each left a robot between waypoints where the next distance threw.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dispatcher/live/fleet_reader.h"
#include "dispatcher/live/protocol.h"

namespace fleetplan::dispatcher {
namespace {

constexpr const char* kRoadMapFleet = R"(name: road
map:
  waypoints:
    - {name: dock, x: 0, y: 0}
    - {name: a, x: 4, y: 0}
    - {name: b, x: 4, y: 3}
  edges:
    - {from: dock, to: a}
    - {from: a, to: b}
robots:
  - {name: m1, capabilities: {move: 0.9}, position: dock, speed: 1}
  - {name: m2, capabilities: {move: 0.8}, position: a, speed: 1}
tasks:
  - {id: t0, release: 0, actions: [{name: go, capability: move, at: b, duration: 2}]}
)";

std::vector<nlohmann::json> replies(LiveSession& session, const std::string& line) {
  std::vector<nlohmann::json> out;
  for (const std::string& reply : session.handle_line(line))
    out.push_back(nlohmann::json::parse(reply));
  return out;
}

TEST(LiveFaults, PositionOnARoadMapIsAWaypoint) {
  LiveSession session(read_fleet(kRoadMapFleet, "road.yaml"), {});
  // m2 (at a, 3 from b) holds t0/go and travels; it reports being at a, then off the map.
  auto out = replies(session, R"({"event": "tick", "time": 0.5})");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1]["command"], "goto");
  EXPECT_EQ(out[1]["robot"], "m2");
  out = replies(session, R"({"event": "position", "time": 1, "robot": "m2", "position": "a"})");
  EXPECT_TRUE(out.empty()) << out.front().dump();
  out =
      replies(session, R"({"event": "position", "time": 1.5, "robot": "m2", "position": [4, 1]})");
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0]["command"], "error");
  EXPECT_EQ(out[0]["field"], "position");
  // A new task: bids measure from the reported waypoint, without an internal error.
  out = replies(
      session,
      R"({"event": "task", "time": 2, "task": {"id": "t1", "actions": [{"capability": "move", "at": "dock", "duration": 1}]}})");
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0]["command"], "assign");
  EXPECT_NE(session.summary().find("\"tasks_total\":2"), std::string::npos);
}

TEST(LiveFaults, RobotLeavingMidTripOnARoadMapHandsOver) {
  LiveSession session(read_fleet(kRoadMapFleet, "road.yaml"), {});
  auto out =
      replies(session, R"({"event": "robot_left", "time": 1, "robot": "m2", "reason": "battery"})");
  std::vector<std::string> commands;
  for (const auto& j : out)
    commands.push_back(j["command"].get<std::string>() + " " + j.value("robot", ""));
  // The file's task went to m2 at minute 0; m2 leaves mid-trip and m1 takes over.
  EXPECT_EQ(commands, (std::vector<std::string>{"assign m2", "goto m2", "cancel m2", "assign m1",
                                                "goto m1"}));
  out = replies(
      session,
      R"({"event": "robot_joined", "time": 2, "robot": {"name": "m2", "capabilities": {"move": 1}, "position": "b"}})");
  EXPECT_TRUE(out.empty() || out[0]["command"] != "error") << out[0].dump();
  out = replies(session, R"({"event": "arrived", "time": 8, "robot": "m1"})");
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0]["command"], "start");
}

// Found by fuzz_live_events (tests/reliability/data/live-invalid-utf8.jsonl): a line with a byte
// that is not UTF-8 got an error reply quoting it, and dumping that reply threw - the session
// died. Now the reply replaces the byte and the session goes on.
TEST(LiveFaults, ALineThatIsNotUtf8GetsAnErrorReply) {
  LiveSession session(
      read_fleet_file(std::string(FLEETPLAN_SOURCE_DIR) + "/problems/live/paper-exp1-fleet.yaml"),
      {});
  auto out = replies(session, "{\"event\": \"tick\", \"time\": 1, \"note\": \"\x92\"}");
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0]["command"], "error");
  EXPECT_NE(out[0]["message"].get<std::string>().find("not JSON"), std::string::npos);
  std::ifstream crash(std::string(FLEETPLAN_SOURCE_DIR) +
                      "/tests/reliability/data/live-invalid-utf8.jsonl");
  int lines = 0;
  for (std::string line; std::getline(crash, line); ++lines) {
    for (const std::string& reply : session.handle_line(line)) {
      EXPECT_TRUE(nlohmann::json::accept(reply)) << reply;
    }
  }
  EXPECT_EQ(lines, 14);
  EXPECT_NE(session.summary().find("\"command\":\"summary\""), std::string::npos);
}

}  // namespace
}  // namespace fleetplan::dispatcher
