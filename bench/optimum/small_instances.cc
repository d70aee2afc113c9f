#include "bench/optimum/small_instances.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace fleetplan::dispatcher::bench {
namespace {

constexpr int kGrid = 4;  // road map: kGrid x kGrid waypoints

class Draw {
 public:
  explicit Draw(std::uint64_t seed)
      : engine_(seed * 0x9E3779B97F4A7C15ULL + 0x6A09E667F3BCC909ULL) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  int below(int n) { return std::min(n - 1, static_cast<int>(uniform(0, n))); }
  bool chance(double p) { return uniform(0, 1) < p; }

 private:
  std::mt19937_64 engine_;
};

double round1(double v) {
  return std::round(v * 10) / 10;
}

enum class Kind { kMobile, kArm, kHumanoid };

}  // namespace

Scenario small_instance(const SmallInstanceOptions& options) {
  Draw draw(options.seed);
  Scenario scenario;
  scenario.name = fmt::format("small-{}x{}{}-{}", options.robots, options.tasks,
                              options.road_map ? "-road" : "", options.seed);
  scenario.seed = options.seed;
  const double side = options.side;

  std::vector<Waypoint> waypoints;
  if (options.road_map) {
    std::vector<RoadEdge> edges;
    const double step = side / (kGrid - 1);
    for (int row = 0; row < kGrid; ++row) {
      for (int col = 0; col < kGrid; ++col) {
        waypoints.push_back(
            Waypoint{fmt::format("w{}{}", row, col), Point{col * step, row * step}});
        const int id = row * kGrid + col;
        if (col > 0) edges.push_back(RoadEdge{id - 1, id, -1});
        if (row > 0 && (col == 0 || col == kGrid - 1))
          edges.push_back(RoadEdge{id - kGrid, id, -1});
      }
    }
    scenario.map = Map(waypoints, edges);
  }
  const auto place = [&]() {
    Location location;
    if (options.road_map) {
      const int w = draw.below(static_cast<int>(waypoints.size()));
      location.name = waypoints[w].name;
      location.point = waypoints[w].point;
      location.waypoint = w;
    } else {
      location.point = Point{round1(draw.uniform(0, side)), round1(draw.uniform(0, side))};
    }
    return location;
  };

  // The fleet.
  std::vector<int> arms;
  bool humanoids = false;
  for (int i = 0; i < options.robots; ++i) {
    Kind kind = Kind::kMobile;
    if (i == 1) {
      kind = draw.chance(0.5) ? Kind::kArm : Kind::kHumanoid;
    } else if (i > 1) {
      const double u = draw.uniform(0, 1);
      kind = u < 0.4 ? Kind::kMobile : u < 0.7 ? Kind::kArm : Kind::kHumanoid;
    }
    Robot robot;
    robot.start = place();
    switch (kind) {
      case Kind::kMobile:
        robot.name = fmt::format("mobile{}", i);
        robot.type = "mobile";
        robot.capabilities = {{"carry", 1.0}};
        robot.speed = round1(side / draw.uniform(4, 8));
        break;
      case Kind::kArm:
        robot.name = fmt::format("arm{}", i);
        robot.type = "manipulator";
        robot.capabilities = {{"pick", 1.0}};
        robot.speed = 0;
        robot.reach = side / 10;
        arms.push_back(i);
        break;
      case Kind::kHumanoid:
        robot.name = fmt::format("humanoid{}", i);
        robot.type = "humanoid";
        robot.capabilities = {{"pick", 0.7}, {"carry", 0.6}};
        robot.speed = round1(side / draw.uniform(8, 12));
        humanoids = true;
        break;
    }
    scenario.robots.push_back(std::move(robot));
  }
  const auto pick_place = [&]() {
    if (!arms.empty() && (!humanoids || draw.chance(0.6))) {
      return scenario.robots[arms[draw.below(static_cast<int>(arms.size()))]].start;
    }
    return place();
  };
  const auto action = [&](const char* name, const char* capability, const Location& where,
                          double lo, double hi, const char* group) {
    Action a;
    a.name = name;
    a.capability = capability;
    a.location = where;
    a.duration = round1(draw.uniform(lo, hi));
    a.binding_group = group;
    return a;
  };

  // The tasks.
  const double span = options.release_span >= 0 ? options.release_span : 2.0 * options.tasks;
  std::vector<double> releases;
  for (int j = 0; j < options.tasks; ++j) releases.push_back(round1(draw.uniform(0, span)));
  std::sort(releases.begin(), releases.end());
  for (int j = 0; j < options.tasks; ++j) {
    Task task;
    task.id = fmt::format("t{}", j);
    task.release = releases[j];
    task.price_base = options.price_base;
    if (!draw.chance(options.single_fraction)) {
      const Location at = pick_place();
      task.description = "pick and carry";
      task.graph.actions = {action("pick", "pick", at, 1, 3, ""),
                            action("load", "carry", at, 0.5, 1.5, "carrier"),
                            action("unload", "carry", place(), 0.5, 1.5, "carrier")};
      task.graph.edges = {{0, 1}, {1, 2}};
    } else if (draw.chance(0.5)) {
      task.description = "carry";
      task.graph.actions = {action("move", "carry", place(), 1, 3, "")};
    } else {
      task.description = "pick";
      task.graph.actions = {action("pick", "pick", pick_place(), 1, 3, "")};
    }
    scenario.tasks.push_back(std::move(task));
  }
  return scenario;
}

}  // namespace fleetplan::dispatcher::bench
