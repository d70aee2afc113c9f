// Live mode keeps the world (docs/world.md, docs/live.md): a planning scenario's goal tasks and
// live goal tasks are planned at their release from the world as it is; `observe` sets and
// clears facts; `world` answers with them; a `failed` action's task is planned again from the
// world (with what the robot observed), and a task that can no longer be done gets task_failed.
// A small bridge in the test answers the server as robots would: goto -> arrived, start ->
// finished, one minute of travel and the listed duration later.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <queue>
#include <string>
#include <vector>

#include "dispatcher/live/protocol.h"

namespace fleetplan::dispatcher {
namespace {

using Json = nlohmann::json;

// The hospital (domains/hospital) with an arm in every room.
const char* kHospital = R"yaml(
name: live-hospital
pddl:
  domain: ../../domains/hospital/domain.pddl
  planner: {search: lama-first, time_limit: 30}
  actions:
    drive: {capability: move, location: "?to", duration: 0.25}
    load: {capability: pick, duration: 1}
    unload: {capability: move, duration: 1}
  objects: "pharmacy ward-a ward-b parked - location tray gauze - item"
  init: "(item-at tray pharmacy) (item-at gauze pharmacy)"
  placeholder_init:
    mobile: "(robot-at {name} parked)"
locations:
  pharmacy: [0, 0]
  ward-a: [10, 0]
  ward-b: [10, 8]
robots:
  - {name: arm-pharmacy, type: arm, capabilities: {pick: 0.9}, position: [0, 0], speed: 0, reach: 0.5}
  - {name: arm-a, type: arm, capabilities: {pick: 0.9}, position: [10, 0], speed: 0, reach: 0.5}
  - {name: arm-b, type: arm, capabilities: {pick: 0.9}, position: [10, 8], speed: 0, reach: 0.5}
  - {name: cart1, type: mobile, capabilities: {move: 0.9}, position: [0, 4], speed: 1}
tasks: []
)yaml";

Fleet hospital() {
  return read_fleet(kHospital,
                    std::string(FLEETPLAN_SOURCE_DIR) + "/problems/e2e/live-hospital.yaml");
}

class Bridge {
 public:
  // Instead of `finished` for a start: another event line (a failure), or nullopt.
  using OnStart = std::function<std::optional<Json>(const Json& start)>;

  explicit Bridge(LiveSession& session) : session_(session) {}

  std::vector<Json> send(Json event) {
    if (!event.contains("time")) event["time"] = now_;
    now_ = std::max(now_, event["time"].get<double>());
    std::vector<Json> replies;
    for (const std::string& line : session_.handle_line(event.dump())) {
      replies.push_back(Json::parse(line));
    }
    for (const Json& c : replies) answer(c);
    log.insert(log.end(), replies.begin(), replies.end());
    return replies;
  }

  // Answers the pending reports in time order until none is left or the clock passes `until`.
  void run(double until = std::numeric_limits<double>::infinity()) {
    while (!pending_.empty() && pending_.top().time <= until) {
      Pending p = pending_.top();
      pending_.pop();
      if (dropped(p)) continue;
      p.event["time"] = p.time;
      send(p.event);
    }
  }

  std::vector<Json> commands(const std::string& kind) const {
    std::vector<Json> out;
    for (const Json& c : log) {
      if (c["command"] == kind) out.push_back(c);
    }
    return out;
  }

  OnStart on_start;
  std::vector<Json> log;  // every reply, in order

 private:
  struct Pending {
    double time;
    long seq;
    Json event;
    std::string task, action;
    bool operator>(const Pending& o) const { return time != o.time ? time > o.time : seq > o.seq; }
  };

