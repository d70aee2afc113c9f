#include "workload.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>

#include "lower_bound.h"

namespace fleetplan::dispatcher::bench {
namespace {

// Mean distance between two uniform random points of the unit square.
constexpr double kMeanUnitSquareDistance = 0.5214;

// Uniform and exponential draws from std::mt19937_64, the same on every standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double uniform(const Interval& i) { return uniform(i.min, i.max); }
  int integer(int lo, int hi) {  // [lo, hi]
    const int n = hi - lo + 1;
    return lo + std::min(n - 1, static_cast<int>(unit() * n));
  }
  double exponential(double rate) { return -std::log1p(-unit()) / rate; }
  bool chance(double p) { return unit() < p; }

 private:
  std::mt19937_64 engine_;
};

// FNV-1a: a stable hash of the family's name for the seed (std::hash may differ by library).
std::uint64_t name_hash(const std::string& name) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

Map grid_road_map(double side, int lines) {
  lines = std::max(lines, 2);
  const double spacing = side / (lines - 1);
  std::vector<Waypoint> waypoints;
  for (int row = 0; row < lines; ++row) {
    for (int col = 0; col < lines; ++col) {
      waypoints.push_back({fmt::format("w{}_{}", row, col), {col * spacing, row * spacing}});
    }
  }
  const auto index = [lines](int row, int col) { return row * lines + col; };
  std::vector<RoadEdge> edges;
  for (int row = 0; row < lines; ++row) {
    for (int col = 0; col < lines; ++col) {
      if (col + 1 < lines) edges.push_back({index(row, col), index(row, col + 1)});  // the lane
      const bool cross_aisle = col % 3 == 0 || col == lines - 1;
      if (cross_aisle && row + 1 < lines) edges.push_back({index(row, col), index(row + 1, col)});
    }
  }
  return Map(std::move(waypoints), std::move(edges));
}

Location waypoint_location(const Map& map, int w) {
  return {map.waypoints()[w].name, map.waypoints()[w].point, w};
}

class Generator {
 public:
  Generator(const WorkloadFamily& family, std::uint64_t seed)
      : family_(family), random_(seed ^ name_hash(family.name)) {}

  Scenario run(std::uint64_t seed) {
    scenario_.name = fmt::format("{}-{}", family_.name, seed);
    scenario_.description = family_.description;
    scenario_.seed = seed;
    if (family_.road_map) scenario_.map = grid_road_map(family_.side, family_.road_lines);
    make_fleet();
    make_tasks();
    return std::move(scenario_);
  }

 private:
  Location random_place() {
    if (scenario_.map.is_road_map()) {
      const int n = static_cast<int>(scenario_.map.waypoints().size());
      return waypoint_location(scenario_.map, random_.integer(0, n - 1));
    }
    Location location;
    location.point = {random_.uniform(0, family_.side), random_.uniform(0, family_.side)};
    return location;
  }

  // A place within `reach` of the station: a waypoint within reach (the station's own at least),
  // or a point at most 0.8 reach away, kept on the map (which only brings it closer).
  Location near(const Location& station, double reach) {
    if (scenario_.map.is_road_map()) {
      std::vector<int> within;
      const auto& waypoints = scenario_.map.waypoints();
      for (int w = 0; w < static_cast<int>(waypoints.size()); ++w) {
        if (euclidean(waypoints[w].point, station.point) <= reach) within.push_back(w);
      }
      return waypoint_location(scenario_.map,
                               within[random_.integer(0, static_cast<int>(within.size()) - 1)]);
    }
    const double angle = random_.uniform(0, 2 * std::numbers::pi);
    const double radius = random_.uniform(0, 0.8 * reach);
    Location location;
    location.point = {std::clamp(station.point.x + radius * std::cos(angle), 0.0, family_.side),
                      std::clamp(station.point.y + radius * std::sin(angle), 0.0, family_.side)};
    return location;
  }

