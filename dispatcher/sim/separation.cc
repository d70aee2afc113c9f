#include "dispatcher/sim/separation.h"

#include <fmt/format.h>

#include <algorithm>

namespace fleetplan::dispatcher {
namespace {

int point(int action, bool is_end) {
  return 2 * action + (is_end ? 1 : 0);
}

std::string point_name(const ActionGraph& graph, int action, bool is_end) {
  return fmt::format("{} {}", graph.actions[action].name, is_end ? "end" : "start");
}

// The timed orderings between a and b, either way, as "a start -> b start, b end -> a end".
std::string direct_orderings(const ActionGraph& graph, int a, int b) {
  std::vector<std::string> found;
  for (const TimedOrdering& o : graph.timed_orderings) {
    if ((o.from == a && o.to == b) || (o.from == b && o.to == a)) {
      found.push_back(point_name(graph, o.from, o.from_end) + " -> " +
                      point_name(graph, o.to, o.to_end));
    }
  }
  return fmt::format("{}", fmt::join(found, ", "));
}

}  // namespace

PointOrder::PointOrder(const ActionGraph& graph) : n_(static_cast<int>(graph.actions.size())) {
  const int points = 2 * n_;
  std::vector<std::vector<int>> arcs(points);
  for (int a = 0; a < n_; ++a) arcs[point(a, false)].push_back(point(a, true));
  for (const auto& [pred, succ] : graph.edges) {
    if (pred >= 0 && pred < n_ && succ >= 0 && succ < n_)
      arcs[point(pred, true)].push_back(point(succ, false));
  }
  for (const TimedOrdering& o : graph.timed_orderings) {
    if (o.from >= 0 && o.from < n_ && o.to >= 0 && o.to < n_)
      arcs[point(o.from, o.from_end)].push_back(point(o.to, o.to_end));
  }
  // One search per point: tasks have tens of actions.
  reach_.assign(points, std::vector<char>(points, 0));
  std::vector<int> stack;
  for (int from = 0; from < points; ++from) {
    std::vector<char>& seen = reach_[from];
    stack.assign(arcs[from].begin(), arcs[from].end());
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      if (seen[x]) continue;
      seen[x] = 1;
      stack.insert(stack.end(), arcs[x].begin(), arcs[x].end());
    }
  }
}

bool PointOrder::before(int a, bool a_end, int b, bool b_end) const {
  if (a == b || a < 0 || b < 0 || a >= n_ || b >= n_) return false;
  return reach_[point(a, a_end)][point(b, b_end)] != 0;
}

bool has_temporal_demands(const ActionGraph& graph) {
  return !graph.timed_orderings.empty() ||
         std::any_of(graph.actions.begin(), graph.actions.end(),
                     [](const Action& a) { return !a.present.empty(); });
}

int companion_step(const ActionGraph& graph, const PointOrder& order, int action,
                   const std::string& robot) {
  const int n = static_cast<int>(graph.actions.size());
  std::vector<int> before;
  for (int b = 0; b < n; ++b) {
    if (b != action && graph.actions[b].actor == robot && order.before(b, true, action, false))
      before.push_back(b);
  }
  for (int b : before) {
    const bool last = std::none_of(before.begin(), before.end(),
                                   [&](int c) { return order.before(b, true, c, false); });
    if (last) return b;
  }
  return -1;
}

std::vector<Separation> separations(const ActionGraph& graph, const PointOrder& order) {
  std::vector<Separation> out;
  const int n = static_cast<int>(graph.actions.size());
  auto add = [&](int a, int b, std::string why) {
    const auto same = [&](const Separation& s) {
      return (s.first == a && s.second == b) || (s.first == b && s.second == a);
    };
    if (std::none_of(out.begin(), out.end(), same)) out.push_back({a, b, std::move(why)});
  };
  if (!graph.timed_orderings.empty()) {
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) {
        if (!order.before(a, false, b, true) || !order.before(b, false, a, true)) continue;
        const std::string direct = direct_orderings(graph, a, b);
        add(a, b,
            fmt::format("{} and {} must overlap ({})", graph.actions[a].name, graph.actions[b].name,
                        direct.empty() ? "through a chain of timed orderings"
                                       : "timed orderings " + direct));
      }
    }
  }
  for (int a = 0; a < n; ++a) {
    for (const std::string& robot : graph.actions[a].present) {
      const int step = companion_step(graph, order, a, robot);
      if (step < 0) continue;
      add(a, step,
          fmt::format("{} needs {} present: the robot that did {} stays with it",
                      graph.actions[a].name, robot, graph.actions[step].name));
    }
  }
  return out;
}

}  // namespace fleetplan::dispatcher
