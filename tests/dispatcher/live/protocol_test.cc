// The JSON-lines protocol in process: commands as JSON, error replies that name the field, and
// a session that carries on after a bad line.
#include "dispatcher/live/protocol.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace fleetplan::dispatcher {
namespace {

const char* kFleet = R"(
locations:
  dock: [0, 0]
  shelf: [3, 4]
robots:
  - {name: tb, capabilities: {move: 1}, position: dock, speed: 5}
)";

nlohmann::json single(const std::vector<std::string>& out) {
  EXPECT_EQ(out.size(), 1u);
  return out.empty() ? nlohmann::json() : nlohmann::json::parse(out.front());
}

class ProtocolTest : public ::testing::Test {
 protected:
  LiveSession session{read_fleet(kFleet, "fleet.yaml"), LiveOptions{}};
};

TEST_F(ProtocolTest, ATaskWithNamedPlacesIsAssignedAndDriven) {
  const auto out = session.handle_line(
      R"({"event":"task","time":2,"task":{"id":"t","actions":[{"capability":"move","at":"shelf","duration":1}]}})");
  ASSERT_EQ(out.size(), 2u);
  const auto assign = nlohmann::json::parse(out[0]);
  EXPECT_EQ(assign["command"], "assign");
  EXPECT_EQ(assign["robot"], "tb");
  EXPECT_EQ(assign["place"], "shelf");
  EXPECT_EQ(assign["at"], nlohmann::json::array({3.0, 4.0}));
  EXPECT_DOUBLE_EQ(assign["time"].get<double>(), 2.0);
  EXPECT_EQ(nlohmann::json::parse(out[1])["command"], "goto");
  EXPECT_EQ(single(session.handle_line(R"({"event":"arrived","time":3,"robot":"tb"})"))["command"],
            "start");
  EXPECT_EQ(single(session.handle_line(R"({"event":"finished","time":4,"robot":"tb"})"))["command"],
            "task_done");
  const auto summary = nlohmann::json::parse(session.summary());
  EXPECT_EQ(summary["tasks_done"], 1);
}

// A position of the plain shape is applied from the parsed line (the common case, fast); every
// other shape the general way - the same checks either way, in the same order.
TEST_F(ProtocolTest, PositionsOfEveryShapeAreReadAlike) {
  EXPECT_TRUE(session.handle_line(R"({"event":"position","time":1,"robot":"tb","position":[3,4]})")
                  .empty());
  EXPECT_TRUE(
      session.handle_line(R"({"event":"position","robot":"tb","position":[3,"4"]})").empty());
  EXPECT_TRUE(
      session.handle_line(R"({"event":"position","robot":"tb","position":"shelf"})").empty());
  EXPECT_DOUBLE_EQ(session.dispatcher().now(), 1.0);
  struct Case {
    const char* line;
    const char* field;
  };
  const Case cases[] = {
      {R"({"event":"position","time":2,"robot":"ghost","position":[1,1]})", "robot"},
      {R"({"event":"position","time":0.5,"robot":"tb","position":[1,1]})", "time"},
      {R"({"event":"position","time":"3","robot":"tb","position":[1,1],"speed":2})", "speed"},
      {R"({"event":"position","robot":"tb","position":[1,2,3]})", "position"},
      {R"({"event":"position","robot":"tb","position":[2e12,1]})", "position[0]"},
      {R"({"event":"position","robot":"tb"})", "position"},
  };
  for (const Case& c : cases) {
    const auto reply = single(session.handle_line(c.line));
    EXPECT_EQ(reply["command"], "error") << c.line;
    EXPECT_EQ(reply["field"], c.field) << c.line << " -> " << reply.dump();
  }
  // An unknown robot's position fails after the clock moved on (as every event: time first).
  EXPECT_DOUBLE_EQ(session.dispatcher().now(), 2.0);
  // The position counts: a task's trip is measured from it (3, 4 away from the dock: shelf).
  const auto out = session.handle_line(
      R"({"event":"task","time":2,"task":{"id":"t","actions":[{"capability":"move","at":"shelf","duration":1}]}})");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(nlohmann::json::parse(out[1])["command"], "start");  // already there: no goto
}

