// Compaction of a live session (docs/live.md, "Compaction"): finished tasks leave the run and the
// others are numbered anew, and nothing a bridge sees changes - every reply and the summary are
// those of the session without compaction - while the tasks the run keeps stay few.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/live/live_session.h"
#include "dispatcher/live/fleet_reader.h"
#include "dispatcher/live/live_dispatcher.h"
#include "dispatcher/live/protocol.h"
#include "dispatcher/policies/policy.h"

namespace fleetplan::dispatcher {
namespace {

struct Replayed {
  std::vector<std::string> replies;
  std::size_t compactions = 0, compacted = 0, tasks_listed = 0;
};

Replayed replay(const bench::GeneratedSession& session, std::size_t compact_after,
                const std::string& policy = "auction") {
  LiveOptions options;
  options.policy = policy;
  options.compact_after = compact_after;
  LiveSession live(read_fleet(session.fleet, "generated-fleet.yaml"), options);
  Replayed out;
  for (const std::string& line : session.lines) {
    for (std::string& reply : live.handle_line(line)) out.replies.push_back(std::move(reply));
  }
  out.compactions = live.dispatcher().compactions();
  out.compacted = live.dispatcher().tasks_compacted();
  out.tasks_listed = live.dispatcher().scenario().tasks.size();
  out.replies.push_back(live.summary());
  return out;
}

void expect_same(const Replayed& plain, const Replayed& compacted) {
  ASSERT_EQ(plain.replies.size(), compacted.replies.size());
  for (std::size_t k = 0; k < plain.replies.size(); ++k) {
    ASSERT_EQ(plain.replies[k], compacted.replies[k]) << "reply " << k;
  }
}

TEST(CompactionTest, RepliesAndSummaryAreThoseOfTheSessionWithoutIt) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    bench::LiveSessionOptions options;
    options.robots = 6;
    options.tasks = 150;
    options.mean_gap = seed % 2 ? 1.0 : 0.3;  // a fleet that keeps up, and one with a backlog
    options.leave_probability = 0.1;          // robots leave mid-trip and mid-action, rejoin
    options.failure_probability = 0.15;
    options.position_tick = seed == 4 ? 2.0 : 0;
    const bench::GeneratedSession session = bench::generate_live_session(seed, options);
    const Replayed plain = replay(session, 0);
    const Replayed compacted = replay(session, 1);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_EQ(plain.compactions, 0u);
    EXPECT_GT(compacted.compactions, 5u);
    EXPECT_GT(compacted.compacted, 100u);
    // The run keeps only what is not finished, and what finished since the last compaction.
    EXPECT_LT(compacted.tasks_listed, 60u);
    EXPECT_EQ(plain.tasks_listed, 150u);
    expect_same(plain, compacted);
    // The generator's own replies are those of a session without compaction.
    ASSERT_EQ(session.replies.size(), plain.replies.size());
    EXPECT_EQ(session.replies.back(), plain.replies.back());
  }
}

TEST(CompactionTest, EveryPolicyAnswersAsWithoutIt) {
  for (const std::string& policy : policy_names()) {
    SCOPED_TRACE(policy);
    bench::LiveSessionOptions options;
    options.robots = 5;
    options.tasks = 80;
    options.mean_gap = 0.5;
    options.policy = policy;
    options.side = 10;  // the paper's value (auction-paper, optimal-round) serves a small map only
    const bench::GeneratedSession session = bench::generate_live_session(11, options);
    const Replayed compacted = replay(session, 1, policy);
    EXPECT_GT(compacted.compacted, 20u);
    expect_same(replay(session, 0, policy), compacted);
    EXPECT_EQ(session.replies.back(), compacted.replies.back());
  }
}

