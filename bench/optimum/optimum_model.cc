// The clairvoyant optimum's model of a scenario: build_model() (optimum_model.h).
#include "bench/optimum/optimum_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace fleetplan::dispatcher::bench::optimum_detail {
namespace {

constexpr double kReachSlack = 1e-9;  // as the simulator's reach check (sim/offers.cc)

// Places are merged when the simulator cannot tell them apart: the same waypoint on a road map,
// the same point on the plane.
class Places {
 public:
  explicit Places(const Map& map) : map_(map) {}
  int index(const Location& location) {
    int key = -1;
    if (map_.is_road_map()) {
      key = location.waypoint >= 0 ? location.waypoint : map_.find_waypoint(location.name);
      if (key < 0) {
        throw std::invalid_argument(
            fmt::format("location '{}' is not a waypoint of the road map", location.name));
      }
    }
    // A waypoint is its index; a point of the plane is its coordinates.
    const auto id = map_.is_road_map() ? std::make_tuple(key, 0.0, 0.0)
                                       : std::make_tuple(-1, location.point.x, location.point.y);
    const auto [it, inserted] = index_.try_emplace(id, static_cast<int>(all_.size()));
    if (inserted) all_.push_back(location);
    return it->second;
  }
  const std::vector<Location>& all() const { return all_; }

 private:
  const Map& map_;
  std::map<std::tuple<int, double, double>, int> index_;
  std::vector<Location> all_;
};

}  // namespace

bool robot_may_do(const Scenario& scenario, const Robot& robot, const Action& action) {
  if (robot.suitability(action.capability) <= 0) return false;
  if (robot.is_fixed()) {
    return euclidean(robot.start.point, action.location.point) <= robot.reach + kReachSlack;
  }
  return !scenario.map.is_road_map() ||
         std::isfinite(scenario.map.distance(robot.start, action.location));
}