TEST_F(ProtocolTest, BadLinesGetAnErrorNamingTheFieldAndTheSessionGoesOn) {
  struct Case {
    const char* line;
    const char* field;
  };
  const Case cases[] = {
      {R"({"event":"tick"})", "time"},
      {R"({"event":"tick","time":"soon"})", "time"},
      {R"({"time":1})", "event"},
      {R"({"event":"teleport"})", "event"},
      {R"({"event":"arrived","robot":"r2d2"})", "robot"},
      {R"({"event":"finished","robot":"tb"})", "robot"},
      {R"({"event":"task","task":{"id":"x","actions":[{"capability":"move","duration":1}]}})",
       "task.actions[0].at"},
      {R"({"event":"task","task":{"id":"x","actions":[{"capability":"move","at":"moon","duration":1}]}})",
       "task.actions[0].at"},
      {R"({"event":"robot_joined","robot":{"name":"r","capabilities":{"move":2},"position":[0,0]}})",
       "robot.capabilities.move"},
      {R"({"event":"position","robot":"tb","position":[1]})", "position"},
      {R"({"event":"tick","time":1,"colour":"red"})", "colour"},
      {R"({"event": "tick", "time": 1)", ""},
      {R"([1, 2])", ""},
  };
  for (const Case& c : cases) {
    const auto reply = single(session.handle_line(c.line));
    EXPECT_EQ(reply["command"], "error") << c.line;
    EXPECT_EQ(reply["field"], c.field) << c.line << " -> " << reply.dump();
    EXPECT_FALSE(reply["message"].get<std::string>().empty());
  }
  EXPECT_TRUE(session.handle_line("").empty());
  EXPECT_TRUE(session.handle_line("# a comment").empty());
  // Still serving.
  const auto out = session.handle_line(
      R"({"event":"task","task":{"id":"t","actions":[{"capability":"move","at":[1,1],"duration":1}]}})");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(nlohmann::json::parse(out[0])["command"], "assign");
}

// A line is parsed once, as JSON; its fields are still read with the scenario reader's checks,
// its numbers with the text they had, and an error still says where in the line it is.
TEST_F(ProtocolTest, ALineIsReadFromItsOneJsonParse) {
  auto e = single(session.handle_line(R"({"event":"tick","time":"soon"})"));
  EXPECT_EQ(e["field"], "time");
  EXPECT_EQ(e["column"], 24);  // where "soon" starts
  e = single(session.handle_line(
      R"({"event":"task","time":1,"task":{"id":"a","actions":[{"capability":"move","at":"shelf"}]}})"));
  EXPECT_EQ(e["field"], "task.actions[0].duration");
  EXPECT_EQ(e["message"], "missing field 'duration'");
  EXPECT_EQ(e["column"], 54);  // the action it is missing from
  e = single(session.handle_line(R"({"event":"tick","time":1,"time":2})"));
  EXPECT_EQ(e["field"], "time");
  EXPECT_EQ(e["message"], "duplicate field");
  const auto out = session.handle_line(
      R"({"event":"task","time":2,"task":{"id":7.0,"actions":[{"capability":"move","at":"shelf","duration":1e1}]}})");
  ASSERT_FALSE(out.empty());
  const auto assign = nlohmann::json::parse(out[0]);
  EXPECT_EQ(assign["task"], "7.0");  // an id given as a number is its text
  EXPECT_EQ(assign["duration"], 10.0);
}

TEST_F(ProtocolTest, TheClockNeverGoesBack) {
  session.handle_line(R"({"event":"tick","time":5})");
  const auto reply = single(session.handle_line(R"({"event":"tick","time":4})"));
  EXPECT_EQ(reply["field"], "time");
  EXPECT_DOUBLE_EQ(reply["time"].get<double>(), 5.0);
}

TEST_F(ProtocolTest, EndStopsTheSession) {
  EXPECT_TRUE(session.handle_line(R"({"event":"end"})").empty());
  EXPECT_TRUE(session.ended());
}

// A batch is answered line by line, and what follows an `end` in it is not read.
TEST_F(ProtocolTest, ABatchIsAnsweredInOrderUpToItsEnd) {
  const auto out = session.handle_lines({R"({"event":"tick","time":"soon"})",
                                         R"({"event":"tick","time":"later"})", R"({"event":"end"})",
                                         R"({"event":"tick","time":"never read"})"});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NE(out[0].find("'soon'"), std::string::npos) << out[0];
  EXPECT_NE(out[1].find("'later'"), std::string::npos) << out[1];
  EXPECT_TRUE(session.ended());
}

// serve writes each line's replies as soon as the line is answered: the sink hears of every line
// that has replies, in order, before the next line is read.
TEST_F(ProtocolTest, EachLinesRepliesGoToTheSinkBeforeTheNextLineIsRead) {
  std::vector<std::vector<std::string>> calls;
  session.handle_lines({R"({"event":"tick","time":"soon"})", "# a comment: no reply",
                        R"({"event":"tick","time":"later"})"},
                       [&](const std::vector<std::string>& replies) { calls.push_back(replies); });
  ASSERT_EQ(calls.size(), 2u);
  ASSERT_EQ(calls[0].size(), 1u);
  EXPECT_NE(calls[0][0].find("'soon'"), std::string::npos) << calls[0][0];
  ASSERT_EQ(calls[1].size(), 1u);
  EXPECT_NE(calls[1][0].find("'later'"), std::string::npos) << calls[1][0];
}

