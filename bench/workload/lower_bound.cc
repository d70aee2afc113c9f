#include "lower_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace fleetplan::dispatcher::bench {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kReachSlack = 1e-9;  // as the simulator's reach check (sim/offers.cc)

// reachable[a][b]: b can start only after a has ended (a path of ordering edges a -> ... -> b).
std::vector<std::vector<char>> reachability(const ActionGraph& graph,
                                            const std::vector<int>& order) {
  const std::size_t n = graph.actions.size();
  std::vector<std::vector<int>> successors(n);
  for (const auto& [pred, succ] : graph.edges) successors[pred].push_back(succ);
  std::vector<std::vector<char>> reachable(n, std::vector<char>(n, 0));
  // Reverse topological order: a's set is its successors and theirs.
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int a = *it;
    for (int s : successors[a]) {
      reachable[a][s] = 1;
      for (std::size_t b = 0; b < n; ++b) reachable[a][b] |= reachable[s][b];
    }
  }
  return reachable;
}

}  // namespace

std::vector<std::vector<int>> binding_units(const ActionGraph& graph) {
  std::vector<std::vector<int>> units;
  std::map<std::string, std::size_t> group_unit;
  for (int a = 0; a < static_cast<int>(graph.actions.size()); ++a) {
    const std::string& group = graph.actions[a].binding_group;
    if (group.empty()) {
      units.push_back({a});
      continue;
    }
    const auto [it, inserted] = group_unit.try_emplace(group, units.size());
    if (inserted) units.emplace_back();
    units[it->second].push_back(a);
  }
  return units;
}

bool can_do_all(const Scenario& scenario, const Robot& robot, const Task& task,
                const std::vector<int>& actions) {
  for (int a : actions) {
    const Action& action = task.graph.actions[a];
    if (robot.suitability(action.capability) <= 0) return false;
    if (robot.is_fixed()) {
      if (euclidean(robot.start.point, action.location.point) > robot.reach + kReachSlack) {
        return false;
      }
    } else if (scenario.map.is_road_map() &&
               !std::isfinite(scenario.map.distance(robot.start, action.location))) {
      return false;
    }
  }
  return true;
}

double completion_lower_bound(const Scenario& scenario, const Task& task) {
  const ActionGraph& graph = task.graph;
  const std::size_t n = graph.actions.size();
  if (n == 0) return 0;
  // Per action: its unit's robots' best speed, or 0 when a fixed robot can do the unit (no
  // travel), or -1 when nobody can.
  std::vector<double> unit_speed(n, -1);
  for (const std::vector<int>& unit : binding_units(graph)) {
    double speed = -1;
    for (const Robot& robot : scenario.robots) {
      if (!can_do_all(scenario, robot, task, unit)) continue;
      if (robot.is_fixed()) {
        speed = kInfinity;  // travels nowhere
        break;
      }
      speed = std::max(speed, robot.speed);
    }
    if (speed < 0) return kInfinity;
    for (int a : unit) unit_speed[a] = speed;
  }
  const std::vector<int> order = graph.topological_order();
  const std::vector<std::vector<char>> reachable = reachability(graph, order);
  const std::vector<std::vector<int>> predecessors = graph.predecessors();
  // finish[b] = duration_b + the latest of: the predecessors' finishes, and for each earlier
  // action a of b's group, a's finish plus the trip a -> b.
  std::vector<double> finish(n, 0);
  double bound = 0;
  for (int b : order) {
    const Action& action = graph.actions[b];
    double start = 0;
    for (int p : predecessors[b]) start = std::max(start, finish[p]);
    if (!action.binding_group.empty()) {
      for (std::size_t a = 0; a < n; ++a) {
        if (!reachable[a][b] || graph.actions[a].binding_group != action.binding_group) continue;
        const double trip =
            std::isinf(unit_speed[b])
                ? 0
                : scenario.map.distance(graph.actions[a].location, action.location) / unit_speed[b];
        start = std::max(start, finish[a] + trip);
      }
    }
    finish[b] = start + action.duration;
    bound = std::max(bound, finish[b]);
  }
  return bound;
}

std::vector<double> completion_lower_bounds(const Scenario& scenario) {
  std::vector<double> bounds;
  bounds.reserve(scenario.tasks.size());
  for (const Task& task : scenario.tasks) bounds.push_back(completion_lower_bound(scenario, task));
  return bounds;
}

}  // namespace fleetplan::dispatcher::bench