  void make_fleet() {
    const int n = random_.integer(family_.robots_min, family_.robots_max);
    const RobotMix& mix = family_.mix;
    const double total = mix.arms + mix.mobiles + mix.humanoids;
    int arms = static_cast<int>(std::lround(n * mix.arms / total));
    int humanoids = static_cast<int>(std::lround(n * mix.humanoids / total));
    arms = std::min(arms, n);
    humanoids = std::min(humanoids, n - arms);
    if (n == 1) {
      arms = 0;
      humanoids = 1;  // alone, a humanoid can pick and carry
    } else if (n - arms - humanoids == 0) {
      (arms >= humanoids ? arms : humanoids) -= 1;  // a mobile robot for move and carrying
    }
    if (n > 1 && arms + humanoids == 0) {
      humanoids = 1;  // somebody who can pick
    }
    const int mobiles = n - arms - humanoids;
    const double reach = family_.side / 20;
    for (int i = 0; i < arms; ++i) {
      Robot robot;
      robot.name = fmt::format("arm{}", i);
      robot.type = "arm";
      robot.capabilities = {{"pick", random_.uniform(0.8, 1.0)}};
      robot.start = random_place();
      robot.speed = 0;
      robot.reach = reach;
      stations_.push_back(scenario_.robots.size());
      scenario_.robots.push_back(std::move(robot));
    }
    for (int i = 0; i < mobiles; ++i) {
      Robot robot;
      robot.name = fmt::format("mobile{}", i);
      robot.type = "mobile";
      robot.capabilities = {{"carry", random_.uniform(0.7, 1.0)}};
      if (i == 0 || random_.chance(0.5)) robot.capabilities["move"] = random_.uniform(0.7, 1.0);
      robot.start = random_place();
      robot.speed = family_.side / random_.uniform(5, 10);  // crosses the map in 5-10 minutes
      scenario_.robots.push_back(std::move(robot));
    }
    for (int i = 0; i < humanoids; ++i) {
      Robot robot;
      robot.name = fmt::format("humanoid{}", i);
      robot.type = "humanoid";
      robot.capabilities = {{"pick", random_.uniform(0.4, 0.7)},
                            {"carry", random_.uniform(0.4, 0.7)},
                            {"inspect", random_.uniform(0.4, 0.7)}};
      robot.start = random_place();
      robot.speed = family_.side / random_.uniform(10, 15);
      scenario_.robots.push_back(std::move(robot));
    }
    has_humanoids_ = humanoids > 0;
    has_mover_ = mobiles > 0;
  }

  // Mean distance between two random places of the map.
  double mean_distance() const {
    if (!scenario_.map.is_road_map()) return kMeanUnitSquareDistance * family_.side;
    const auto& waypoints = scenario_.map.waypoints();
    const int n = static_cast<int>(waypoints.size());
    double sum = 0;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        sum += scenario_.map.distance(waypoint_location(scenario_.map, a),
                                      waypoint_location(scenario_.map, b));
      }
    }
    return sum / (static_cast<double>(n) * n);
  }

  // Tasks per minute at `load` of the moving robots' capacity (see the header).
  double release_rate(double single_share, double station_share) const {
    double movers = 0, minutes_per_unit = 0;
    for (const Robot& robot : scenario_.robots) {
      if (robot.is_fixed()) continue;
      movers += 1;
      minutes_per_unit += 1 / robot.speed;
    }
    const double trip = mean_distance() * minutes_per_unit / movers;
    const double pick_carry = kLoad + kUnload + 2 * trip + (1 - station_share) * (kPick + trip);
    const double single = kSingle + trip;
    const double work = (1 - single_share) * pick_carry + single_share * single;
    return family_.load * movers / work;
  }

  void make_tasks() {
    const int n_robots = static_cast<int>(scenario_.robots.size());
    const int n_tasks = std::max(
        1, static_cast<int>(std::lround(n_robots * random_.uniform(family_.tasks_per_robot))));
    std::vector<std::string> singles;
    if (has_mover_) singles.push_back("move");
    if (has_humanoids_) singles.push_back("inspect");
    const double single_share = singles.empty() ? 0 : family_.single_fraction;
    const double station_share =
        stations_.empty() ? 0 : (has_humanoids_ ? family_.station_fraction : 1);
    const double rate = release_rate(single_share, station_share);
    double release = 0;
    for (int t = 0; t < n_tasks; ++t) {
      release += random_.exponential(rate);
      Task task;
      task.id = fmt::format("t{}", t);
      task.release = release;
      if (random_.chance(family_.emergency_fraction)) task.priority = Priority::kEmergency;
      if (family_.deadline) task.deadline = release + random_.uniform(*family_.deadline);
      if (random_.chance(single_share)) {
        Action action;
        action.capability = singles[random_.integer(0, static_cast<int>(singles.size()) - 1)];
        action.name = action.capability;
        action.location = random_place();
        action.duration =
            action.capability == "move" ? random_.uniform(1, 3) : random_.uniform(2, 5);
        task.description = action.capability;
        task.graph.actions = {std::move(action)};
      } else {
        task.description = "pick and carry";
        task.graph.actions = pick_and_carry(station_share);
        task.graph.edges = {{0, 1}, {1, 2}};
      }
      scenario_.tasks.push_back(std::move(task));
    }
  }

  std::vector<Action> pick_and_carry(double station_share) {
    Action pick;
    pick.name = "pick";
    pick.capability = "pick";
    if (random_.chance(station_share)) {
      const Robot& arm =
          scenario_.robots[stations_[random_.integer(0, static_cast<int>(stations_.size()) - 1)]];
      pick.location = near(arm.start, arm.reach);
    } else {
      pick.location = random_place();  // a humanoid's job
    }
    pick.duration = random_.uniform(1, 3);
    Action load;
    load.name = "load";
    load.capability = "carry";
    load.location = pick.location;
    load.duration = random_.uniform(1, 2);
    load.binding_group = "carrier";
    Action unload;
    unload.name = "unload";
    unload.capability = "carry";
    unload.location = random_place();
    unload.duration = random_.uniform(1, 2);
    unload.binding_group = "carrier";
    return {std::move(pick), std::move(load), std::move(unload)};
  }

  // Mean durations of the draws above, for the capacity estimate.
  static constexpr double kPick = 2, kLoad = 1.5, kUnload = 1.5, kSingle = 2.75;

  const WorkloadFamily& family_;
  Random random_;
  Scenario scenario_;
  std::vector<std::size_t> stations_;  // the arms' indices in scenario_.robots
  bool has_humanoids_ = false;
  bool has_mover_ = false;
};