// No line ends the session (docs/live.md, "Limits"): numbers out of range or beyond 1e12, lines
// nested too deep or too long, invalid UTF-8 - each gets one error reply and changes nothing.
TEST_F(ProtocolTest, LinesPastTheLimitsGetAnErrorAndTheSessionGoesOn) {
  const std::string deep = std::string(40, '[') + std::string(40, ']');
  const std::string nested = R"({"event":"tick","x":)" + deep + "}";
  const std::string long_line =
      R"({"event":"tick","pad":")" + std::string(LiveSession::kMaxLineBytes, 'x') + "\"}";
  struct Case {
    std::string line;
    const char* field;
    const char* says;
  };
  const Case cases[] = {
      {R"({"event":"task","task":{"id":"b","actions":[{"capability":"move","at":[0,0],"duration":1e400}]}})",
       "", "number overflow"},
      {R"({"event":"tick","time":-1e400})", "", "number overflow"},
      {R"({"event":"tick","time":)" + std::string(400, '9') + "}", "", "number overflow"},
      {R"({"event":"task","task":{"id":"c","actions":[{"capability":"move","at":[1e308,0],"duration":1}]}})",
       "task.actions[0].at[0]", "at most 1e+12"},
      {R"({"event":"tick","time":1e13})", "time", "at most 1e+12"},
      {R"({"event":"position","robot":"tb","position":[-5e12,0]})", "position[0]", "at most"},
      {nested, "", "nested deeper than 32"},
      {long_line, "", "longer than"},
      {"{\"event\":\"tick\",\"time\":\"\xff\xfe\"}", "", "UTF-8"},
      {R"({"event":"task","task":{"id":7,"actions":{"capability":[]}}})", "task.actions", ""},
  };
  for (const Case& c : cases) {
    const auto reply = single(session.handle_line(c.line));
    EXPECT_EQ(reply["command"], "error") << c.line.substr(0, 200);
    EXPECT_EQ(reply["field"], c.field) << reply.dump();
    EXPECT_NE(reply["message"].get<std::string>().find(c.says), std::string::npos) << reply.dump();
  }
  EXPECT_TRUE(session.dispatcher().scenario().tasks.empty());
  EXPECT_DOUBLE_EQ(session.dispatcher().now(), 0);
  // ... and the session goes on.
  const auto out = session.handle_line(
      R"({"event":"task","time":1,"task":{"id":"t","actions":[{"capability":"move","at":"shelf","duration":1}]}})");
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(nlohmann::json::parse(out[0])["command"], "assign");
}

}  // namespace
}  // namespace fleetplan::dispatcher

namespace fleetplan::dispatcher {
namespace {

// A planning scenario as the fleet: its PDDL tasks are planned before the session starts and
// released on the clock; a live task may then be a PDDL problem (planned on arrival).
TEST(ProtocolPddlTest, TasksGivenAsPddlProblemsArePlannedAndDispatched) {
  const std::string file = std::string(FLEETPLAN_SOURCE_DIR) + "/problems/e2e/paper-exp1-pddl.yaml";
  LiveSession session(read_fleet_file(file), LiveOptions{});
  int assigns = 0;
  for (const std::string& line : session.handle_line(R"({"event":"tick","time":0})")) {
    if (nlohmann::json::parse(line)["command"] == "assign") ++assigns;
  }
  EXPECT_GE(assigns, 2);  // task 1: a TurtleBot (its binding group) and UR5 #1
  const auto out = session.handle_line(
      R"({"event":"task","task":{"id":"3","priority":"emergency","problem":"paper-exp1/task2-errand.pddl"}})");
  ASSERT_FALSE(out.empty());
  const auto assign = nlohmann::json::parse(out.front());
  EXPECT_EQ(assign["command"], "assign") << assign.dump();
  EXPECT_EQ(assign["task"], "3");
  EXPECT_EQ(assign["emergency"], true);
  const auto missing = single(session.handle_line(
      R"({"event":"task","task":{"id":"4","problem":"paper-exp1/no-such-task.pddl"}})"));
  EXPECT_EQ(missing["command"], "error");
  EXPECT_EQ(missing["field"], "task.problem");
}

}  // namespace
}  // namespace fleetplan::dispatcher