  void answer(const Json& c) {
    const std::string kind = c["command"];
    const double t = c["time"];
    if (kind == "goto") {
      push(t + 1, {{"event", "arrived"}, {"robot", c["robot"]}}, c);
    } else if (kind == "start") {
      std::optional<Json> instead = on_start ? on_start(c) : std::nullopt;
      push(t + c["duration"].get<double>(),
           instead ? *instead
                   : Json{{"event", "finished"}, {"robot", c["robot"]}, {"task", c["task"]},
                          {"action", c["action"]}},
           c);
    } else if (kind == "cancel") {
      cancelled_.push_back({c["robot"], c["task"], c["action"]});
    }
  }
  void push(double time, Json event, const Json& c) {
    pending_.push({time, seq_++, std::move(event), c["task"], c["action"]});
    std::erase_if(cancelled_, [&](const auto& x) {
      return x[0] == c["robot"] && x[1] == c["task"] && x[2] == c["action"];
    });
  }
  // A report for an action the server took back since.
  bool dropped(const Pending& p) const {
    for (const auto& x : cancelled_) {
      if (x[0] == p.event["robot"] && x[1] == p.task && x[2] == p.action) return true;
    }
    return false;
  }

  LiveSession& session_;
  double now_ = 0;
  long seq_ = 0;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> pending_;
  std::vector<std::vector<std::string>> cancelled_;
};

std::vector<std::string> facts(Bridge& bridge) {
  const std::vector<Json> out = bridge.send({{"event", "world"}});
  EXPECT_EQ(out.size(), 1u);
  if (out.empty() || out[0]["command"] != "world") return {};
  return out[0]["facts"].get<std::vector<std::string>>();
}

bool has(const std::vector<std::string>& facts, const std::string& fact) {
  return std::find(facts.begin(), facts.end(), fact) != facts.end();
}

// Where the named task's load was assigned ("pharmacy", ...).
std::vector<std::string> loads_at(const Bridge& bridge, const std::string& task) {
  std::vector<std::string> out;
  for (const Json& c : bridge.commands("assign")) {
    if (c["task"] == task && c["capability"] == "pick") out.push_back(c["place"]);
  }
  return out;
}

TEST(LiveWorldTest, TheScenarioFilesLaterTaskIsPlannedFromTheWorldTheEarlierOneLeft) {
  // problems/e2e/hospital-world.yaml: tray-b (released at 3) wants the tray that tray-a takes
  // to ward A - its load is in ward A, after tray-a's unload there.
  LiveSession session(read_fleet_file(std::string(FLEETPLAN_SOURCE_DIR) +
                                      "/problems/e2e/hospital-world.yaml"),
                      LiveOptions{});
  Bridge bridge(session);
  bridge.send({{"event", "tick"}, {"time", 0}});
  bridge.run();
  bridge.send({{"event", "tick"}, {"time", 40}});
  bridge.run();
  EXPECT_EQ(loads_at(bridge, "tray-b"), std::vector<std::string>{"ward-a"});
  EXPECT_EQ(bridge.commands("task_done").size(), 3u);
  const auto world = facts(bridge);
  EXPECT_TRUE(has(world, "(item-at tray ward-b)"));
  EXPECT_TRUE(has(world, "(item-at gauze ward-b)"));
  EXPECT_FALSE(has(world, "(item-at tray pharmacy)"));
  EXPECT_TRUE(bridge.commands("error").empty()) << bridge.commands("error").front().dump();
}

TEST(LiveWorldTest, ALiveGoalIsPlannedFromTheStepsDoneAndInFlight) {
  LiveSession session(hospital(), LiveOptions{});
  Bridge bridge(session);
  bridge.send({{"event", "task"},
               {"time", 0},
               {"task", {{"id", "one"}, {"goal", "(delivered tray ward-a)"}}}});
  bridge.run(2);  // under way: the tray is on its way to ward A
  bridge.send({{"event", "task"}, {"task", {{"id", "two"}, {"goal", "(delivered tray ward-b)"}}}});
  bridge.run();
  EXPECT_EQ(loads_at(bridge, "one"), std::vector<std::string>{"pharmacy"});
  EXPECT_EQ(loads_at(bridge, "two"), std::vector<std::string>{"ward-a"});
  EXPECT_EQ(bridge.commands("task_done").size(), 2u);
  EXPECT_TRUE(has(facts(bridge), "(item-at tray ward-b)"));
}

TEST(LiveWorldTest, ObservedFactsChangeTheWorldLaterTasksArePlannedFrom) {
  LiveSession session(hospital(), LiveOptions{});
  Bridge bridge(session);
  EXPECT_TRUE(has(facts(bridge), "(item-at tray pharmacy)"));
  // Someone carried the tray to ward B by hand.
  EXPECT_TRUE(bridge
                  .send({{"event", "observe"},
                         {"time", 1},
                         {"clear", {"(item-at tray pharmacy)"}},
                         {"set", {"(item-at tray ward-b)"}}})
                  .empty());
  const auto world = facts(bridge);
  EXPECT_FALSE(has(world, "(item-at tray pharmacy)"));
  EXPECT_TRUE(has(world, "(item-at tray ward-b)"));
  bridge.send({{"event", "task"}, {"task", {{"id", "t"}, {"goal", "(delivered tray ward-a)"}}}});
  bridge.run();
  EXPECT_EQ(loads_at(bridge, "t"), std::vector<std::string>{"ward-b"});
  EXPECT_EQ(bridge.commands("task_done").size(), 1u);
}

TEST(LiveWorldTest, AFailedActionsTaskIsPlannedAgainFromWhatTheRobotObserved) {
  LiveSession session(hospital(), LiveOptions{});
  Bridge bridge(session);
  // The first load fails: the arm reports that the tray is not in the pharmacy but in ward A.
  bool failed = false;
  bridge.on_start = [&](const Json& start) -> std::optional<Json> {
    if (failed || start["capability"] != "pick") return std::nullopt;
    failed = true;
    return Json{{"event", "failed"},
                {"robot", start["robot"]},
                {"reason", "no tray on the shelf"},
                {"observed",
                 {{"clear", {"(item-at tray pharmacy)"}}, {"set", {"(item-at tray ward-a)"}}}}};
  };
  bridge.send({{"event", "task"},
               {"time", 0},
               {"task", {{"id", "t"}, {"goal", "(delivered tray ward-b)"}}}});
  bridge.run();
  ASSERT_TRUE(failed);
  const auto replanned = bridge.commands("replanned");
  ASSERT_EQ(replanned.size(), 1u);
  EXPECT_NE(replanned[0]["reason"].get<std::string>().find("no tray on the shelf"),
            std::string::npos)
      << replanned[0].dump();
  // The new plan loads in ward A; its actions ("load@2") are dispatched with their places.
  EXPECT_EQ(loads_at(bridge, "t"), (std::vector<std::string>{"pharmacy", "ward-a"}));
  bool second_plan = false;
  for (const Json& c : bridge.commands("start")) {
    if (c["action"] == "load@2") second_plan = c["place"] == "ward-a";
  }
  EXPECT_TRUE(second_plan);
  EXPECT_EQ(bridge.commands("task_done").size(), 1u);
  EXPECT_TRUE(bridge.commands("error").empty()) << bridge.commands("error").front().dump();
  const std::string summary = session.summary();
  const Json s = Json::parse(summary);
  EXPECT_EQ(s["action_failures"], 1);
  EXPECT_EQ(s["replans"], 1);
  // The session's steps replayed on the world with the arm's observation: all possible.
  EXPECT_TRUE(s["execution_check"]["violations"].empty()) << s["execution_check"].dump();
  EXPECT_GE(s["execution_check"]["steps"], 5);
  EXPECT_EQ(s["execution_check"]["goals"], 1);
}

TEST(LiveWorldTest, ATaskThatCanNoLongerBeDoneGetsTaskFailedAndTheSessionGoesOn) {
  LiveSession session(hospital(), LiveOptions{});
  Bridge bridge(session);
  // The tray is gone: its task has no plan, at its release and after a failure.
  bridge.send({{"event", "observe"}, {"time", 0}, {"clear", {"(item-at tray pharmacy)"}}});
  const auto out = bridge.send(
      {{"event", "task"}, {"task", {{"id", "lost"}, {"goal", "(delivered tray ward-a)"}}}});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0]["command"], "task_failed");
  EXPECT_EQ(out[0]["task"], "lost");
  EXPECT_NE(out[0]["reason"].get<std::string>().find("unsolvable"), std::string::npos)
      << out[0].dump();
  // The gauze's load fails and the arm sees no gauze left: no plan any more.
  bridge.on_start = [&](const Json& start) -> std::optional<Json> {
    if (start["capability"] != "pick") return std::nullopt;
    return Json{{"event", "failed"},
                {"robot", start["robot"]},
                {"observed", {{"clear", {"(item-at gauze pharmacy)"}}}}};
  };
  bridge.send({{"event", "task"}, {"task", {{"id", "g"}, {"goal", "(delivered gauze ward-a)"}}}});
  bridge.run();
  const auto failed = bridge.commands("task_failed");
  ASSERT_EQ(failed.size(), 2u);
  EXPECT_EQ(failed[1]["task"], "g");
  EXPECT_TRUE(bridge.commands("task_done").empty());
  // The session goes on: a task that can be done is.
  bridge.on_start = {};
  bridge.send({{"event", "observe"}, {"set", {"(item-at gauze ward-b)"}}});
  bridge.send({{"event", "task"}, {"task", {{"id", "g2"}, {"goal", "(delivered gauze ward-a)"}}}});
  bridge.run();
  ASSERT_EQ(bridge.commands("task_done").size(), 1u);
  EXPECT_EQ(bridge.commands("task_done")[0]["task"], "g2");
}

