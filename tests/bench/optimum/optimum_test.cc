// The clairvoyant optimum (bench/optimum/optimum.h): hand-made instances, agreement with brute
// force on tiny random instances, never worse than a simulated policy, feasible schedules
// (checked here independently of the search), the limits and what it refuses to model - with
// and without travel before release (OptimumOptions::travel_before_release).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bench/optimum/optimum.h"
#include "bench/optimum/small_instances.h"
#include "dispatcher/policies/policy.h"
#include "dispatcher/sim/simulator.h"
#include "tests/bench/optimum/brute_force.h"
#include "tests/dispatcher/sim/builders.h"

namespace fleetplan::dispatcher::bench {
namespace {

// Places and actions: the simulator tests' builders (tests/dispatcher/sim/builders.h).
using dispatcher::testing::act;
using dispatcher::testing::at;
using testing::BruteForce;
using testing::may_do;
using testing::trip;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-6;

Robot robot(const std::string& name, double x, double y, double speed,
            std::map<std::string, double> capabilities, double reach = 0) {
  Robot r;
  r.name = name;
  r.start = at(x, y);
  r.speed = speed;
  r.reach = reach;
  r.capabilities = std::move(capabilities);
  return r;
}

// The schedule is feasible under the model and costs what the result says; `ahead`: robots may
// travel before a release (else they set off at max(free, release)).
void expect_feasible(const Scenario& scenario, const OptimumResult& result, bool ahead = true) {
  std::map<std::pair<int, int>, ScheduledAction> placed;
  for (const ScheduledAction& s : result.schedule) {
    ASSERT_TRUE(s.task >= 0 && s.task < static_cast<int>(scenario.tasks.size()));
    ASSERT_TRUE(s.robot >= 0 && s.robot < static_cast<int>(scenario.robots.size()));
    EXPECT_TRUE(placed.emplace(std::make_pair(s.task, s.action), s).second) << "twice";
  }
  double sum = 0;
  for (int t = 0; t < static_cast<int>(scenario.tasks.size()); ++t) {
    const Task& task = scenario.tasks[t];
    const auto& actions = task.graph.actions;
    double completion = task.release;
    std::map<std::string, int> group_robot;
    for (int a = 0; a < static_cast<int>(actions.size()); ++a) {
      const auto it = placed.find({t, a});
      ASSERT_NE(it, placed.end()) << task.id << " " << actions[a].name << " not scheduled";
      const ScheduledAction& s = it->second;
      const Robot& r = scenario.robots[s.robot];
      EXPECT_TRUE(may_do(scenario, r, actions[a])) << r.name << " cannot do " << actions[a].name;
      EXPECT_GE(s.start, task.release - kEps) << task.id << " " << actions[a].name;
      EXPECT_NEAR(s.end - s.start, actions[a].duration, kEps);
      if (!actions[a].binding_group.empty()) {
        const auto [g, inserted] = group_robot.try_emplace(actions[a].binding_group, s.robot);
        EXPECT_EQ(g->second, s.robot) << task.id << ": binding group split";
      }
      completion = std::max(completion, s.end);
    }
    for (const auto& [pred, succ] : task.graph.edges) {
      EXPECT_GE(placed.at({t, succ}).start, placed.at({t, pred}).end - kEps) << task.id;
    }
    sum += completion - task.release;
  }
  EXPECT_EQ(placed.size(), result.schedule.size());
  // Per robot: one action at a time, with the trips between them.
  for (int r = 0; r < static_cast<int>(scenario.robots.size()); ++r) {
    std::vector<ScheduledAction> mine;
    for (const ScheduledAction& s : result.schedule) {
      if (s.robot == r) mine.push_back(s);
    }
    std::sort(mine.begin(), mine.end(), [](const ScheduledAction& a, const ScheduledAction& b) {
      return std::make_pair(a.start, a.end) < std::make_pair(b.start, b.end);
    });
    const Robot& rb = scenario.robots[r];
    Location here = rb.start;
    double free = 0;
    for (const ScheduledAction& s : mine) {
      const Location& where = scenario.tasks[s.task].graph.actions[s.action].location;
      const double depart = ahead ? free : std::max(free, scenario.tasks[s.task].release);
      EXPECT_GE(s.start, depart + trip(scenario, rb, here, where) - kEps)
          << rb.name << " cannot be at " << scenario.tasks[s.task].id << " in time";
      free = s.end;
      here = where;
    }
  }
  EXPECT_NEAR(sum, result.sum_completion, kEps);
  EXPECT_NEAR(result.mean_completion * scenario.tasks.size(), result.sum_completion, kEps);
  EXPECT_LE(result.lower_bound, result.sum_completion + kEps);
  if (result.proven) {
    EXPECT_NEAR(result.lower_bound, result.sum_completion, kEps);
  }
}

Task pick_and_carry(const std::string& id, double release, double px, double py, double dx,
                    double dy, double pick, double load, double unload) {
  Task task;
  task.id = id;
  task.release = release;
  task.graph.actions = {act("pick", "pick", px, py, pick), act("load", "carry", px, py, load, "c"),
                        act("unload", "carry", dx, dy, unload, "c")};
  task.graph.edges = {{0, 1}, {1, 2}};
  return task;
}

// A mobile robot M at (0, 0) (speed 1, carry), an arm A at (10, 0) (pick, reach 1) and a slow
// humanoid H at (10, 5) (speed 0.5, pick and carry).
// t0 (release 0): pick at (10, 0), 2 min -> load there, 1 min -> unload at (10, 5), 1 min.
// t1 (release 8): carry at (0, 3), 1 min.
// By hand:
// - t0's pick: A, over [0, 2] (H would arrive only at 10).
// - t0 by H: at (10, 0) at 10 (5 / 0.5), load 10-11, back to (10, 5) at 21, unload 21-22: 22.
//   Then M does t1: at (0, 3) at 3, waits for the release, 8-9: 1. Sum 23.
// - t0 by M: load 10-11, unload 16-17: 17; then t1 by M: (0, 3) is sqrt(104) = 10.2 away, done
//   at 28.2 (20.2 after the release), or by H: sqrt(104) / 0.5 = 20.4 away, done at 21.4 (13.4):
//   at least 30.4. M doing t1 between load and unload only delays t0 further.
// - t1 first by M and then t0 by M: 1 + (9 + sqrt(109) + 1 + 5 + 1) = 27.4.
// So the optimum is 23 (mean 11.5), and it waits: M stands at (0, 3) from 3 to 8.
Scenario hand_made() {
  Scenario s;
  s.name = "hand-made";
  s.robots = {robot("M", 0, 0, 1, {{"carry", 1.0}}), robot("A", 10, 0, 0, {{"pick", 1.0}}, 1),
              robot("H", 10, 5, 0.5, {{"pick", 0.5}, {"carry", 0.5}})};
  s.tasks.push_back(pick_and_carry("t0", 0, 10, 0, 10, 5, 2, 1, 1));
  Task t1;
  t1.id = "t1";
  t1.release = 8;
  t1.graph.actions = {act("move", "carry", 0, 3, 1)};
  s.tasks.push_back(t1);
  return s;
}

TEST(ClairvoyantOptimum, HandMadeInstance) {
  const Scenario s = hand_made();
  const OptimumResult result = clairvoyant_optimum(s);
  EXPECT_TRUE(result.proven);
  EXPECT_NEAR(result.sum_completion, 23, kEps);
  EXPECT_NEAR(result.mean_completion, 11.5, kEps);
  EXPECT_NEAR(BruteForce(s).solve(), 23, kEps);
  expect_feasible(s, result);
  for (const ScheduledAction& a : result.schedule) {
    const std::string& who = s.robots[a.robot].name;
    if (a.task == 1) {
      EXPECT_EQ(who, "M");
      EXPECT_NEAR(a.start, 8, kEps);
    } else {
      EXPECT_EQ(who, a.action == 0 ? "A" : "H");
    }
  }
}

Task single(const std::string& id, double release, const std::string& capability, double x,
            double y, double duration) {
  Task task;
  task.id = id;
  task.release = release;
  task.graph.actions = {act(capability, capability, x, y, duration)};
  return task;
}

// A hand-made instance under both rules: the brute force's optimum and the search's (alone and
// with the heuristics) are `ahead` with travel before release and `later` without it.
void expect_optima(const Scenario& s, double ahead, double later) {
  for (bool rule : {true, false}) {
    const double expected = rule ? ahead : later;
    EXPECT_NEAR(BruteForce(s, rule).solve(), expected, kEps) << s.name << " " << rule;
    for (bool heuristics : {false, true}) {
      OptimumOptions options;
      options.travel_before_release = rule;
      options.heuristics = heuristics;
      const OptimumResult result = clairvoyant_optimum(s, options);
      EXPECT_TRUE(result.proven) << s.name;
      EXPECT_NEAR(result.sum_completion, expected, kEps) << s.name << " " << rule << heuristics;
      expect_feasible(s, result, rule);
    }
  }
}

// Where travelling before a release matters (sums of completion - release, by hand; each with
// the cut it would catch if that cut ignored the rule - the search alone finds these optima).
TEST(ClairvoyantOptimum, TravelBeforeReleaseChangesTheOptimum) {
  // The hand-made instance: M may no longer wait at (0, 3) from 3; it sets off at t1's release
  // 8 and carries 11-12 (4), H still does t0 by 22: 26 (that comment's alternatives only grow).
  expect_optima(hand_made(), 23, 26);

  // A waypoint (left shift: taking an action off a robot can delay its next one). R at
  // (10, 0) (speed 1, carry, lift), the welder Q at (0, 0) (speed 1, carry, weld), an arm A at
  // (10, 0) (pick, reach 1). tx (release 0): pick at (10, 0), 5 min -> lift there, 1 min; tb
  // (release 0): carry at (10, 0), 1 min; tc1, tc2 (release 10): weld at (10, 0), 1 min each.
  // - Ahead: A picks 0-5, R carries 0-1 and lifts 5-6, Q leaves at 0 and welds 10-11, 11-12:
  //   6 + 1 + 1 + 2 = 10, each task's least (one welder).
  // - Without: Q could set off to weld only at 10 and weld 20-21, 21-22 (6 + 1 + 11 + 12 =
  //   30); its only way to be at (10, 0) by 10 is to carry tb there 10-11 (trip 0-10), then
  //   weld 11-12, 12-13: 6 + 11 + 2 + 3 = 22, the optimum - R idles 0-5 before the lift, and
  //   the cut "R could carry tb in that gap" would lose it.
  Scenario s;
  s.name = "waypoint";
  s.robots = {robot("R", 10, 0, 1, {{"carry", 1.0}, {"lift", 1.0}}),
              robot("Q", 0, 0, 1, {{"carry", 1.0}, {"weld", 1.0}}),
              robot("A", 10, 0, 0, {{"pick", 1.0}}, 1)};
  Task tx;
  tx.id = "tx";
  tx.graph.actions = {act("pick", "pick", 10, 0, 5), act("lift", "lift", 10, 0, 1)};
  tx.graph.edges = {{0, 1}};
  s.tasks = {tx, single("tb", 0, "carry", 10, 0, 1), single("tc1", 10, "weld", 10, 0, 1),
             single("tc2", 10, "weld", 10, 0, 1)};
  expect_optima(s, 10, 22);

  // The same, Q's waypoint coming after other work. Q starts at (10, 0) too; a1, a2 (release
  // 0) are welds at (0, 0); tc1..tc3 (release 22) welds at (10, 0); tx and tb as above.
  // - Ahead: R carries tb 0-1, Q welds the a's 10-12 and is back for the c's 22-25: 36.
  // - Without: Q welds a1 10-11, a2 11-12 (11 + 12), carries tb 22-23 (23) and welds the c's
  //   23-26 (2 + 3 + 4): with tx's 6, 61 - the optimum (R carrying tb 0-1: Q leaves (0, 0) at
  //   22, welds 32-35: 66; Q welding the c's first, the a's 35-37: 86; tb by Q 0-1: 68).
  s.name = "later waypoint";
  s.robots[1].start = at(10, 0);
  s.tasks = {tx, single("tb", 0, "carry", 10, 0, 1), single("a1", 0, "weld", 0, 0, 1),
             single("a2", 0, "weld", 0, 0, 1)};
  for (int i = 1; i <= 3; ++i)
    s.tasks.push_back(single(fmt::format("c{}", i), 22, "weld", 10, 0, 1));
  expect_optima(s, 36, 61);

  // The same on one robot: R does tb after the lift, on its way to the c's. R alone carries;
  // tb (release 0) at (11.5, 0), c1..c5 (release 8.5) carries there, tx as above.
  // - Ahead: tb 1.5-2.5, the lift 5-6, at (11.5, 0) by 7.5, the c's 8.5-13.5: 2.5 + 6 + 15.
  // - Without: lift 5-6, tb 7.5-8.5 (8.5), the c's 8.5-13.5 (1 + ... + 5): 29.5 - the
  //   optimum; tb in R's gap 1.5-2.5 before the lift (2.5) leaves R at (10, 0) at 8.5, the c's
  //   10-15 (2.5 + ... + 6.5): 31.
  s.name = "own waypoint";
  s.robots.erase(s.robots.begin() + 1);
  s.robots[0].capabilities = {{"carry", 1.0}, {"lift", 1.0}};
  s.tasks = {tx, single("tb", 0, "carry", 11.5, 0, 1)};
  for (int i = 1; i <= 5; ++i)
    s.tasks.push_back(single(fmt::format("c{}", i), 8.5, "carry", 11.5, 0, 1));
  expect_optima(s, 23.5, 29.5);

  // The way back waits for the release (left shift: r's gap is shorter). R at (0, 0) (speed
  // 1); b (release 2) at (3, 0), x1..x5 (release 10) at (0, 0), 1 min each.
  // - Ahead: b 3-4 (2), back by 7, the x's 10-15 (1 + ... + 5): 17.
  // - Without: b first, 5-6 (4), R leaves at 10, the x's 13-18 (4 + ... + 8): 34; the x's
  //   first, 10-15 (15), b 18-19 (17): 32, the optimum (b between two x's: more) - while the
  //   cut "R can do b and be back by 10" would lose it.
  s = Scenario{};
  s.name = "way back";
  s.robots = {robot("R", 0, 0, 1, {{"carry", 1.0}})};
  s.tasks = {single("b", 2, "carry", 3, 0, 1)};
  for (int i = 1; i <= 5; ++i)
    s.tasks.push_back(single(fmt::format("x{}", i), 10, "carry", 0, 0, 1));
  expect_optima(s, 17, 32);

  // Where a robot ends matters (memory: being elsewhere earlier no longer dominates). R at
  // (0, 0) (speed 1); a1 (release 0) at (0, 0), a2 (release 0) at (5, 0), c1..c3 (release 12)
  // at (0, 0), 1 min each.
  // - Ahead: a1 0-1, a2 6-7, back by 12, the c's 12-15: 1 + 7 + 1 + 2 + 3 = 14.
  // - Without: a1, a2 leave R at (5, 0) by 7, the c's 17-20: 1 + 7 + 6 + 7 + 8 = 29; a2 5-6,
  //   a1 11-12, the c's 12-15: 6 + 12 + 6 = 24, the optimum (a1, the c's, a2: 28) - while the
  //   state after a1, a2 (R at (5, 0) by 7, cheaper) would dominate the one after a2, a1 (R at
  //   (0, 0) by 12) if R could still go back before the c's release.
  s.name = "where it ends";
  s.tasks = {single("a1", 0, "carry", 0, 0, 1), single("a2", 0, "carry", 5, 0, 1)};
  for (int i = 1; i <= 3; ++i)
    s.tasks.push_back(single(fmt::format("c{}", i), 12, "carry", 0, 0, 1));
  expect_optima(s, 14, 24);

  // Zero durations at one instant (canonical order). R at (0, 0) (speed 1), an arm at (5, 0)
  // (pick, reach 1). tx (release 0): pick at (5, 0) -> carry there; ty (release 5): carry at
  // (5, 0); all of 0 min. Both rules: pick at 0, R carries tx at 5 and ty at 5 (without: from
  // tx's place, set off at 5): 5 + 0 = 5. ty's carry comes first in the canonical tie-break
  // (rank 0 < 1), but without travel before release it must follow tx's on R.
  s.name = "zero tie";
  s.robots.push_back(robot("A", 5, 0, 0, {{"pick", 1.0}}, 1));
  tx = Task{};
  tx.id = "tx";
  tx.graph.actions = {act("pick", "pick", 5, 0, 0), act("carry", "carry", 5, 0, 0)};
  tx.graph.edges = {{0, 1}};
  s.tasks = {tx, single("ty", 5, "carry", 5, 0, 0)};
  expect_optima(s, 5, 5);
}

TEST(ClairvoyantOptimum, EmptyScenarioAndEmptyTask) {
  Scenario s;
  s.robots = {robot("M", 0, 0, 1, {{"carry", 1.0}})};
  OptimumResult result = clairvoyant_optimum(s);
  EXPECT_TRUE(result.proven);
  EXPECT_EQ(result.sum_completion, 0);
  Task empty;
  empty.id = "empty";
  empty.release = 3;
  s.tasks.push_back(empty);
  Task one;
  one.id = "one";
  one.release = 1;
  one.graph.actions = {act("move", "carry", 3, 4, 2)};
  s.tasks.push_back(one);
  result = clairvoyant_optimum(s);
  EXPECT_TRUE(result.proven);
  EXPECT_NEAR(result.sum_completion, 6, kEps);  // travel 5, then 2 minutes; the empty task: 0
  EXPECT_NEAR(result.mean_completion, 3, kEps);
  expect_feasible(s, result);
}

// The search alone (no heuristic incumbent, which on such instances is often optimal already
// and would hide a wrong cut) and with the heuristics: both the brute force's optimum, with
// and without travel before release.
void expect_brute_force_optimum(const Scenario& s) {
  for (bool ahead : {true, false}) {
    const double brute = BruteForce(s, ahead).solve();
    for (bool heuristics : {false, true}) {
      OptimumOptions options;
      options.heuristics = heuristics;
      options.travel_before_release = ahead;
      const OptimumResult result = clairvoyant_optimum(s, options);
      ASSERT_TRUE(result.proven) << s.name;
      EXPECT_NEAR(result.sum_completion, brute, kEps)
          << s.name << " heuristics " << heuristics << " ahead " << ahead;
      expect_feasible(s, result, ahead);
    }
  }
}

TEST(ClairvoyantOptimum, AgreesWithBruteForceOnTinyInstances) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    SmallInstanceOptions options;
    options.robots = 2;
    options.tasks = 3;
    options.road_map = seed % 2 == 0;
    options.release_span = seed % 3 == 0 ? 0 : 8;
    options.seed = seed;
    expect_brute_force_optimum(small_instance(options));
  }
}