// A fleet file with tasks released over time and robots failing and recovering mid-action (their
// partly done work kept for them): a small bridge drives the session without compaction, and the
// lines it sent are replayed with compaction after every finished task.
TEST(CompactionTest, PartlyDoneWorkKeptThroughFaultsCountsAsWithoutIt) {
  const std::string fleet = R"(
robots:
  - {name: a, capabilities: {move: 1}, position: [0, 0], speed: 2}
  - {name: b, capabilities: {move: 1}, position: [5, 5], speed: 1}
  - {name: c, capabilities: {move: 1, lift: 1}, position: [9, 0], speed: 1}
tasks:
  - {id: f1, release: 0.5, actions: [{name: go, capability: move, at: [4, 4], duration: 6}]}
  - {id: f2, release: 1, actions: [{name: go, capability: lift, at: [2, 8], duration: 5}]}
events:
  - {time: 5, robot: b, kind: fail, reason: lidar fault}
  - {time: 7, robot: b, kind: recover}
  - {time: 12, robot: c, kind: fail}
  - {time: 20, robot: c, kind: recover}
  - {time: 30, robot: a, kind: fail}
  - {time: 33, robot: a, kind: recover}
)";
  using Json = nlohmann::json;
  std::vector<std::string> lines;
  {
    LiveSession driver(read_fleet(fleet, "faults.yaml"), LiveOptions{});
    std::multimap<double, Json> pending;  // the bridge's reports to come, by time
    const auto send = [&](Json event) {
      lines.push_back(event.dump());
      for (const std::string& reply : driver.handle_line(lines.back())) {
        const Json c = Json::parse(reply);
        const std::string command = c.value("command", "");
        const double time = c.value("time", 0.0);
        if (command == "goto") {
          pending.emplace(time + 1.5, Json{{"event", "arrived"}, {"robot", c["robot"]}});
        } else if (command == "start" || command == "resume") {
          pending.emplace(time + c.value("remaining", c.value("duration", 1.0)),
                          Json{{"event", "finished"}, {"robot", c["robot"]}});
        }
      }
    };
    int next = 0;
    for (double t = 0.25; t < 60; t += 0.25) {
      if (next < 24 && t >= 2 * next) {
        send(Json{{"event", "task"},
                  {"time", t},
                  {"task",
                   {{"id", "t" + std::to_string(next)},
                    {"actions",
                     {{{"name", "go"},
                       {"capability", next % 3 ? "move" : "lift"},
                       {"at", {next % 7, (3 * next) % 8}},
                       {"duration", 1 + next % 4}}}}}}});
        ++next;
      }
      while (!pending.empty() && pending.begin()->first <= t) {
        Json report = pending.begin()->second;
        report["time"] = t;
        pending.erase(pending.begin());
        send(report);  // a report the server no longer expects gets an error: so be it
      }
      send(Json{{"event", "tick"}, {"time", t}});
    }
  }
  bench::GeneratedSession session;
  session.fleet = fleet;
  session.lines = lines;
  const Replayed plain = replay(session, 0);
  const Replayed compacted = replay(session, 1);
  EXPECT_GT(compacted.compacted, 15u);
  const Json summary = Json::parse(plain.replies.back());
  EXPECT_GT(summary["tasks_done"].get<int>(), 20);
  // A fault came mid-action: robot b's work on f1 was given back (kept for b while it was out)
  // and robot a started f1 afresh - b's bar became lost work, and the bars after it could be
  // folded only then.
  int cancelled = 0, restarted = 0;
  for (const std::string& reply : plain.replies) {
    const Json r = Json::parse(reply);
    if (r.value("task", "") != "f1") continue;
    cancelled += r.value("command", "") == "cancel" && r.value("robot", "") == "b" &&
                 r.value("reason", "") == "lidar fault";
    restarted += r.value("command", "") == "start" && r.value("robot", "") == "a";
  }
  EXPECT_EQ(cancelled, 1);
  EXPECT_EQ(restarted, 1);
  expect_same(plain, compacted);
}

Task one_step(const std::string& id, double x) {
  Task task;
  task.id = id;
  Action go;
  go.name = "go";
  go.capability = "move";
  go.location.point = {x, 0};
  go.duration = 1.0;
  task.graph.actions.push_back(go);
  return task;
}

// One robot that can move; with compaction after every finished task.
Scenario one_robot() {
  Scenario fleet;
  Robot robot;
  robot.name = "r1";
  robot.capabilities = {{"move", 1.0}};
  fleet.robots.push_back(robot);
  return fleet;
}

// A one-step task released, driven to its end by r1 (compacted when done).
void serve_one(LiveDispatcher& live, const std::string& id) {
  live.release_task(one_step(id, live.now() + 1));
  live.take_commands();
  live.arrived("r1");
  live.take_commands();
  live.advance_to(live.now() + 1);
  live.finished("r1");
  live.take_commands();
}

TEST(CompactionTest, ATaskThatLeftKeepsItsIdAndItsFigures) {
  LiveOptions options;
  options.compact_after = 1;
  LiveDispatcher live(one_robot(), options);
  for (const char* id : {"t0", "t1", "t2", "t3"}) serve_one(live, id);
  EXPECT_GT(live.tasks_compacted(), 0u);
  EXPECT_LT(live.scenario().tasks.size(), 4u);
  EXPECT_TRUE(live.has_task("t0"));
  EXPECT_THROW(live.release_task(one_step("t0", 1)), LiveError);  // refused: one of the last ids
  const SimulationResult result = live.finish();
  EXPECT_EQ(result.metrics.tasks_total, 4);
  EXPECT_EQ(result.metrics.tasks_done, 4);
  ASSERT_EQ(result.metrics.robots.size(), 1u);
  EXPECT_EQ(result.metrics.robots[0].actions_done, 4);
  EXPECT_DOUBLE_EQ(result.metrics.robots[0].busy, 4.0);
  EXPECT_GT(result.compacted.tasks, 0u);
  EXPECT_LT(result.tasks.size(), 4u);  // the outcomes listed are those not compacted
}

TEST(CompactionTest, OnlyTheLastIdsThatLeftAreRemembered) {
  LiveOptions options;
  options.compact_after = 1;
  options.remembered_ids = 2;
  LiveDispatcher live(one_robot(), options);
  for (const char* id : {"a", "b", "c", "d"}) serve_one(live, id);
  EXPECT_EQ(live.tasks_compacted(), 4u);
  EXPECT_FALSE(live.has_task("a"));  // forgotten: it may be used again
  EXPECT_TRUE(live.has_task("d"));
  EXPECT_THROW(live.release_task(one_step("d", 1)), LiveError);
  serve_one(live, "a");
  EXPECT_EQ(live.finish().metrics.tasks_done, 5);
}

}  // namespace
}  // namespace fleetplan::dispatcher