// A goal that does not parse (an undefined predicate) gets task_failed at its release, and the
// summary's execution check passes it over: no plan was made for it (a fuzz finding: the check
// parsed the goal again and the exception ended the session).
TEST(LiveWorldTest, AGoalThatDoesNotParseFailsItsTaskAndTheSummaryStillComes) {
  LiveSession session(hospital(), LiveOptions{});
  Bridge bridge(session);
  const auto out = bridge.send({{"event", "task"},
                                {"time", 0},
                                {"task", {{"id", "x"}, {"goal", "(delivdtere ray pharmacy)"}}}});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0]["command"], "task_failed");
  EXPECT_NE(out[0]["reason"].get<std::string>().find("undefined predicate"), std::string::npos)
      << out[0].dump();
  bridge.run();
  const Json summary = Json::parse(session.summary());
  EXPECT_EQ(summary["command"], "summary");
  EXPECT_TRUE(summary["execution_check"]["violations"].empty()) << summary.dump();
}

// The check replays the observations where they came: without them the steps of a task planned
// from an observed world would not be possible; with a wrong report the check says so.
TEST(LiveWorldTest, TheSessionsExecutionCheckReplaysTheObservations) {
  LiveSession session(hospital(), LiveOptions{});
  Bridge bridge(session);
  bridge.send({{"event", "observe"},
               {"time", 0},
               {"clear", {"(item-at tray pharmacy)"}},
               {"set", {"(item-at tray ward-b)"}}});
  bridge.send({{"event", "task"}, {"task", {{"id", "t"}, {"goal", "(delivered tray ward-a)"}}}});
  bridge.run();
  // Someone takes the tray from ward A after the delivery - harmless: nothing needs it since.
  bridge.send({{"event", "observe"}, {"clear", {"(item-at tray ward-a)"}}});
  const Json s = Json::parse(session.summary());
  EXPECT_EQ(s["tasks_done"], 1);
  EXPECT_TRUE(s["execution_check"]["violations"].empty()) << s["execution_check"].dump();
  EXPECT_EQ(s["execution_check"]["goals"], 1);
}