// A little larger: 3 robots x 3 tasks and 2 robots x 4 tasks (the brute force's limit here).
TEST(ClairvoyantOptimum, AgreesWithBruteForceOnSmallInstances) {
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    SmallInstanceOptions options;
    options.robots = seed % 2 == 0 ? 3 : 2;
    options.tasks = seed % 2 == 0 ? 3 : 4;
    options.road_map = seed % 4 < 2;
    options.seed = 1000 + seed;
    expect_brute_force_optimum(small_instance(options));
  }
}

// Identical robots (symmetry), zero durations and ties: still the brute force's answer.
TEST(ClairvoyantOptimum, AgreesWithBruteForceWithTwinsAndZeroDurations) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SmallInstanceOptions options;
    options.robots = 2;
    options.tasks = 3;
    options.seed = seed;
    Scenario s = small_instance(options);
    s.robots[1] = s.robots[0];  // two mobile robots, same place: twins
    s.robots[1].name = "twin";
    s.robots.push_back(robot("humanoid", 5, 5, 2, {{"pick", 1.0}, {"carry", 1.0}}));
    for (Task& task : s.tasks) {
      if (seed % 2 == 0) task.release = 0;
      for (Action& a : task.graph.actions) {
        if (a.name == "load") a.duration = 0;
      }
    }
    expect_brute_force_optimum(s);
  }
}

