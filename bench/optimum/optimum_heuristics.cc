// The clairvoyant optimum's first incumbent: list scheduling and an iterated local search
// (Search, optimum_search.h). They only give the search a schedule to beat; the search proves.
#include <algorithm>
#include <cstddef>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include "bench/optimum/optimum_search.h"

namespace fleetplan::dispatcher::bench::optimum_detail {
namespace {

constexpr double kLocalSearchShare = 0.1;  // of the time limit, at most, for the local search

}  // namespace

// List scheduling: repeatedly the free (action, robot) pair that is best by a rule; the best
// of a few rules is the first incumbent. Every append (here and in decode()) is at earliest(),
// which applies OptimumOptions::travel_before_release: the schedules are feasible under it.
void Search::initial_incumbent() {
  const int total = static_cast<int>(model_.actions.size());
  for (int rule = 0; rule < 3; ++rule) {
    std::vector<std::pair<int, Undo>> done;
    while (placed_ < total) {
      int best_x = -1;
      int best_r = -1;
      double best_s = 0;
      double best_value = kInf;
      for (int x = 0; x < total; ++x) {
        if (!free_action(x)) continue;
        const ActionInfo& a = model_.actions[x];
        for_robots(x, [&](int r) {
          const double s = earliest(x, r);
          const double e = s + a.duration;
          const double value = rule == 0 ? e : rule == 1 ? s : e + a.tail;
          if (value < best_value) {
            best_value = value;
            best_x = x;
            best_r = r;
            best_s = s;
          }
        });
      }
      done.emplace_back(best_x, apply(best_x, best_r, best_s));
    }
    if (cost_ < best_) record();
    while (!done.empty()) {
      undo(done.back().first, done.back().second);
      done.pop_back();
    }
  }
}

// Decoding for the local search: the actions of `order`, each appended (as early as possible)
// as soon as its predecessors are placed, to the robot `assign` gives its group. Returns the
// cost, or +infinity once the finished tasks alone reach `cutoff`; `keep`: record it if it is
// a new best. Leaves the state as it found it.
double Search::decode(const std::vector<int>& order, const std::vector<int>& assign, double cutoff,
                      bool keep) {
  const int total = static_cast<int>(model_.actions.size());
  decoded_.clear();
  std::size_t first = 0;
  while (placed_ < total && cost_ < cutoff) {
    std::size_t i = first;
    while (!free_action(order[i])) ++i;
    const int x = order[i];
    const int r = assign[model_.actions[x].group];
    decoded_.emplace_back(x, apply(x, r, earliest(x, r)));
    while (first < order.size() && robot_of_[order[first]] >= 0) ++first;
  }
  const double cost = placed_ == total && cost_ < cutoff ? cost_ : kInf;
  if (keep && cost < best_ - tolerance()) record();
  while (!decoded_.empty()) {
    undo(decoded_.back().first, decoded_.back().second);
    decoded_.pop_back();
  }
  return cost;
}

// Iterated local search from the incumbent, on (order, robot per group) decoded as above:
// first-improvement descent over moving one action elsewhere in the order and giving one
// group to another robot, then a random kick (a few such moves) from the best, for a budget
// of decodings that grows with the square of the number of actions (and at most a tenth of
// the time limit). Deterministic (fixed seed) within the time share. Only the incumbent
// comes from it; the search proves.
void Search::local_search() {
  const int total = static_cast<int>(model_.actions.size());
  if (total < 2 || best_schedule_.empty()) return;
  std::vector<int> order(total);
  for (int x = 0; x < total; ++x) order[x] = x;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const ScheduledAction& p = best_schedule_[a];
    const ScheduledAction& q = best_schedule_[b];
    return std::tie(p.start, p.end, model_.actions[a].rank, p.robot) <
           std::tie(q.start, q.end, model_.actions[b].rank, q.robot);
  });
  std::vector<int> assign(model_.groups.size(), 0);
  for (int x = 0; x < total; ++x) assign[model_.actions[x].group] = best_schedule_[x].robot;
  std::vector<int> best_order = order;
  std::vector<int> best_assign = assign;
  double current = best_;
  long long budget = 40LL * total * total;
  std::mt19937_64 random(20240607);
  const auto below = [&](std::size_t n) { return static_cast<std::size_t>(random() % n); };
  std::vector<int> trial;
  while (budget > 0 && elapsed() <= kLocalSearchShare * options_.time_limit_seconds) {
    // Descent.
    for (bool improved = true; improved && budget > 0;) {
      improved = false;
      for (int i = 0; i < total && budget > 0; ++i) {
        for (int j = 0; j < total && budget > 0; ++j) {
          if (i == j) continue;
          trial = order;
          if (i < j) {
            std::rotate(trial.begin() + i, trial.begin() + i + 1, trial.begin() + j + 1);
          } else {
            std::rotate(trial.begin() + j, trial.begin() + i, trial.begin() + i + 1);
          }
          --budget;
          const double v = decode(trial, assign, current - tolerance());
          if (v < current - tolerance()) {
            order = trial;
            current = v;
            improved = true;
          }
        }
      }
      for (std::size_t g = 0; g < model_.groups.size() && budget > 0; ++g) {
        for (int r : model_.groups[g].robots) {
          if (r == assign[g]) continue;
          const int keep = assign[g];
          assign[g] = r;
          --budget;
          const double v = decode(order, assign, current - tolerance());
          if (v < current - tolerance()) {
            current = v;
            improved = true;
          } else {
            assign[g] = keep;
          }
        }
      }
    }
    if (current < best_ - tolerance()) {
      decode(order, assign, kInf, true);
      best_order = order;
      best_assign = assign;
    }
    // Kick from the best.
    order = best_order;
    assign = best_assign;
    const int moves = 2 + static_cast<int>(below(3));
    for (int k = 0; k < moves; ++k) {
      if (below(3) == 0) {
        const std::size_t g = below(model_.groups.size());
        const std::vector<int>& robots = model_.groups[g].robots;
        assign[g] = robots[below(robots.size())];
      } else {
        const std::size_t i = below(total);
        const std::size_t j = below(total);
        const int x = order[i];
        order.erase(order.begin() + static_cast<std::ptrdiff_t>(i));
        order.insert(order.begin() + static_cast<std::ptrdiff_t>(j), x);
      }
    }
    --budget;
    current = decode(order, assign, kInf);
  }
}

}  // namespace fleetplan::dispatcher::bench::optimum_detail