Model build_model(const Scenario& scenario) {
  if (!scenario.events.empty()) {
    throw std::invalid_argument("the clairvoyant optimum does not model fleet events");
  }
  Model model;
  model.robots = static_cast<int>(scenario.robots.size());
  Places places(scenario.map);
  std::map<std::string, int> capability_ids;
  const auto capability_id = [&](const std::string& name) {
    return capability_ids.try_emplace(name, static_cast<int>(capability_ids.size())).first->second;
  };
  for (const Robot& robot : scenario.robots) {
    model.robot_location.push_back(places.index(robot.start));
  }
  for (int t = 0; t < static_cast<int>(scenario.tasks.size()); ++t) {
    const Task& task = scenario.tasks[t];
    const ActionGraph& graph = task.graph;
    if (!graph.timed_orderings.empty()) {
      throw std::invalid_argument(
          fmt::format("task {}: the clairvoyant optimum does not model timed orderings", task.id));
    }
    const std::vector<int> order = graph.topological_order();  // throws on a cycle
    const std::vector<std::vector<int>> preds = graph.predecessors();
    TaskInfo info;
    info.release = task.release;
    const int base = static_cast<int>(model.actions.size());
    model.actions.resize(base + graph.actions.size());
    std::map<std::string, int> group_of_name;
    for (int rank = 0; rank < static_cast<int>(order.size()); ++rank) {
      const int a = order[rank];
      const Action& action = graph.actions[a];
      if (!action.present.empty()) {
        throw std::invalid_argument(
            fmt::format("task {} action {}: the clairvoyant optimum does not model present robots",
                        task.id, action.name));
      }
      ActionInfo& x = model.actions[base + a];
      x.task = t;
      x.index = a;
      x.location = places.index(action.location);
      x.capability = capability_id(action.capability);
      x.rank = rank;
      x.duration = action.duration;
      for (int p : preds[a]) {
        x.preds.push_back(base + p);
        model.actions[base + p].succs.push_back(base + a);
      }
      int group = -1;
      if (!action.binding_group.empty()) {
        const auto it = group_of_name.find(action.binding_group);
        if (it != group_of_name.end()) group = it->second;
      }
      if (group < 0) {
        group = static_cast<int>(model.groups.size());
        model.groups.push_back(GroupInfo{t, {}, {}});
        info.groups.push_back(group);
        if (!action.binding_group.empty()) group_of_name[action.binding_group] = group;
      }
      x.group = group;
      model.groups[group].members.push_back(base + a);
      info.actions.push_back(base + a);
    }
    model.tasks.push_back(std::move(info));
  }
  model.capabilities = static_cast<int>(capability_ids.size());

  // Who may do each group; kinds of interchangeable robots.
  model.may_do.assign(model.robots, std::vector<char>(model.groups.size(), 0));
  for (int g = 0; g < static_cast<int>(model.groups.size()); ++g) {
    GroupInfo& group = model.groups[g];
    const Task& task = scenario.tasks[group.task];
    for (int r = 0; r < model.robots; ++r) {
      const bool ok = std::all_of(group.members.begin(), group.members.end(), [&](int x) {
        return robot_may_do(scenario, scenario.robots[r],
                            task.graph.actions[model.actions[x].index]);
      });
      if (ok) {
        group.robots.push_back(r);
        model.may_do[r][g] = 1;
      }
    }
    if (group.robots.empty()) {
      const Action& first = task.graph.actions[model.actions[group.members.front()].index];
      throw std::invalid_argument(
          fmt::format("task {} action {}: no robot can do it{}", task.id, first.name,
                      group.members.size() > 1 ? " (with the rest of its binding group)" : ""));
    }
  }
  model.capability_robots.assign(model.capabilities, {});
  std::vector<std::vector<int>> robot_capabilities(model.robots);
  for (int r = 0; r < model.robots; ++r) {
    for (const auto& [name, c] : scenario.robots[r].capabilities) {
      if (c <= 0 || !capability_ids.count(name)) continue;
      robot_capabilities[r].push_back(capability_ids.at(name));
      model.capability_robots[capability_ids.at(name)].push_back(r);
    }
    std::sort(robot_capabilities[r].begin(), robot_capabilities[r].end());
  }
  std::vector<int> representative;  // first robot of each kind
  for (int r = 0; r < model.robots; ++r) {
    const Robot& robot = scenario.robots[r];
    int kind = -1;
    for (int k = 0; k < static_cast<int>(representative.size()) && kind < 0; ++k) {
      const int o = representative[k];
      const Robot& other = scenario.robots[o];
      if (robot_capabilities[o] == robot_capabilities[r] && other.speed == robot.speed &&
          other.reach == robot.reach && model.robot_location[o] == model.robot_location[r] &&
          other.start.point == robot.start.point && model.may_do[o] == model.may_do[r]) {
        kind = k;
      }
    }
    if (kind < 0) {
      kind = static_cast<int>(representative.size());
      representative.push_back(r);
    }
    model.robot_kind.push_back(kind);
  }

  // Travel times.
  const std::vector<Location>& all = places.all();
  model.locations = static_cast<int>(all.size());
  const int n = model.locations;
  std::vector<double> distance(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i != j)
        distance[static_cast<std::size_t>(i) * n + j] = scenario.map.distance(all[i], all[j]);
    }
  }
  model.travel.assign(static_cast<std::size_t>(model.robots) * n * n, 0.0);
  for (int r = 0; r < model.robots; ++r) {
    const Robot& robot = scenario.robots[r];
    if (robot.is_fixed()) continue;  // never moves: it acts within reach
    for (std::size_t k = 0; k < distance.size(); ++k) {
      model.travel[static_cast<std::size_t>(r) * n * n + k] = distance[k] / robot.speed;
    }
  }

  // Leads: which actions may precede which on one robot, and the fastest trip between them.
  const std::size_t count = model.actions.size();
  model.lead.assign(count * count, kInf);
  model.robot_lead.assign(model.robots * count * count, kInf);
  std::vector<char> after(count * count, 0);  // after[x * n + y]: y comes after x in its task
  for (const TaskInfo& task : model.tasks) {
    for (auto it = task.actions.rbegin(); it != task.actions.rend(); ++it) {
      const int x = *it;
      for (int s : model.actions[x].succs) {
        after[x * count + s] = 1;
        for (int y : task.actions) after[x * count + y] |= after[s * count + y];
      }
    }
  }
  for (std::size_t x = 0; x < count; ++x) {
    const ActionInfo& ax = model.actions[x];
    for (std::size_t y = 0; y < count; ++y) {
      if (x == y || after[x * count + y]) continue;
      const ActionInfo& ay = model.actions[y];
      double best = kInf;
      for (int r : model.groups[ax.group].robots) {
        if (!model.may_do[r][ay.group]) continue;
        const double trip = model.time(r, ay.location, ax.location);
        model.robot_lead[(r * count + x) * count + y] = trip;
        best = std::min(best, trip);
      }
      model.lead[x * count + y] = best;
    }
  }

  // Tails, in reverse topological order of each task.
  for (const TaskInfo& task : model.tasks) {
    for (auto it = task.actions.rbegin(); it != task.actions.rend(); ++it) {
      ActionInfo& x = model.actions[*it];
      x.tail = 0;
      for (int y : x.succs) {
        const ActionInfo& s = model.actions[y];
        double gap = 0;
        if (s.group == x.group) {
          gap = kInf;
          for (int r : model.groups[x.group].robots) {
            gap = std::min(gap, model.time(r, x.location, s.location));
          }
        }
        x.tail = std::max(x.tail, gap + s.duration + s.tail);
      }
    }
  }
  return model;
}

}  // namespace fleetplan::dispatcher::bench::optimum_detail