// Without travel before release the optimum is no lower (every such schedule is allowed with
// it), sometimes higher, and its schedule obeys that rule.
TEST(ClairvoyantOptimum, NoTravelBeforeReleaseCostsNoLess) {
  int higher = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    SmallInstanceOptions options;
    options.robots = 2 + static_cast<int>(seed % 3);
    options.tasks = 4 + static_cast<int>(seed % 4);
    options.road_map = seed % 2 == 0;
    options.seed = 300 + seed;
    const Scenario s = small_instance(options);
    OptimumOptions online;
    online.travel_before_release = false;
    const OptimumResult ahead = clairvoyant_optimum(s);
    const OptimumResult later = clairvoyant_optimum(s, online);
    ASSERT_TRUE(ahead.proven && later.proven) << s.name;
    EXPECT_GE(later.sum_completion, ahead.sum_completion - kEps) << s.name;
    higher += later.sum_completion > ahead.sum_completion + kEps;
    expect_feasible(s, ahead);
    expect_feasible(s, later, false);
  }
  EXPECT_GE(higher, 10);
}

// No policy beats the clairvoyant optimum, with or without travel before release (the
// simulator's robots set off only after a release), and the optimum's schedule is feasible.
TEST(ClairvoyantOptimum, NoPolicyDoesBetter) {
  const std::vector<std::string> policies = policy_names();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SmallInstanceOptions options;
    options.robots = 2 + static_cast<int>(seed % 3);
    options.tasks = 4 + static_cast<int>(seed % 3);
    options.road_map = seed % 2 == 1;
    options.seed = 100 + seed;
    const Scenario s = small_instance(options);
    std::vector<OptimumResult> optima;
    for (bool ahead : {true, false}) {
      OptimumOptions rule;
      rule.travel_before_release = ahead;
      optima.push_back(clairvoyant_optimum(s, rule));
      ASSERT_TRUE(optima.back().proven) << s.name;
      expect_feasible(s, optima.back(), ahead);
    }
    for (const std::string& policy : policies) {
      SimulationOptions run;
      run.policy = policy;
      const SimulationResult sim = simulate(s, run);
      double sum = 0;
      for (const TaskOutcome& task : sim.tasks) {
        ASSERT_TRUE(task.done) << s.name << " under " << policy << ": " << task.id;
        sum += task.completion - task.release;
      }
      for (const OptimumResult& optimum : optima) {
        EXPECT_LE(optimum.sum_completion, sum + kEps) << s.name << " under " << policy;
      }
    }
  }
}