// An observation that takes away what a step under way needs is not planned around (the plan
// goes on until a step fails); when the robot then reports the step done anyway, the check says
// the step was not possible in the world as observed.
TEST(LiveWorldTest, TheExecutionCheckFindsAStepTheObservedWorldDidNotAllow) {
  LiveSession session(hospital(), LiveOptions{});
  Bridge bridge(session);
  bridge.send({{"event", "task"},
               {"time", 0},
               {"task", {{"id", "t"}, {"goal", "(delivered tray ward-a)"}}}});
  bridge.send({{"event", "observe"}, {"time", 0.5}, {"clear", {"(item-at tray pharmacy)"}}});
  bridge.run();
  const Json s = Json::parse(session.summary());
  const auto violations = s["execution_check"]["violations"].get<std::vector<std::string>>();
  ASSERT_FALSE(violations.empty());
  EXPECT_NE(violations[0].find("(item-at tray pharmacy)"), std::string::npos) << violations[0];
}

// A clock moved far ahead while robots are under way and never report (fuzz_live_events found
// both spinning): below the scenario's time limit (1e9) the rounds the policy asks for on the
// way are one round, past it the events queued there never happen; either way the line is
// answered at once.
TEST(LiveWorldTest, AClockFarAheadIsAnsweredAtOnce) {
  for (const double far : {999999999.0, 999999999999.0}) {
    SCOPED_TRACE(far);
    LiveSession session(
        read_fleet_file(std::string(FLEETPLAN_SOURCE_DIR) + "/problems/e2e/hospital-world.yaml"),
        LiveOptions{});
    Bridge bridge(session);
    bridge.send({{"event", "tick"}, {"time", 0}});
    const auto out = bridge.send({{"event", "tick"}, {"time", far}});
    for (const Json& reply : out) EXPECT_NE(reply["command"], "error") << reply.dump();
    EXPECT_DOUBLE_EQ(session.dispatcher().now(), far);
  }
}

