// The clairvoyant optimum: the branch and bound and clairvoyant_optimum() (optimum.h outlines
// the method; the model is in optimum_model.h, the bound in optimum_bounds.cc, the first
// incumbent in optimum_heuristics.cc, the search's state in optimum_search.h).
//
// Why the search is exact (every cut keeps some optimal schedule reachable):
// - Semi-active schedules: given the robots' sequences, starting each action as early as
//   possible never delays a completion, so some optimal schedule is semi-active.
// - Canonical order: sort a semi-active schedule's actions by (start, end, rank, robot), where
//   rank is the action's topological rank in its task graph. A predecessor p of x (in the graph
//   or on x's robot) has start_p <= end_p <= start_x; if the starts are equal, p lasts 0 and
//   either x ends later or, for a graph predecessor, has a higher rank - so appending in this
//   order always finds p already placed. (Two actions of one robot at one instant, both of
//   duration 0 and in the wrong rank order, can be swapped without changing any time.) The
//   search appends only in that order: no schedule twice, and appended starts never decrease.
// - Order complete semi-active schedules by (cost, sum of starts, robots in canonical order
//   compared lexicographically) and let S* be the least optimal one. Each dominance rule cuts a
//   node only if every completion S of it has a schedule S' no worse that comes earlier in this
//   order, so no rule cuts S*'s path:
//   * left shift: x goes to robot r at s, and r could do a free action b (its predecessors
//     placed, b free to go to r: its group bound to r, or b alone) from its current place and
//     time, ending and travelling to x's place by s. Every completion starts b at >= s; moving
//     b into r's gap delays nothing (travel obeys the triangle inequality: on the plane, along
//     shortest paths, or not at all for a fixed robot) and lowers the sum of starts;
//   * symmetry: robots of one kind (capabilities, speed, reach, start) with the same end time
//     and place and no unplaced action bound to them have interchangeable futures; giving the
//     work to the lower index yields the same times and a lexicographically smaller sequence;
//   * memory (dominated()): the completion replayed after a dominating state costs no more and
//     is strictly smaller in cost or in the sum of starts.
// - The bound never exceeds the cost of any completion (task_bounds(), bound(),
//   bound_robots_gain()), so the bound cut only drops subtrees no better than the
//   incumbent. When a limit stops the search, every schedule not yet ruled out lies in a
//   subtree left unsearched, so the least bound of those (or the incumbent) bounds the optimum.
//
// Without travel before release (OptimumOptions::travel_before_release false), x starts on r at
// max(max(release_x, free_r) + trip, predecessors' ends): still non-decreasing in every input
// (some optimal schedule is semi-active), and a robot's state is still its place and end. But a
// robot now moves only towards its next action, so an action can be a robot's way to stand at
// a place early. Write T for a robot's trips, rel for releases. Rule by rule:
// - Canonical order: two zero-duration actions of one robot at one instant no longer swap (the
//   second may have set off from the first's place at its release; from the place before, it
//   would arrive later), so zero-duration actions at one instant go in any order (zero_tie()):
//   sort by (start, end) and order such ties as the graph and the robots' sequences ask (the
//   schedule is feasible, so that is possible). Appended starts still never decrease.
// - Left shift: after b, x starts at max(max(rel_x, end_b) + T(b, x), ...), so the rule asks
//   max(rel_x, end_b) + T(b, x) <= s. And taking b out of S (robot q, between a and c) may
//   delay c: its start max(max(rel_c, end_b) + T(b, c), ...) becomes max(max(rel_c, end_a) +
//   T(a, c), ...). As end_b >= start_b >= max(rel_b, end_a) + T(a, b), the triangle inequality
//   gives end_a + T(a, c) <= end_b + T(b, c), and rel_c + T(a, c) <= end_b + T(b, c) if rel_c
//   <= rel_b or rel_c <= end_a, or if T(a, c) <= T(b, c). At the node, a is x or after x on r
//   (end_a >= s + x's duration) or, on q != r, q's last placed action (end and place known) or
//   an unplaced one (end_a >= s). shift_keeps_trips() asks this for every unplaced c that q
//   may do; then every action after b is no later either, by induction.
// - Symmetry: unchanged (a robot's future depends on its kind, place and end only).
// - Memory: a robot of P1 at p1 by e1, P2's at p2 by e2 >= e1 + T(p1, p2). To start each next
//   action c no later, max(rel_c, e1) + T(p1, c) <= max(rel_c, e2) + T(p2, c) suffices that
//   max(rel_c, e1) + T(p1, p2) <= max(rel_c, e2): true if T(p1, p2) = 0 or if rel_c + T(p1, p2)
//   <= e2 for every open task (the same open tasks in both: same key). dominates() asks that.
// - Bounds: a schedule under this rule is feasible under the other (each start is at least the
//   release and the robot's free time plus the trip), and each bound holds for every feasible
//   completion starting no earlier than the floor, semi-active or not (optimum_bounds.cc), so
//   they all stay valid - weaker only where they let travel overlap the time before a release.
//   The per-task bound adds that an action starts no earlier than its release plus the least
//   trip into its place (from a robot's place or an unplaced action's: trips_in()).
// - Heuristics: they append at earliest(), which applies the rule: their schedules are feasible.
#include "bench/optimum/optimum.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "bench/optimum/optimum_model.h"
#include "bench/optimum/optimum_search.h"

