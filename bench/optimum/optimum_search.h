// The clairvoyant optimum's branch and bound (internal to bench/optimum/): the state of a
// partial schedule and its appends, here; the search and its cuts in optimum.cc (whose header
// argues why the search is exact), the bound in optimum_bounds.cc, the first incumbent (list
// scheduling, local search) in optimum_heuristics.cc.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "bench/optimum/optimum.h"
#include "bench/optimum/optimum_bounds.h"
#include "bench/optimum/optimum_model.h"

namespace fleetplan::dispatcher::bench::optimum_detail {

// The canonical order of appends.
struct Key {
  double start = -kInf;
  double end = -kInf;
  int rank = -1;
  int robot = -1;
  bool operator<(const Key& o) const {
    return std::tie(start, end, rank, robot) < std::tie(o.start, o.end, o.rank, o.robot);
  }
};

class Search {
 public:
  Search(const Model& model, const OptimumOptions& options);

  OptimumResult run();

 private:
  struct Child {
    int action = 0;
    int robot = 0;
    double start = 0;
    double bound = 0;
  };
  struct Undo {
    double robot_end = 0;
    int robot_loc = 0;
    Key last;
    double task_end = 0;
    double cost = 0;
    bool bound_group = false;
  };

  // Cuts against the incumbent leave this much slack (none while there is no incumbent).
  double tolerance() const {
    return std::isfinite(best_) ? 1e-9 * std::max(1.0, std::abs(best_)) : 0.0;
  }

  // Earliest start of x on r in the current state (its predecessors are placed): after the
  // trip from r's place, set off when r is free - or, without travel before release
  // (OptimumOptions::travel_before_release false), once x's task is released too.
  double earliest(int x, int r) const {
    const ActionInfo& a = model_.actions[x];
    const double release = model_.tasks[a.task].release;
    const double trip = model_.time(r, robot_loc_[r], a.location);
    double s =
        ahead_ ? std::max(release, robot_end_[r] + trip) : std::max(release, robot_end_[r]) + trip;
    for (int p : a.preds) s = std::max(s, end_[p]);
    return s;
  }

  // Without travel before release, zero-duration actions at one instant may be appended in any
  // order (optimum.cc, "Canonical order"): whether `key` may follow last_ although it is less.
  bool zero_tie(const Key& key) const {
    return !ahead_ && key.end == key.start && last_.start == key.start && last_.end == key.start;
  }

  Undo apply(int x, int r, double s) {
    const ActionInfo& a = model_.actions[x];
    Undo u{robot_end_[r], robot_loc_[r], last_, task_end_[a.task], cost_, false};
    start_[x] = s;
    end_[x] = s + a.duration;
    robot_of_[x] = r;
    robot_end_[r] = end_[x];
    robot_loc_[r] = a.location;
    for (int y : a.succs) --preds_left_[y];
    if (group_robot_[a.group] < 0) {
      group_robot_[a.group] = r;
      bound_left_[r] += group_left_[a.group];
      u.bound_group = true;
    }
    --group_left_[a.group];
    --bound_left_[r];
    task_end_[a.task] = std::max(task_end_[a.task], end_[x]);
    if (--task_left_[a.task] == 0) cost_ += task_end_[a.task] - model_.tasks[a.task].release;
    last_ = Key{s, end_[x], a.rank, r};
    ++placed_;
    mask_ |= std::uint64_t{1} << (x & 63);
    starts_ += s;
    return u;
  }

  void undo(int x, const Undo& u) {
    const ActionInfo& a = model_.actions[x];
    const int r = robot_of_[x];
    --placed_;
    mask_ &= ~(std::uint64_t{1} << (x & 63));
    starts_ -= start_[x];
    last_ = u.last;
    cost_ = u.cost;
    ++task_left_[a.task];
    task_end_[a.task] = u.task_end;
    ++bound_left_[r];
    ++group_left_[a.group];
    if (u.bound_group) {
      bound_left_[r] -= group_left_[a.group];
      group_robot_[a.group] = -1;
    }
    for (int y : a.succs) ++preds_left_[y];
    robot_end_[r] = u.robot_end;
    robot_loc_[r] = u.robot_loc;
    robot_of_[x] = -1;
  }

