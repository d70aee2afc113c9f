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

RoundProblem random_timed_round(int robots, int actions, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double side = map_side(std::max(robots, actions));
  std::uniform_real_distribution<double> coordinate(0, side);
  std::uniform_real_distribution<double> unit(0, 1);
  std::exponential_distribution<double> duration(1 / kMeanDuration);
  RoundProblem problem;
  problem.time = 100;
  problem.epsilon = 1.0 / (robots + 1);
  std::vector<Point> robot_at(robots), action_at(actions);
  for (Point& p : robot_at) p = {coordinate(rng), coordinate(rng)};
  for (Point& p : action_at) p = {coordinate(rng), coordinate(rng)};
  for (int i = 0; i < robots; ++i) {
    Candidate robot;
    robot.robot = i;
    const double kind = unit(rng);
    if (kind < 0.2) {
      robot.prospective = true;
      robot.holds_any = true;
      robot.free_at = problem.time + 15 * unit(rng);
    } else {
      robot.free_at = problem.time;
      if (kind < 0.3) {  // waiting at held work: a win puts it off
        robot.holds_any = true;
        robot.displaces = true;
        robot.displaced_task.release = problem.time - 20 * unit(rng);
        robot.displaced_completion = problem.time + 5 + 10 * unit(rng);
      }
    }
    problem.robots.push_back(robot);
  }
  for (int j = 0; j < actions; ++j) {
    OfferedAction action;
    action.id = j;
    action.emergency = unit(rng) < 0.1;
    action.priority = action.emergency ? 2 : 1;
    action.price_base = kPriceBase;
    action.task.emergency = action.emergency;
    action.task.release = problem.time - 30 * unit(rng);
    if (unit(rng) < 0.5) action.task.deadline = problem.time + 10 + 50 * unit(rng);
    action.ready = unit(rng) < 0.25 ? problem.time + 10 * unit(rng) : problem.time;
    action.tail = 10 * unit(rng);
    problem.actions.push_back(action);
  }
  problem.suitability.resize(robots, actions);
  problem.distance.resize(robots, actions);
  problem.arrival.resize(robots, actions);
  problem.span.resize(robots, actions);
  problem.delay.setZero(robots, actions);
  std::vector<double> durations(actions);
  for (double& d : durations) d = duration(rng);
  for (int i = 0; i < robots; ++i) {
    for (int j = 0; j < actions; ++j) {
      const double d = euclidean(robot_at[i], action_at[j]);
      problem.suitability(i, j) = 0.5 + 0.5 * unit(rng);
      problem.distance(i, j) = d;
      problem.arrival(i, j) = problem.robots[i].free_at + d / kSpeed;
      problem.span(i, j) = durations[j];
      if (problem.robots[i].displaces) problem.delay(i, j) = 2 * d / kSpeed + durations[j];
    }
  }
  return problem;
}

}  // namespace fleetplan::dispatcher::bench
