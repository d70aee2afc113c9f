// The clairvoyant optimum (bench/optimum/optimum.h): a hand-made instance, agreement with brute
// force on tiny random instances, never worse than a simulated policy, feasible schedules
// (checked here independently of the search), the limits and what it refuses to model.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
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

namespace fleetplan::dispatcher::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-6;

Location at(double x, double y) {
  Location location;
  location.point = {x, y};
  return location;
}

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

Action act(const std::string& name, const std::string& capability, double x, double y,
           double duration, const std::string& group = "") {
  Action a;
  a.name = name;
  a.capability = capability;
  a.location = at(x, y);
  a.duration = duration;
  a.binding_group = group;
  return a;
}

// What the simulator's rules allow a robot to do (sim/rounds.cc, can_ever_do), restated.
bool may_do(const Scenario& scenario, const Robot& r, const Action& a) {
  if (r.suitability(a.capability) <= 0) return false;
  if (r.is_fixed()) return euclidean(r.start.point, a.location.point) <= r.reach + 1e-9;
  return std::isfinite(scenario.map.distance(r.start, a.location));
}

double trip(const Scenario& scenario, const Robot& r, const Location& from, const Location& to) {
  return r.is_fixed() ? 0 : scenario.map.distance(from, to) / r.speed;
}

