// The workload families of bench_workload: deterministic per seed, every task feasible, places
// on the road map, and every task done when simulated under greedy.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "bench/workload/workload.h"
#include "dispatcher/sim/simulator.h"
#include "tests/bench/workload/family_param.h"

namespace fleetplan::dispatcher::bench {
namespace {

constexpr std::uint64_t kSeeds = 3;

// Every field the generator sets, as text: two scenarios print the same iff they are equal.
std::string dump(const Scenario& s) {
  std::ostringstream out;
  const auto place = [](const Location& l) {
    return fmt::format("{}@({:.17g},{:.17g})#{}", l.name, l.point.x, l.point.y, l.waypoint);
  };
  out << s.name << ' ' << s.seed << ' ' << s.map.waypoints().size() << '\n';
  for (const Robot& r : s.robots) {
    out << r.name << ' ' << r.type << ' ' << place(r.start)
        << fmt::format(" {:.17g} {:.17g}", r.speed, r.reach);
    for (const auto& [cap, c] : r.capabilities) out << fmt::format(" {}={:.17g}", cap, c);
    out << '\n';
  }
  for (const Task& t : s.tasks) {
    out << fmt::format("{} {:.17g} {:.17g} {} {}", t.id, t.release, t.deadline,
                       static_cast<int>(t.priority), t.price_base);
    for (const Action& a : t.graph.actions) {
      out << fmt::format(" [{} {} {} {:.17g} {}]", a.name, a.capability, place(a.location),
                         a.duration, a.binding_group);
    }
    for (const auto& [from, to] : t.graph.edges) out << fmt::format(" {}->{}", from, to);
    out << '\n';
  }
  return out.str();
}

TEST(WorkloadFamilies, AreTheNamedOnes) {
  std::set<std::string> names;
  for (const WorkloadFamily& f : workload_families()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
  }
  for (const char* name : {"light", "heavy", "few-emergencies", "many-emergencies",
                           "tight-deadlines", "loose-deadlines", "small-map", "large-map",
                           "road-map", "large-road-map", "small-fleet", "large-fleet", "tiny"}) {
    EXPECT_TRUE(names.count(name)) << name;
  }
  EXPECT_EQ(find_workload_family("tiny").name, "tiny");
  EXPECT_THROW(find_workload_family("nope"), std::invalid_argument);
}

class Family : public ::testing::TestWithParam<WorkloadFamily> {};

TEST_P(Family, IsDeterministicPerSeed) {
  const WorkloadFamily& family = GetParam();
  std::set<std::string> seen;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const std::string first = dump(make_workload(family, seed));
    EXPECT_EQ(first, dump(make_workload(family, seed))) << "seed " << seed;
    EXPECT_TRUE(seen.insert(first).second) << "seed " << seed << " repeats an earlier seed";
  }
}

TEST_P(Family, ScenariosAreValidAndFeasible) {
  const WorkloadFamily& family = GetParam();
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(fmt::format("{} seed {}", family.name, seed));
    const Scenario s = make_workload(family, seed);
    EXPECT_EQ(s.seed, seed);
    ASSERT_GE(static_cast<int>(s.robots.size()), family.robots_min);
    ASSERT_LE(static_cast<int>(s.robots.size()), family.robots_max);
    if (family.name == "tiny") {
      EXPECT_GE(s.tasks.size(), 4u);
      EXPECT_LE(s.tasks.size(), 8u);
    } else {
      EXPECT_GE(s.tasks.size(), 36u);  // a few dozen
    }
    EXPECT_EQ(s.map.is_road_map(), family.road_map);
    const auto on_map = [&](const Location& l) {
      if (!s.map.is_road_map()) {
        return l.waypoint == -1 && l.point.x >= 0 && l.point.x <= family.side && l.point.y >= 0 &&
               l.point.y <= family.side;
      }
      const auto& w = s.map.waypoints();
      return l.waypoint >= 0 && l.waypoint < static_cast<int>(w.size()) &&
             w[l.waypoint].name == l.name && w[l.waypoint].point == l.point;
    };
    std::set<std::string> robots;
    for (const Robot& r : s.robots) {
      EXPECT_TRUE(robots.insert(r.name).second) << r.name;
      EXPECT_TRUE(on_map(r.start)) << r.name;
      for (const auto& [cap, c] : r.capabilities) {
        EXPECT_GT(c, 0) << r.name;
        EXPECT_LE(c, 1) << r.name;
      }
      if (r.is_fixed()) {
        EXPECT_GT(r.reach, 0) << r.name;
      } else {
        const double crossing = family.side / r.speed;  // minutes to cross the map
        EXPECT_GE(crossing, 5 - 1e-9) << r.name;
        EXPECT_LE(crossing, 15 + 1e-9) << r.name;
      }
    }
    if (s.map.is_road_map()) {  // connected: every waypoint reachable from the first
      const Location first{s.map.waypoints()[0].name, s.map.waypoints()[0].point, 0};
      for (int w = 0; w < static_cast<int>(s.map.waypoints().size()); ++w) {
        const Location to{s.map.waypoints()[w].name, s.map.waypoints()[w].point, w};
        EXPECT_TRUE(std::isfinite(s.map.distance(first, to))) << s.map.waypoints()[w].name;
      }
    }
    std::set<std::string> ids;
    int emergencies = 0;
    for (std::size_t t = 0; t < s.tasks.size(); ++t) {
      const Task& task = s.tasks[t];
      EXPECT_TRUE(ids.insert(task.id).second) << task.id;
      if (t > 0) {
        EXPECT_LE(s.tasks[t - 1].release, task.release) << task.id;
      }
      EXPECT_GE(task.release, 0);
      EXPECT_EQ(task.price_base, 10) << task.id;
      emergencies += task.is_emergency();
      if (family.deadline) {
        EXPECT_GE(task.deadline - task.release, family.deadline->min - 1e-9) << task.id;
        EXPECT_LE(task.deadline - task.release, family.deadline->max + 1e-9) << task.id;
      } else {
        EXPECT_EQ(task.deadline, kNoDeadline) << task.id;
      }
      EXPECT_NO_THROW(task.graph.validate()) << task.id;
      EXPECT_FALSE(task.graph.actions.empty()) << task.id;
      for (const Action& a : task.graph.actions) {
        EXPECT_TRUE(on_map(a.location)) << task.id << "/" << a.name;
        EXPECT_GT(a.duration, 0) << task.id << "/" << a.name;
      }
      EXPECT_EQ(infeasibility(s, task), "");
    }
    if (family.emergency_fraction == 0) {
      EXPECT_EQ(emergencies, 0);
    }
  }
}

// The simulator agrees: greedy (nearest free capable robot, whatever the value) gets every
// task done, and no action is reported unassignable.
TEST_P(Family, GreedyDoesEveryTask) {
  const WorkloadFamily& family = GetParam();
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const Scenario s = make_workload(family, seed);
    SimulationOptions options;
    options.policy = "greedy";
    const SimulationResult result = simulate(s, options);
    for (const Event& e : result.events) {
      EXPECT_NE(e.kind, EventKind::kActionUnassignable)
          << family.name << " seed " << seed << ": " << e.task << "/" << e.action << ": "
          << e.detail;
    }
    EXPECT_EQ(result.metrics.tasks_done, static_cast<int>(s.tasks.size()))
        << family.name << " seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Workload, Family, ::testing::ValuesIn(workload_families()), family_name);

}  // namespace
}  // namespace fleetplan::dispatcher::bench
