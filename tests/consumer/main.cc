// A user of the installed fleetplan package: plans the bundled fetch task with the planner API,
// turns the plan into a task for the fleet, and dispatches it live on two robots, playing the
// robots itself (every trip takes 1 minute, every action its duration).
#include <spdlog/spdlog.h>

#include <deque>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "dispatcher/live/live_dispatcher.h"
#include "planner/api/solve.h"

namespace fp = fleetplan;

int main() {
  spdlog::set_level(spdlog::level::warn);  // the planner logs its progress at info
  const std::string dir = CONSUMER_DATA_DIR;
  const fp::planner::Solution plan =
      fp::planner::solve_files(dir + "/fetch-domain.pddl", dir + "/fetch-problem.pddl");
  std::cout << "plan (" << plan.steps.size() << " steps, cost " << plan.cost << "):\n";
  for (const std::string& step : plan.steps) std::cout << "  " << step << "\n";

  // Each step becomes an action: its capability is the schema name, its place the step's last
  // argument; the steps stay in plan order and one robot does them all (one binding group).
  const std::map<std::string, fp::dispatcher::Point> places = {
      {"dock", {0, 0}}, {"shelf", {4, 3}}, {"bench", {8, 0}}};
  fp::dispatcher::Task task;
  task.id = "fetch";
  for (const std::string& step : plan.steps) {
    std::istringstream words(step.substr(1, step.size() - 2));
    std::string schema, arg, last;
    words >> schema;
    while (words >> arg) last = arg;
    fp::dispatcher::Action action;
    action.name = std::to_string(task.graph.actions.size()) + "-" + schema;
    action.capability = schema;
    action.location.point = places.at(last);
    action.duration = 0.5;
    action.binding_group = "robot";
    if (!task.graph.actions.empty()) {
      const int n = static_cast<int>(task.graph.actions.size());
      task.graph.edges.emplace_back(n - 1, n);
    }
    task.graph.actions.push_back(action);
  }

  fp::dispatcher::Scenario fleet;
  for (const auto& [name, x] : {std::pair{"near", 1.0}, std::pair{"far", 20.0}}) {
    fp::dispatcher::Robot robot;
    robot.name = name;
    robot.capabilities = {{"move", 1.0}, {"pick", 0.9}, {"drop", 0.9}};
    robot.start.point = {x, 0};
    robot.speed = 10;
    fleet.robots.push_back(robot);
  }
  fp::dispatcher::LiveDispatcher live(fleet);
  live.release_task(task);

  // The robots' side: arrive one minute after a goto, finish an action after its duration.
  std::deque<fp::dispatcher::Command> inbox;
  auto collect = [&] {
    for (auto& c : live.take_commands()) {
      std::cout << "  t=" << live.now() << " " << fp::dispatcher::to_string(c.kind) << " "
                << c.robot << " " << c.task << "/" << c.action << "\n";
      inbox.push_back(std::move(c));
    }
  };
  std::cout << "dispatch:\n";
  collect();
  while (!inbox.empty()) {
    const fp::dispatcher::Command c = inbox.front();
    inbox.pop_front();
    if (c.kind == fp::dispatcher::CommandKind::kGoto) {
      live.advance_to(live.now() + 1);
      live.arrived(c.robot);
    } else if (c.kind == fp::dispatcher::CommandKind::kStart) {
      live.advance_to(live.now() + c.remaining);
      live.finished(c.robot);
    }
    collect();
  }
  const fp::dispatcher::SimulationResult result = live.finish();
  std::cout << "tasks done: " << result.metrics.tasks_done << "/" << result.metrics.tasks_total
            << ", total wait " << result.metrics.total_wait << " min\n";
  for (const auto& outcome : result.actions) {
    if (!outcome.done) return 1;
    if (outcome.robot != "near") return 1;  // the nearer robot should have taken the group
  }
  return result.metrics.tasks_done == 1 ? 0 : 1;
}