// The schedule is feasible under the model and costs what the result says.
void expect_feasible(const Scenario& scenario, const OptimumResult& result) {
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
      EXPECT_GE(s.start, free + trip(scenario, rb, here, where) - kEps)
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

// Brute force: every assignment of binding units to able robots, every order of each robot's
// actions (keeping each task's edges among them), each evaluated as a semi-active schedule.
class BruteForce {
 public:
  explicit BruteForce(const Scenario& scenario) : s_(scenario) {
    for (int t = 0; t < static_cast<int>(s_.tasks.size()); ++t) {
      std::map<std::string, int> unit_of;
      for (int a = 0; a < static_cast<int>(s_.tasks[t].graph.actions.size()); ++a) {
        const std::string& group = s_.tasks[t].graph.actions[a].binding_group;
        const auto it = group.empty() ? unit_of.end() : unit_of.find(group);
        if (it != unit_of.end()) {
          units_[it->second].push_back({t, a});
          continue;
        }
        if (!group.empty()) unit_of[group] = static_cast<int>(units_.size());
        units_.push_back({{t, a}});
      }
    }
    sequences_.assign(s_.robots.size(), {});
  }

  double solve() {
    assign(0);
    return best_;
  }

 private:
  using Ref = std::pair<int, int>;  // task, action

  void assign(std::size_t unit) {
    if (unit == units_.size()) {
      order(0);
      return;
    }
    for (int r = 0; r < static_cast<int>(s_.robots.size()); ++r) {
      const bool able = std::all_of(units_[unit].begin(), units_[unit].end(), [&](const Ref& x) {
        return may_do(s_, s_.robots[r], s_.tasks[x.first].graph.actions[x.second]);
      });
      if (!able) continue;
      for (const Ref& x : units_[unit]) sequences_[r].push_back(x);
      assign(unit + 1);
      for (std::size_t i = 0; i < units_[unit].size(); ++i) sequences_[r].pop_back();
    }
  }

  bool edge(const Ref& from, const Ref& to) const {
    if (from.first != to.first) return false;
    for (const auto& [p, q] : s_.tasks[from.first].graph.edges) {
      if (p == from.second && q == to.second) return true;
    }
    return false;
  }

  // Every order of robot r's actions whose same-task edges point forward, then the next robot.
  void order(std::size_t r) {
    if (r == sequences_.size()) {
      best_ = std::min(best_, evaluate());
      return;
    }
    std::vector<Ref>& mine = sequences_[r];
    std::vector<Ref> pool = mine;
    std::vector<Ref> built;
    std::vector<char> used(pool.size(), 0);
    std::function<void()> extend = [&] {
      if (built.size() == pool.size()) {
        mine = built;
        order(r + 1);
        return;
      }
      for (std::size_t i = 0; i < pool.size(); ++i) {
        if (used[i]) continue;
        bool blocked = false;
        for (std::size_t j = 0; j < pool.size(); ++j) {
          blocked = blocked || (!used[j] && j != i && edge(pool[j], pool[i]));
        }
        if (blocked) continue;
        used[i] = 1;
        built.push_back(pool[i]);
        extend();
        built.pop_back();
        used[i] = 0;
      }
    };
    extend();
    mine = pool;
  }

  // Semi-active times of the sequences; +infinity if they wait on each other in a cycle.
  double evaluate() const {
    std::map<Ref, double> end;
    const int robots = static_cast<int>(sequences_.size());
    std::vector<std::size_t> next(robots, 0);
    std::vector<double> free(robots, 0);
    std::vector<Location> here;
    for (const Robot& r : s_.robots) here.push_back(r.start);
    for (bool progress = true; progress;) {
      progress = false;
      for (int r = 0; r < robots; ++r) {
        while (next[r] < sequences_[r].size()) {
          const Ref x = sequences_[r][next[r]];
          const Task& task = s_.tasks[x.first];
          const Action& a = task.graph.actions[x.second];
          double start =
              std::max(task.release, free[r] + trip(s_, s_.robots[r], here[r], a.location));
          bool ready = true;
          for (const auto& [p, q] : task.graph.edges) {
            if (q != x.second) continue;
            const auto it = end.find({x.first, p});
            if (it == end.end()) {
              ready = false;
            } else {
              start = std::max(start, it->second);
            }
          }
          if (!ready) break;
          end[x] = start + a.duration;
          free[r] = start + a.duration;
          here[r] = a.location;
          ++next[r];
          progress = true;
        }
      }
    }
    for (int r = 0; r < robots; ++r) {
      if (next[r] < sequences_[r].size()) return kInf;
    }
    double sum = 0;
    for (int t = 0; t < static_cast<int>(s_.tasks.size()); ++t) {
      double completion = s_.tasks[t].release;
      for (int a = 0; a < static_cast<int>(s_.tasks[t].graph.actions.size()); ++a) {
        completion = std::max(completion, end.at({t, a}));
      }
      sum += completion - s_.tasks[t].release;
    }
    return sum;
  }

  const Scenario& s_;
  std::vector<std::vector<Ref>> units_;
  std::vector<std::vector<Ref>> sequences_;
  double best_ = kInf;
};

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
// and would hide a wrong cut) and with the heuristics: both the brute force's optimum.
void expect_brute_force_optimum(const Scenario& s) {
  const double brute = BruteForce(s).solve();
  for (bool heuristics : {false, true}) {
    OptimumOptions options;
    options.heuristics = heuristics;
    const OptimumResult result = clairvoyant_optimum(s, options);
    ASSERT_TRUE(result.proven) << s.name;
    EXPECT_NEAR(result.sum_completion, brute, kEps) << s.name << " heuristics " << heuristics;
    expect_feasible(s, result);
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

// No policy beats the clairvoyant optimum, and the optimum's schedule is feasible.
TEST(ClairvoyantOptimum, NoPolicyDoesBetter) {
  const std::vector<std::string> policies = policy_names();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SmallInstanceOptions options;
    options.robots = 2 + static_cast<int>(seed % 3);
    options.tasks = 4 + static_cast<int>(seed % 3);
    options.road_map = seed % 2 == 1;
    options.seed = 100 + seed;
    const Scenario s = small_instance(options);
    const OptimumResult result = clairvoyant_optimum(s);
    ASSERT_TRUE(result.proven) << s.name;
    expect_feasible(s, result);
    for (const std::string& policy : policies) {
      SimulationOptions run;
      run.policy = policy;
      const SimulationResult sim = simulate(s, run);
      double sum = 0;
      for (const TaskOutcome& task : sim.tasks) {
        ASSERT_TRUE(task.done) << s.name << " under " << policy << ": " << task.id;
        sum += task.completion - task.release;
      }
      EXPECT_LE(result.sum_completion, sum + kEps) << s.name << " under " << policy;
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
