// The brute force that checks the clairvoyant optimum (bench/optimum/optimum.h) on tiny
// instances, and the simulator's rules it shares with the feasibility check of
// optimum_test.cc, restated here independently of the search under test.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dispatcher/model/scenario.h"

namespace fleetplan::dispatcher::bench::testing {

// What the simulator's rules allow a robot to do (sim/offers.cc, can_ever_do), restated.
inline bool may_do(const Scenario& scenario, const Robot& r, const Action& a) {
  if (r.suitability(a.capability) <= 0) return false;
  if (r.is_fixed()) return euclidean(r.start.point, a.location.point) <= r.reach + 1e-9;
  return std::isfinite(scenario.map.distance(r.start, a.location));
}

inline double trip(const Scenario& scenario, const Robot& r, const Location& from,
                   const Location& to) {
  return r.is_fixed() ? 0 : scenario.map.distance(from, to) / r.speed;
}

// Brute force: every assignment of binding units to able robots, every order of each robot's
// actions (keeping each task's edges among them), each evaluated as a semi-active schedule
// (`ahead`: travel before release allowed, else a robot sets off at max(free, release)).
class BruteForce {
 public:
  explicit BruteForce(const Scenario& scenario, bool ahead = true) : s_(scenario), ahead_(ahead) {
    for (int t = 0; t < static_cast<int>(s_.tasks.size()); ++t) {
      std::map<std::string, int> unit_of;
      for (int a = 0; a < static_cast<int>(s_.tasks[t].graph.actions.size()); ++a) {
        const std::string& group = s_.tasks[t].graph.actions[a].binding_group;
        const auto it = group.empty() ? unit_of.end() : unit_of.find(group);
        if (it != unit_of.end()) {
          units_[it->second].push_back({t, a});
          continue;
        }
        if (!group.empty()) unit_of[group] = static_cast<int>(units_.size());
        units_.push_back({{t, a}});
      }
    }
    sequences_.assign(s_.robots.size(), {});
  }

  double solve() {
    assign(0);
    return best_;
  }

 private:
  using Ref = std::pair<int, int>;  // task, action

  void assign(std::size_t unit) {
    if (unit == units_.size()) {
      order(0);
      return;
    }
    for (int r = 0; r < static_cast<int>(s_.robots.size()); ++r) {
      const bool able = std::all_of(units_[unit].begin(), units_[unit].end(), [&](const Ref& x) {
        return may_do(s_, s_.robots[r], s_.tasks[x.first].graph.actions[x.second]);
      });
      if (!able) continue;
      for (const Ref& x : units_[unit]) sequences_[r].push_back(x);
      assign(unit + 1);
      for (std::size_t i = 0; i < units_[unit].size(); ++i) sequences_[r].pop_back();
    }
  }

  bool edge(const Ref& from, const Ref& to) const {
    if (from.first != to.first) return false;
    for (const auto& [p, q] : s_.tasks[from.first].graph.edges) {
      if (p == from.second && q == to.second) return true;
    }
    return false;
  }

  // Every order of robot r's actions whose same-task edges point forward, then the next robot.
  void order(std::size_t r) {
    if (r == sequences_.size()) {
      best_ = std::min(best_, evaluate());
      return;
    }
    std::vector<Ref>& mine = sequences_[r];
    std::vector<Ref> pool = mine;
    std::vector<Ref> built;
    std::vector<char> used(pool.size(), 0);
    std::function<void()> extend = [&] {
      if (built.size() == pool.size()) {
        mine = built;
        order(r + 1);
        return;
      }
      for (std::size_t i = 0; i < pool.size(); ++i) {
        if (used[i]) continue;
        bool blocked = false;
        for (std::size_t j = 0; j < pool.size(); ++j) {
          blocked = blocked || (!used[j] && j != i && edge(pool[j], pool[i]));
        }
        if (blocked) continue;
        used[i] = 1;
        built.push_back(pool[i]);
        extend();
        built.pop_back();
        used[i] = 0;
      }
    };
    extend();
    mine = pool;
  }

  // Semi-active times of the sequences; +infinity if they wait on each other in a cycle.
  double evaluate() const {
    std::map<Ref, double> end;
    const int robots = static_cast<int>(sequences_.size());
    std::vector<std::size_t> next(robots, 0);
    std::vector<double> free(robots, 0);
    std::vector<Location> here;
    for (const Robot& r : s_.robots) here.push_back(r.start);
    for (bool progress = true; progress;) {
      progress = false;
      for (int r = 0; r < robots; ++r) {
        while (next[r] < sequences_[r].size()) {
          const Ref x = sequences_[r][next[r]];
          const Task& task = s_.tasks[x.first];
          const Action& a = task.graph.actions[x.second];
          const double leg = trip(s_, s_.robots[r], here[r], a.location);
          double start = ahead_ ? std::max(task.release, free[r] + leg)
                                : std::max(task.release, free[r]) + leg;
          bool ready = true;
          for (const auto& [p, q] : task.graph.edges) {
            if (q != x.second) continue;
            const auto it = end.find({x.first, p});
            if (it == end.end()) {
              ready = false;
            } else {
              start = std::max(start, it->second);
            }
          }
          if (!ready) break;
          end[x] = start + a.duration;
          free[r] = start + a.duration;
          here[r] = a.location;
          ++next[r];
          progress = true;
        }
      }
    }
    for (int r = 0; r < robots; ++r) {
      if (next[r] < sequences_[r].size()) return std::numeric_limits<double>::infinity();
    }
    double sum = 0;
    for (int t = 0; t < static_cast<int>(s_.tasks.size()); ++t) {
      double completion = s_.tasks[t].release;
      for (int a = 0; a < static_cast<int>(s_.tasks[t].graph.actions.size()); ++a) {
        completion = std::max(completion, end.at({t, a}));
      }
      sum += completion - s_.tasks[t].release;
    }
    return sum;
  }

  const Scenario& s_;
  bool ahead_ = true;
  std::vector<std::vector<Ref>> units_;
  std::vector<std::vector<Ref>> sequences_;
  double best_ = std::numeric_limits<double>::infinity();
};

}  // namespace fleetplan::dispatcher::bench::testing