TEST(LiveWorldTest, BadFactsAndSessionsWithoutAWorldGetAnErrorAndChangeNothing) {
  LiveSession session(hospital(), LiveOptions{});
  Bridge bridge(session);
  struct Case {
    Json event;
    const char* field;
    const char* says;
  };
  const Case cases[] = {
      {{{"event", "observe"}, {"set", {"(item-at tray ward-a)", "(teleported tray)"}}},
       "set[1]",
       "no predicate teleported"},
      {{{"event", "observe"}, {"clear", {"(item-at tray nowhere)"}}}, "clear[0]", "no object"},
      {{{"event", "observe"}, {"set", {"(item-at pharmacy tray)"}}}, "set[0]", "type"},
      {{{"event", "observe"}, {"set", {"(robot-at mobile_1 ward-a)"}}}, "set[0]", "placeholder"},
      {{{"event", "observe"}, {"set", {"item-at tray"}}}, "set[0]", "not a fact"},
      {{{"event", "observe"}, {"set", "(item-at tray ward-a)"}}, "set", ""},
      {{{"event", "world"}, {"facts", 1}}, "facts", ""},
  };
  for (const Case& c : cases) {
    const auto out = bridge.send(c.event);
    ASSERT_EQ(out.size(), 1u) << c.event.dump();
    EXPECT_EQ(out[0]["command"], "error") << c.event.dump();
    EXPECT_EQ(out[0]["field"], c.field) << out[0].dump();
    EXPECT_NE(out[0]["message"].get<std::string>().find(c.says), std::string::npos)
        << out[0].dump();
  }
  // Nothing of the lines above happened (the first one's valid fact included).
  const auto world = facts(bridge);
  EXPECT_FALSE(has(world, "(item-at tray ward-a)"));
  EXPECT_TRUE(has(world, "(item-at tray pharmacy)"));

  // A fleet of robots and no PDDL: nothing to keep.
  LiveSession plain(read_fleet("robots:\n  - {name: tb, capabilities: {move: 1}, position: [0, 0]}\n",
                               "fleet.yaml"),
                    LiveOptions{});
  for (const char* line : {R"({"event":"world"})", R"j({"event":"observe","set":["(a b)"]})j"}) {
    const auto out = plain.handle_line(line);
    ASSERT_EQ(out.size(), 1u);
    const Json error = Json::parse(out[0]);
    EXPECT_EQ(error["command"], "error");
    EXPECT_NE(error["message"].get<std::string>().find("keeps no world"), std::string::npos)
        << error.dump();
  }
}

}  // namespace
}  // namespace fleetplan::dispatcher