TEST(ClairvoyantOptimum, LimitsGiveTheBestFoundAndABound) {
  SmallInstanceOptions options;
  options.robots = 3;
  options.tasks = 7;
  options.seed = 5;
  const Scenario s = small_instance(options);
  const OptimumResult exact = clairvoyant_optimum(s);
  ASSERT_TRUE(exact.proven);
  int stopped_by_nodes = 0;
  for (long long limit : {1LL, 20LL, 500LL}) {
    for (bool heuristics : {true, false}) {
      OptimumOptions few;
      few.node_limit = limit;
      few.heuristics = heuristics;
      const OptimumResult result = clairvoyant_optimum(s, few);
      if (result.proven) continue;  // (a good incumbent can end the search early)
      ++stopped_by_nodes;
      EXPECT_LE(result.lower_bound, exact.sum_completion + kEps) << limit;
      EXPECT_GE(result.sum_completion, exact.sum_completion - kEps) << limit;
      if (result.schedule.empty()) {
        EXPECT_FALSE(heuristics);
        EXPECT_EQ(result.sum_completion, kInf);
      } else {
        expect_feasible(s, result);
      }
    }
  }
  EXPECT_GE(stopped_by_nodes, 3);
  OptimumOptions no_time;
  no_time.time_limit_seconds = 0;
  const OptimumResult stopped = clairvoyant_optimum(s, no_time);
  EXPECT_LE(stopped.lower_bound, exact.sum_completion + kEps);
  expect_feasible(s, stopped);
}