WorkloadFamily variant(const WorkloadFamily& base, std::string name, std::string description) {
  WorkloadFamily family = base;
  family.name = std::move(name);
  family.description = std::move(description);
  return family;
}

}  // namespace

std::vector<WorkloadFamily> workload_families() {
  WorkloadFamily base;
  base.name = "base";
  base.description =
      "16-24 robots, 10 tasks per robot, 60 x 60 Euclidean, load 0.7, 15% emergencies, deadlines "
      "20-60 min";
  std::vector<WorkloadFamily> families{base};
  auto add = [&](std::string name, std::string description, auto change) {
    WorkloadFamily family = variant(base, std::move(name), std::move(description));
    change(family);
    families.push_back(std::move(family));
  };
  add("light", "load 0.4", [](WorkloadFamily& f) { f.load = 0.4; });
  add("heavy", "load 1.0", [](WorkloadFamily& f) { f.load = 1.0; });
  add("few-emergencies", "2% emergencies", [](WorkloadFamily& f) { f.emergency_fraction = 0.02; });
  add("many-emergencies", "40% emergencies", [](WorkloadFamily& f) { f.emergency_fraction = 0.4; });
  add("tight-deadlines", "deadlines 10-25 min after release", [](WorkloadFamily& f) {
    f.deadline = Interval{10, 25};
  });
  add("loose-deadlines", "deadlines 60-180 min after release", [](WorkloadFamily& f) {
    f.deadline = Interval{60, 180};
  });
  add("small-map", "10 x 10 map", [](WorkloadFamily& f) { f.side = 10; });
  add("large-map", "300 x 300 map", [](WorkloadFamily& f) { f.side = 300; });
  add("road-map", "60 x 60 warehouse road map (13 x 13 waypoints)",
      [](WorkloadFamily& f) { f.road_map = true; });
  add("large-road-map", "300 x 300 warehouse road map (25 x 25 waypoints)", [](WorkloadFamily& f) {
    f.side = 300;
    f.road_map = true;
    f.road_lines = 25;
  });
  add("small-fleet", "6 robots, 72 tasks", [](WorkloadFamily& f) {
    f.robots_min = f.robots_max = 6;
    f.tasks_per_robot = {12, 12};
  });
  add("large-fleet", "200 robots, 1000 tasks", [](WorkloadFamily& f) {
    f.robots_min = f.robots_max = 200;
    f.tasks_per_robot = {5, 5};
  });
  add("tiny", "2-4 robots, 4-8 tasks, no emergencies, 10 x 10 map", [](WorkloadFamily& f) {
    f.robots_min = 2;
    f.robots_max = 4;
    f.tasks_per_robot = {2, 2};
    f.emergency_fraction = 0;
    f.side = 10;
  });
  return families;
}

WorkloadFamily find_workload_family(const std::string& name) {
  std::vector<std::string> known;
  for (const WorkloadFamily& family : workload_families()) {
    if (family.name == name) return family;
    known.push_back(family.name);
  }
  throw std::invalid_argument(
      fmt::format("unknown workload family '{}' (known: {})", name, fmt::join(known, ", ")));
}

Scenario make_workload(const WorkloadFamily& family, std::uint64_t seed) {
  return Generator(family, seed).run(seed);
}

std::string infeasibility(const Scenario& scenario, const Task& task) {
  for (const std::vector<int>& unit : binding_units(task.graph)) {
    const bool somebody =
        std::any_of(scenario.robots.begin(), scenario.robots.end(),
                    [&](const Robot& robot) { return can_do_all(scenario, robot, task, unit); });
    if (somebody) continue;
    std::vector<std::string> names;
    for (int a : unit) names.push_back(task.graph.actions[a].name);
    return fmt::format("task {}: no robot can do {}", task.id, fmt::join(names, " + "));
  }
  return "";
}

}  // namespace fleetplan::dispatcher::bench
