// Scenario values built in code for the simulator tests (the YAML reader is io/'s).
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dispatcher/model/scenario.h"
#include "dispatcher/sim/simulator.h"

namespace fleetplan::dispatcher::testing {

inline Location at(double x, double y) {
  Location location;
  location.point = {x, y};
  return location;
}

inline Robot mobile(const std::string& name, double x, double y, double speed = 1,
                    std::map<std::string, double> capabilities = {{"move", 1.0}}) {
  Robot robot;
  robot.name = name;
  robot.type = "mobile";
  robot.capabilities = std::move(capabilities);
  robot.start = at(x, y);
  robot.speed = speed;
  return robot;
}

inline Robot arm(const std::string& name, double x, double y, double reach = 1.5,
                 std::map<std::string, double> capabilities = {{"pick", 1.0}}) {
  Robot robot;
  robot.name = name;
  robot.type = "manipulator";
  robot.capabilities = std::move(capabilities);
  robot.start = at(x, y);
  robot.speed = 0;
  robot.reach = reach;
  return robot;
}

inline Action act(const std::string& name, const std::string& capability, double x, double y,
                  double duration, const std::string& group = "") {
  Action action;
  action.name = name;
  action.capability = capability;
  action.location = at(x, y);
  action.duration = duration;
  action.binding_group = group;
  return action;
}

inline Task task(const std::string& id, double release, std::vector<Action> actions,
                 std::vector<std::pair<int, int>> edges = {}, bool emergency = false,
                 double price_base = 10) {
  Task result;
  result.id = id;
  result.release = release;
  result.priority = emergency ? Priority::kEmergency : Priority::kNormal;
  result.price_base = price_base;
  result.graph.actions = std::move(actions);
  result.graph.edges = std::move(edges);
  return result;
}

inline SimulationResult run(const Scenario& scenario, const std::string& policy) {
  SimulationOptions options;
  options.policy = policy;
  return simulate(scenario, options);
}

inline const ActionOutcome& outcome(const SimulationResult& result, const std::string& task,
                                    const std::string& action) {
  for (const ActionOutcome& a : result.actions) {
    if (a.task == task && a.action == action) return a;
  }
  static const ActionOutcome kMissing{};
  return kMissing;
}

inline const RobotMetrics& robot_metrics(const SimulationResult& result, const std::string& name) {
  for (const RobotMetrics& r : result.metrics.robots) {
    if (r.robot == name) return r;
  }
  static const RobotMetrics kMissing{};
  return kMissing;
}

inline int count_events(const SimulationResult& result, EventKind kind) {
  int count = 0;
  for (const Event& event : result.events) count += event.kind == kind;
  return count;
}

// Test names for suites run under every policy: "optimal-round" -> "optimal_round".
inline std::string policy_test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

}  // namespace fleetplan::dispatcher::testing