TEST(ClairvoyantOptimum, RefusesWhatItDoesNotModel) {
  const Scenario base = hand_made();
  {
    Scenario s = base;
    s.tasks[0].graph.timed_orderings.push_back(TimedOrdering{0, false, 1, false});
    EXPECT_THROW(clairvoyant_optimum(s), std::invalid_argument);
  }
  {
    Scenario s = base;
    s.tasks[0].graph.actions[1].present = {"robot_2"};
    EXPECT_THROW(clairvoyant_optimum(s), std::invalid_argument);
  }
  {
    Scenario s = base;
    s.events.push_back(FleetEvent{5, "M", FleetEventKind::kFail, ""});
    EXPECT_THROW(clairvoyant_optimum(s), std::invalid_argument);
  }
  {
    Scenario s = base;
    s.tasks[1].graph.actions[0].capability = "weld";  // nobody welds
    EXPECT_THROW(clairvoyant_optimum(s), std::invalid_argument);
  }
  {
    Scenario s = base;
    s.robots.erase(s.robots.begin());  // only H can carry; the arm's pick is out of H's group
    s.tasks[0].graph.actions[0].binding_group = "c";  // pick, load, unload on one robot: H
    const OptimumResult result = clairvoyant_optimum(s);
    EXPECT_TRUE(result.proven);
    expect_feasible(s, result);
    s.robots.pop_back();  // the arm alone cannot carry
    EXPECT_THROW(clairvoyant_optimum(s), std::invalid_argument);
  }
}

}  // namespace
}  // namespace fleetplan::dispatcher::bench