namespace fleetplan::dispatcher::bench::optimum_detail {
namespace {

constexpr double kShiftSlack = 1e-9;  // the left-shift rule cuts only with this much to spare

}  // namespace

Search::Search(const Model& model, const OptimumOptions& options)
    : model_(model),
      options_(options),
      ahead_(options.travel_before_release),
      started_(std::chrono::steady_clock::now()) {
  const int robots = model.robots;
  const std::size_t actions = model.actions.size();
  robot_end_.assign(robots, 0.0);
  robot_loc_ = model.robot_location;
  bound_left_.assign(robots, 0);
  start_.assign(actions, 0.0);
  end_.assign(actions, 0.0);
  robot_of_.assign(actions, -1);
  preds_left_.resize(actions);
  for (std::size_t x = 0; x < actions; ++x) {
    preds_left_[x] = static_cast<int>(model.actions[x].preds.size());
  }
  group_robot_.assign(model.groups.size(), -1);
  group_left_.resize(model.groups.size());
  for (std::size_t g = 0; g < model.groups.size(); ++g) {
    group_left_[g] = static_cast<int>(model.groups[g].members.size());
  }
  task_end_.resize(model.tasks.size());
  task_left_.resize(model.tasks.size());
  for (std::size_t t = 0; t < model.tasks.size(); ++t) {
    task_end_[t] = model.tasks[t].release;  // an empty task is done at its release
    task_left_[t] = static_cast<int>(model.tasks[t].actions.size());
  }
  fin_.assign(actions, 0.0);
  in_.assign(actions, 0.0);
  earliest_.assign(actions, 0.0);
  chosen_.assign(model.groups.size(), -1);
  task_lb_.assign(model.tasks.size(), 0.0);
  equivalent_.assign(robots, 0);
  children_.resize(actions + 1);
  memo_on_ = actions <= 64;
}

OptimumResult Search::run() {
  OptimumResult result;
  const int total = static_cast<int>(model_.actions.size());
  best_ = kInf;
  if (options_.heuristics) {
    initial_incumbent();
    local_search();
  }
  const double root = bound();
  if (total == 0) {
    best_ = cost_;
    best_schedule_.clear();
  }
  abort_bound_ = kInf;
  if (total > 0 && root < best_ - tolerance()) dfs(0);
  result.proven = !aborted_;
  result.sum_completion = best_;
  // Stopped: the least bound of the subtrees left (each bounds its own completions).
  result.lower_bound = aborted_ ? std::min(best_, std::max(root, abort_bound_)) : best_;
  result.nodes = nodes_;
  result.mean_completion = model_.tasks.empty() ? 0 : best_ / model_.tasks.size();
  result.schedule = best_schedule_;
  std::sort(result.schedule.begin(), result.schedule.end(),
            [](const ScheduledAction& a, const ScheduledAction& b) {
              return std::tie(a.start, a.robot) < std::tie(b.start, b.robot);
            });
  return result;
}

// Left shift: r would idle before x long enough to do another free action b first.
bool Search::shiftable(int x, int r, double s) const {
  const double idle_from = robot_end_[r];
  if (s <= idle_from) return false;
  const int total = static_cast<int>(model_.actions.size());
  for (int b = 0; b < total; ++b) {
    if (b == x || !free_action(b)) continue;
    const ActionInfo& info = model_.actions[b];
    const int g = info.group;
    const bool may =
        group_robot_[g] == r ||
        (group_robot_[g] < 0 && model_.groups[g].members.size() == 1 && model_.may_do[r][g]);
    if (!may) continue;
    const double tb = earliest(b, r);
    const ActionInfo& ax = model_.actions[x];
    double ready = tb + info.duration;  // r done with b, at b's place
    if (!ahead_) ready = std::max(ready, model_.tasks[ax.task].release);  // sets off for x
    if (ready + model_.time(r, info.location, ax.location) <= s - kShiftSlack &&
        (ahead_ || shift_keeps_trips(x, r, s, b))) {
      return true;
    }
  }
  return false;
}

// Without travel before release: taking b from wherever a completion puts it (robot q, after
// some a) delays no action c after it on q (the file's header). q is r if b's group is bound
// to r, else any robot able to do b.
bool Search::shift_keeps_trips(int x, int r, double s, int b) const {
  const ActionInfo& bi = model_.actions[b];
  const double release_b = model_.tasks[bi.task].release;
  const double x_end = s + model_.actions[x].duration;
  const int total = static_cast<int>(model_.actions.size());
  const auto keeps = [&](int q) {
    for (int c = 0; c < total; ++c) {
      if (c == b || c == x || robot_of_[c] >= 0) continue;
      const ActionInfo& ci = model_.actions[c];
      const int owner = group_robot_[ci.group];
      if (owner >= 0 ? owner != q : !model_.may_do[q][ci.group]) continue;
      const double release = model_.tasks[ci.task].release;
      if (release <= release_b) continue;
      if (q == r) {
        if (release <= x_end) continue;  // a is x or after it
        return false;
      }
      if (release > s) return false;  // a may be unplaced, ending at s or later
      // Or a is q's last placed action.
      if (release <= robot_end_[q] ||
          model_.time(q, robot_loc_[q], ci.location) <= model_.time(q, bi.location, ci.location)) {
        continue;
      }
      return false;
    }
    return true;
  };
  if (group_robot_[bi.group] >= 0) return keeps(r);
  for (int q : model_.groups[bi.group].robots) {
    if (!keeps(q)) return false;
  }
  return true;
}

// Symmetry: a lower-index robot of r's kind, at the same place and time, nothing bound to
// either, would take the same work.
bool Search::symmetric_to_lower(int r) const {
  if (bound_left_[r] != 0) return false;
  for (int o = 0; o < r; ++o) {
    if (model_.robot_kind[o] == model_.robot_kind[r] && bound_left_[o] == 0 &&
        robot_end_[o] == robot_end_[r] && robot_loc_[o] == robot_loc_[r]) {
      return true;
    }
  }
  return false;
}

// The node limit, and the time limit (the clock is read every 1024 nodes).
bool Search::out_of_budget() {
  if (aborted_) return true;
  if (nodes_ >= options_.node_limit) {
    aborted_ = true;
  } else if (nodes_ - checked_ >= 1024) {
    checked_ = nodes_;
    if (elapsed() > options_.time_limit_seconds) aborted_ = true;
  }
  return aborted_;
}

void Search::record() {
  best_ = cost_;
  best_schedule_.clear();
  for (int x = 0; x < static_cast<int>(model_.actions.size()); ++x) {
    const ActionInfo& a = model_.actions[x];
    best_schedule_.push_back(ScheduledAction{a.task, a.index, robot_of_[x], start_[x], end_[x]});
  }
}

// Memory-based dominance (dominated()). A state's key: the placed actions and the robots of
// the groups partly placed. Its values (their length and meaning follow from the key): the
// sum of those compared by "no larger" (below), per robot its place (as a number) and its
// end, the ends of placed actions with unplaced successors, the partial ends of open tasks,
// the cost so far, and the sum of starts.
void Search::signature() {
  key_.assign(reinterpret_cast<const char*>(&mask_), sizeof mask_);
  for (std::size_t g = 0; g < model_.groups.size(); ++g) {
    const int left = group_left_[g];
    if (left > 0 && left < static_cast<int>(model_.groups[g].members.size())) {
      key_.push_back(static_cast<char>(group_robot_[g]));
    }
  }
  values_.assign(1, 0.0);
  values_.insert(values_.end(), robot_loc_.begin(), robot_loc_.end());
  values_.insert(values_.end(), robot_end_.begin(), robot_end_.end());
  for (std::size_t x = 0; x < model_.actions.size(); ++x) {
    if (robot_of_[x] < 0) continue;
    for (int y : model_.actions[x].succs) {
      if (robot_of_[y] < 0) {
        values_.push_back(end_[x]);
        break;
      }
    }
  }
  open_release_ = -kInf;
  for (std::size_t t = 0; t < model_.tasks.size(); ++t) {
    if (task_left_[t] == 0) continue;
    values_.push_back(task_end_[t]);
    open_release_ = std::max(open_release_, model_.tasks[t].release);
  }
  values_.push_back(cost_);
  values_.push_back(starts_);
  double sum = 0;
  for (std::size_t k = 1 + model_.robots; k + 1 < values_.size(); ++k) sum += values_[k];
  values_[0] = sum;
}

// Whether state `a` dominates state `b` (same key): each robot of a can stand where b's
// stands by b's end (without travel before release: also after the latest open release,
// unless the places are as good as one - the file's header), every end and the cost are no
// larger, and the cost or the sum of starts is strictly smaller. Then a's sum (values[0]) is
// no larger either: buckets are sorted by it, so a scan stops early.
bool Search::dominates(const double* a, const double* b, std::size_t n) const {
  const int robots = model_.robots;
  for (std::size_t k = 1 + 2 * robots; k + 1 < n; ++k) {
    if (a[k] > b[k]) return false;
  }
  for (int r = 0; r < robots; ++r) {
    const int from = static_cast<int>(a[1 + r]);
    const int to = static_cast<int>(b[1 + r]);
    const double trip = model_.time(r, from, to);
    if (a[1 + robots + r] + trip > b[1 + robots + r]) return false;
    if (!ahead_ && trip > 0 && open_release_ + trip > b[1 + robots + r]) return false;
  }
  return a[n - 2] < b[n - 2] || a[n - 1] < b[n - 1];
}

// An expanded state P1 dominating the current state P2 (dominates()) makes P2 redundant:
// replaying any completion of P2 after P1 (semi-actively, whatever the canonical order)
// starts nothing later - a robot of P1 can go to P2's robot's place first, by the triangle
// inequality - so it costs no more; and it is strictly smaller in cost or in the sum of
// starts, which keeps the order of the file's header well founded. Dominance is transitive,
// so an entry the new one dominates is dropped.
bool Search::dominated() {
  signature();
  const auto it = memo_.find(key_);
  if (it == memo_.end()) return false;
  const std::size_t stride = values_.size();
  const std::vector<double>& bucket = it->second;
  for (std::size_t at = 0; at < bucket.size(); at += stride) {
    const double* entry = &bucket[at];
    if (entry[0] > values_[0]) break;
    if (dominates(entry, values_.data(), stride)) return true;
  }
  return false;
}

// Keeps the current state (expanded now). A bucket holds its entries one after another,
// sorted by their sums.
void Search::remember() {
  signature();
  const std::size_t stride = values_.size();
  const auto found = memo_.find(key_);
  const std::size_t entry_bytes = stride * sizeof(double);
  if (memo_bytes_ + entry_bytes + (found == memo_.end() ? key_.size() + kKeyOverhead : 0) >
      kMemoBytes) {
    return;  // full: the states already kept still serve
  }
  std::vector<double>& bucket = found == memo_.end() ? memo_[key_] : found->second;
  if (found == memo_.end()) memo_bytes_ += key_.size() + kKeyOverhead;
  // Drop the entries the new one dominates (their sums are no smaller), then insert it.
  std::size_t place = 0;
  while (place < bucket.size() && bucket[place] <= values_[0]) place += stride;
  std::size_t kept = place;
  for (std::size_t at = place; at < bucket.size(); at += stride) {
    if (dominates(values_.data(), &bucket[at], stride)) continue;
    if (kept != at)
      std::copy(bucket.begin() + at, bucket.begin() + at + stride, bucket.begin() + kept);
    kept += stride;
  }
  memo_bytes_ -= (bucket.size() - kept) * sizeof(double);
  bucket.resize(kept);
  bucket.insert(bucket.begin() + place, values_.begin(), values_.end());
  memo_bytes_ += entry_bytes;
}

void Search::dfs(int depth) {
  if (memo_on_) remember();
  std::vector<Child>& children = children_[depth];
  children.clear();
  const int total = static_cast<int>(model_.actions.size());
  for (int x = 0; x < total; ++x) {
    if (!free_action(x)) continue;
    const ActionInfo& a = model_.actions[x];
    const bool unbound = group_robot_[a.group] < 0;
    for_robots(x, [&](int r) {
      const double s = earliest(x, r);
      const Key key{s, s + a.duration, a.rank, r};
      if (key < last_ && !zero_tie(key)) return;
      if (unbound && symmetric_to_lower(r)) return;
      if (shiftable(x, r, s)) return;
      children.push_back(Child{x, r, s, 0});
    });
  }
  for (Child& child : children) {
    const Undo u = apply(child.action, child.robot, child.start);
    if (placed_ == total) {
      child.bound = cost_;
      if (cost_ < best_ - tolerance()) record();
    } else {
      child.bound = bound();
      // Only a child the bound keeps is worth a look in the memory.
      if (child.bound < best_ - tolerance() && memo_on_ && dominated()) child.bound = kInf;
    }
    undo(child.action, u);
  }
  std::sort(children.begin(), children.end(), [](const Child& a, const Child& b) {
    return std::tie(a.bound, a.start) < std::tie(b.bound, b.start);
  });
  for (std::size_t i = 0; i < children.size(); ++i) {
    const Child child = children[i];
    if (child.bound >= best_ - tolerance()) break;
    if (out_of_budget()) {
      abort_bound_ = std::min(abort_bound_, child.bound);
      break;
    }
    if (placed_ + 1 == total) continue;  // a leaf: recorded above
    const Undo u = apply(child.action, child.robot, child.start);
    dfs(depth + 1);
    undo(child.action, u);
    if (aborted_) {
      // What is left of this level: the least bound of the siblings not searched.
      for (std::size_t j = i + 1; j < children.size(); ++j) {
        abort_bound_ = std::min(abort_bound_, children_[depth][j].bound);
      }
      break;
    }
  }
}

}  // namespace fleetplan::dispatcher::bench::optimum_detail

namespace fleetplan::dispatcher::bench {

OptimumResult clairvoyant_optimum(const Scenario& scenario, const OptimumOptions& options) {
  const optimum_detail::Model model = optimum_detail::build_model(scenario);
  optimum_detail::Search search(model, options);
  return search.run();
}

}  // namespace fleetplan::dispatcher::bench
