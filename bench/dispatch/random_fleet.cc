#include "random_fleet.h"

#include <cmath>
#include <random>
#include <string>

namespace fleetplan::dispatcher::bench {
namespace {

constexpr double kSpeed = 8;         // units per minute
constexpr double kMeanDuration = 5;  // minutes per action
constexpr double kPriceBase = 150;   // eq. 9: c * price_base well above typical distances

double map_side(int robots) {
  return 20 * std::sqrt(static_cast<double>(robots));
}

Location at(double x, double y) {
  Location location;
  location.point = {x, y};
  return location;
}

}  // namespace

Scenario random_fleet(const RandomFleetOptions& options) {
  std::mt19937_64 rng(options.seed);
  const double side = map_side(options.robots);
  std::uniform_real_distribution<double> coordinate(0, side);
  std::uniform_real_distribution<double> unit(0, 1);
  std::exponential_distribution<double> duration(1 / kMeanDuration);

  Scenario scenario;
  scenario.name = "random-" + std::to_string(options.robots) + "x" + std::to_string(options.tasks);
  std::vector<Point> stations;
  for (int r = 0; r < options.robots; ++r) {
    Robot robot;
    robot.name = "r" + std::to_string(r);
    robot.start = at(coordinate(rng), coordinate(rng));
    const double kind = unit(rng);
    if (kind < 0.5) {
      robot.type = "mobile";
      robot.capabilities = {{"move", 0.5 + 0.5 * unit(rng)}};
      robot.speed = kSpeed;
    } else if (kind < 0.75) {
      robot.type = "mobile-manipulator";
      robot.capabilities = {{"move", 0.5 + 0.5 * unit(rng)}, {"pick", 0.5 + 0.5 * unit(rng)}};
      robot.speed = kSpeed;
    } else {
      robot.type = "manipulator";
      robot.capabilities = {{"pick", 0.7 + 0.3 * unit(rng)}};
      robot.speed = 0;
      robot.reach = 3;
      stations.push_back(robot.start.point);
    }
    scenario.robots.push_back(robot);
  }
  // Capacity: each action costs its duration plus a trip of about a third of the map side.
  const double mean_action = kMeanDuration + side / 3 / kSpeed;
  const double actions_per_task = 1.5;
  const double rate = options.load * options.robots / (mean_action * actions_per_task);
  std::exponential_distribution<double> gap(rate);
  double release = 0;
  for (int t = 0; t < options.tasks; ++t) {
    release += gap(rng);
    Task task;
    task.id = "t" + std::to_string(t);
    task.release = release;
    task.priority = unit(rng) < 0.1 ? Priority::kEmergency : Priority::kNormal;
    task.price_base = kPriceBase;
    Action move;
    move.name = "move";
    move.capability = "move";
    move.location = at(coordinate(rng), coordinate(rng));
    move.duration = duration(rng);
    if (unit(rng) < 0.5) {
      Action pick;
      pick.name = "pick";
      pick.capability = "pick";
      if (!stations.empty() && unit(rng) < 0.5) {
        const Point& station =
            stations[std::uniform_int_distribution<std::size_t>(0, stations.size() - 1)(rng)];
        pick.location = at(station.x + 1, station.y);
      } else {
        pick.location = at(coordinate(rng), coordinate(rng));
      }
      pick.duration = duration(rng);
      move.location = at(pick.location.point.x + 1, pick.location.point.y + 1);  // load beside it
      task.graph.actions = {pick, move};
      task.graph.edges = {{0, 1}};
    } else {
      task.graph.actions = {move};
    }
    scenario.tasks.push_back(std::move(task));
  }
  return scenario;
}

Eigen::MatrixXd random_round_values(int robots, int actions, std::uint64_t seed, double side) {
  std::mt19937_64 rng(seed);
  if (side <= 0) side = map_side(std::max(robots, actions));
  std::uniform_real_distribution<double> coordinate(0, side);
  std::uniform_real_distribution<double> suitability(0.5, 1);
  std::vector<Point> robot_at(robots), action_at(actions);
  for (Point& p : robot_at) p = {coordinate(rng), coordinate(rng)};
  for (Point& p : action_at) p = {coordinate(rng), coordinate(rng)};
  Eigen::MatrixXd values(robots, actions);
  for (int i = 0; i < robots; ++i) {
    for (int j = 0; j < actions; ++j) {
      values(i, j) = suitability(rng) * kPriceBase - euclidean(robot_at[i], action_at[j]);
    }
  }
  return values;
}

}  // namespace fleetplan::dispatcher::bench