  bool free_action(int x) const { return robot_of_[x] < 0 && preds_left_[x] == 0; }

  // The robots x may go to now (its group's, or every robot able to do its group).
  template <typename F>
  void for_robots(int x, F&& f) const {
    const int g = model_.actions[x].group;
    if (group_robot_[g] >= 0) {
      f(group_robot_[g]);
    } else {
      for (int r : model_.groups[g].robots) f(r);
    }
  }

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  }

  // The search and its cuts (optimum.cc).
  bool shiftable(int x, int r, double s) const;
  bool shift_keeps_trips(int x, int r, double s, int b) const;
  bool symmetric_to_lower(int r) const;
  bool out_of_budget();
  void record();
  void signature();
  bool dominates(const double* a, const double* b, std::size_t n) const;
  bool dominated();
  void remember();
  void dfs(int depth);

  // The bound (optimum_bounds.cc).
  double group_time(int g, int from, int to) const;
  void trips_in();
  void task_bounds(double floor);
  double task_completion(int t, double floor);
  double bound_robots_gain();
  double bound();

  // The first incumbent (optimum_heuristics.cc).
  void initial_incumbent();
  double decode(const std::vector<int>& order, const std::vector<int>& assign, double cutoff,
                bool keep = false);
  void local_search();

  const Model& model_;
  OptimumOptions options_;
  bool ahead_ = true;  // options_.travel_before_release
  std::chrono::steady_clock::time_point started_;

  // The partial schedule.
  std::vector<double> robot_end_;
  std::vector<int> robot_loc_;
  std::vector<int> bound_left_;  // unplaced actions bound to the robot
  std::vector<double> start_;
  std::vector<double> end_;
  std::vector<int> robot_of_;
  std::vector<int> preds_left_;
  std::vector<int> group_robot_;
  std::vector<int> group_left_;
  std::vector<double> task_end_;
  std::vector<int> task_left_;
  double cost_ = 0;  // sum of (completion - release) of the finished tasks
  Key last_;
  int placed_ = 0;
  std::uint64_t mask_ = 0;  // placed actions (the memory is used only for up to 64 actions)
  double starts_ = 0;       // sum of the placed actions' starts

  // Scratch of the bound.
  std::vector<double> fin_;
  std::vector<int> chosen_;
  std::vector<double> task_lb_;
  std::vector<char> equivalent_;
  std::vector<int> enumerated_;
  std::vector<int> counter_;
  std::vector<double> works_;
  std::vector<double> between_;
  std::vector<double> in_;
  std::vector<double> earliest_;
  std::vector<Job> jobs_;
  std::vector<double> released_completions_;
  std::vector<double> srpt_left_;
  std::vector<double> lbs_;
  std::vector<double> avail_;
  std::vector<double> completions_;

  // The memory of dominated(), within kMemoBytes (estimated: entries, keys and their overheads).
  static constexpr std::size_t kMemoBytes = std::size_t{96} << 20;
  static constexpr std::size_t kKeyOverhead = 128;  // the hash node, the string, the vector
  bool memo_on_ = false;
  std::unordered_map<std::string, std::vector<double>> memo_;  // key -> entries, contiguous
  std::size_t memo_bytes_ = 0;
  std::string key_;
  std::vector<double> values_;
  double open_release_ = 0;  // signature(): the latest release of an open task

  std::vector<std::pair<int, Undo>> decoded_;  // decode()'s appends, to undo

  std::vector<std::vector<Child>> children_;  // per depth
  double best_ = kInf;
  std::vector<ScheduledAction> best_schedule_;
  long long nodes_ = 0;
  long long checked_ = -1024;  // nodes_ at the last look at the clock
  bool aborted_ = false;
  double abort_bound_ = kInf;
};

}  // namespace fleetplan::dispatcher::bench::optimum_detail
