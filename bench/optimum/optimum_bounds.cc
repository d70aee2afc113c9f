// The clairvoyant optimum's lower bound: the machine bounds (optimum_bounds.h) and the search's
// bound of a partial schedule - per task (task_bounds()), the robots' queues
// (bound_robots_gain()) and the capacity of each capability (bound()).
#include "bench/optimum/optimum_bounds.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "bench/optimum/optimum_model.h"
#include "bench/optimum/optimum_search.h"

namespace fleetplan::dispatcher::bench::optimum_detail {

void capacity_completions(std::vector<double>* work, const std::vector<double>& avail,
                          std::vector<double>* out) {
  std::sort(work->begin(), work->end());
  out->clear();
  const int m = static_cast<int>(avail.size());
  if (m == 0) {
    out->assign(work->size(), kInf);
    return;
  }
  double needed = 0;  // W_k
  double done = 0;    // V(t)
  double t = avail[0];
  int speed = 0;  // robots available by t
  for (double w : *work) {
    needed += w;
    while (true) {
      while (speed < m && avail[speed] <= t) ++speed;
      const double next = speed < m ? avail[speed] : kInf;
      if (speed > 0 && done + (next - t) * speed >= needed) {
        const double reach = t + (needed - done) / speed;
        done = needed;
        t = reach;
        break;
      }
      done += (next - t) * speed;
      t = next;
    }
    out->push_back(t);
  }
}

void srpt_completions(std::vector<Job>* jobs, const std::vector<double>& avail,
                      std::vector<double>* out, std::vector<double>* left) {
  std::sort(jobs->begin(), jobs->end(),
            [](const Job& a, const Job& b) { return a.release < b.release; });
  out->clear();
  left->clear();
  const int n = static_cast<int>(jobs->size());
  const int m = static_cast<int>(avail.size());
  if (m == 0) {
    out->assign(n, kInf);
    return;
  }
  int next = 0;   // first job not released yet
  int speed = 0;  // robots available by t
  double t = 0;
  while (static_cast<int>(out->size()) < n) {
    while (next < n && (*jobs)[next].release <= t) left->push_back((*jobs)[next++].work);
    while (speed < m && avail[speed] <= t) ++speed;
    const double release = next < n ? (*jobs)[next].release : kInf;
    const double more = speed < m ? avail[speed] : kInf;
    if (left->empty()) {  // idle until the next release
      t = release;
      continue;
    }
    if (speed == 0) {  // nobody available yet
      t = more;
      continue;
    }
    const auto shortest = std::min_element(left->begin(), left->end());
    const double finish = t + *shortest / speed;
    const double until = std::min(release, more);
    if (finish <= until) {
      out->push_back(finish);
      left->erase(shortest);
      t = finish;
    } else {
      *shortest -= (until - t) * speed;
      t = until;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The search's bound.

// Least trip between two places over the robots able to do group g.
double Search::group_time(int g, int from, int to) const {
  double best = kInf;
  for (int r : model_.groups[g].robots) best = std::min(best, model_.time(r, from, to));
  return best;
}

// Per open task, the least completion it could have alone (task_lb_), and per unplaced action
// its least start over the choices (earliest_). Each unbound group of the
// task gets a robot (every choice is tried while there are at most kChoices combinations; beyond
// that a group takes, per action, the best of its robots); every action starts no earlier than
// its release, the canonical floor, its robot's end plus the trip from there, and its
// predecessors' ends - plus the trip between them when both are on one robot for sure (one
// group, or both bound to it). Robots the state leaves equal (kind, end, place) are tried once.
// Other tasks are ignored, and so is one robot taking two groups of the task: a relaxation.
// Without travel before release, also no earlier than its release plus in_ (trips_in()): its
// robot sets off at the release or later, from its place now or from an unplaced action's.
void Search::task_bounds(double floor) {
  constexpr int kChoices = 256;
  const int robots = model_.robots;
  for (int r = 0; r < robots; ++r) {
    equivalent_[r] = 0;
    for (int o = 0; o < r && !equivalent_[r]; ++o) {
      equivalent_[r] = model_.robot_kind[o] == model_.robot_kind[r] &&
                       robot_end_[o] == robot_end_[r] && robot_loc_[o] == robot_loc_[r];
    }
  }
  for (int t = 0; t < static_cast<int>(model_.tasks.size()); ++t) {
    if (task_left_[t] == 0) continue;
    const TaskInfo& task = model_.tasks[t];
    enumerated_.clear();
    long long combinations = 1;
    for (int g : task.groups) {
      if (group_robot_[g] >= 0) continue;
      const long long choices = static_cast<long long>(model_.groups[g].robots.size());
      if (combinations * choices <= kChoices) {
        enumerated_.push_back(g);
        combinations *= choices;
      }
      chosen_[g] = -1;  // relaxed unless enumerated
    }
    const int count = static_cast<int>(enumerated_.size());
    counter_.assign(count, 0);
    for (int x : task.actions) earliest_[x] = kInf;
    double best = kInf;
    while (true) {
      bool skip = false;  // a choice of a robot equal to a lower one: tried already
      for (int i = 0; i < count; ++i) {
        const int r = model_.groups[enumerated_[i]].robots[counter_[i]];
        chosen_[enumerated_[i]] = r;
        skip = skip || equivalent_[r];
      }
      if (!skip) best = std::min(best, task_completion(t, floor));
      int i = 0;
      while (i < count) {
        if (++counter_[i] < static_cast<int>(model_.groups[enumerated_[i]].robots.size())) break;
        counter_[i] = 0;
        ++i;
      }
      if (i == count) break;
    }
    task_lb_[t] = best;
  }
}

// task_bounds() for one choice of robots (chosen_; -1: the best robot per action).
double Search::task_completion(int t, double floor) {
  const TaskInfo& task = model_.tasks[t];
  double completion = task_end_[t];
  for (int x : task.actions) {
    if (robot_of_[x] >= 0) continue;
    const ActionInfo& a = model_.actions[x];
    const bool bound = group_robot_[a.group] >= 0;
    const int r = bound ? group_robot_[a.group] : chosen_[a.group];
    double s = std::max(ahead_ ? task.release : task.release + in_[x], floor);
    if (r >= 0) {
      s = std::max(s, robot_end_[r] + model_.time(r, robot_loc_[r], a.location));
    } else {
      double arrive = kInf;
      for (int o : model_.groups[a.group].robots) {
        arrive = std::min(arrive, robot_end_[o] + model_.time(o, robot_loc_[o], a.location));
      }
      s = std::max(s, arrive);
    }
    for (int p : a.preds) {
      const ActionInfo& pa = model_.actions[p];
      const bool placed = robot_of_[p] >= 0;
      double v = placed ? end_[p] : fin_[p];
      if (pa.group == a.group) {
        v += r >= 0 ? model_.time(r, pa.location, a.location)
                    : group_time(a.group, pa.location, a.location);
      } else if (bound && (placed ? robot_of_[p] : group_robot_[pa.group]) == r) {
        v += model_.time(r, pa.location, a.location);
      }
      s = std::max(s, v);
    }
    earliest_[x] = std::min(earliest_[x], s);
    fin_[x] = s + a.duration;
    completion = std::max(completion, fin_[x]);
  }
  return completion;
}

// What the robots' own queues add to the per-task bounds: the unplaced actions bound to robot
// r (their group's other members are placed) are r's to do one after another, each after a
// trip into its place from another unplaced action r may do (`between`) or, for the first
// of them, from r's place now - directly or not, so at least the straight trip `first`. Each
// open task goes to the first robot it has such actions on; its bound actions end no earlier
// than r's end plus their work (shortest first; with the first trip: the k smallest works
// between plus the least extra of coming from r's place), and the task no earlier than that
// plus the least tail after them. Tasks of different robots are disjoint, so the robots'
// gains over the per-task bounds (element-wise on sorted values) add up.
double Search::bound_robots_gain() {
  const int tasks = static_cast<int>(model_.tasks.size());
  const int total = static_cast<int>(model_.actions.size());
  double gain = 0;
  for (int r = 0; r < model_.robots; ++r) {
    if (bound_left_[r] == 0) continue;
    works_.clear();    // per task: durations plus trips (from r's place or between)
    between_.clear();  // per task: durations plus trips between actions only
    lbs_.clear();
    double tail = kInf;
    double extra = kInf;  // least (first trip - trip between) over r's bound actions
    for (int t = 0; t < tasks; ++t) {
      if (task_left_[t] == 0) continue;
      int owner = -1;
      for (int x : model_.tasks[t].actions) {
        if (robot_of_[x] < 0 && group_robot_[model_.actions[x].group] >= 0) {
          owner = group_robot_[model_.actions[x].group];
          break;
        }
      }
      if (owner != r) continue;
      double work = 0;
      double work_between = 0;
      for (int x : model_.tasks[t].actions) {
        if (robot_of_[x] >= 0 || group_robot_[model_.actions[x].group] != r) continue;
        const ActionInfo& a = model_.actions[x];
        const double first = model_.time(r, robot_loc_[r], a.location);
        double trip = kInf;
        const double* lead = &model_.robot_lead[(static_cast<std::size_t>(r) * total + x) * total];
        for (int y = 0; y < total; ++y) {
          if (robot_of_[y] < 0) trip = std::min(trip, lead[y]);
        }
        work += a.duration + std::min(first, trip);
        work_between += a.duration + (std::isfinite(trip) ? trip : first);
        extra = std::min(extra, std::isfinite(trip) ? first - trip : 0.0);
        tail = std::min(tail, a.tail);
      }
      works_.push_back(work);
      between_.push_back(work_between);
      lbs_.push_back(task_lb_[t]);
    }
    if (works_.empty()) continue;
    std::sort(works_.begin(), works_.end());
    std::sort(between_.begin(), between_.end());
    std::sort(lbs_.begin(), lbs_.end());
    double done = robot_end_[r];
    double done_between = robot_end_[r] + extra;
    for (std::size_t k = 0; k < works_.size(); ++k) {
      done += works_[k];
      done_between += between_[k];
      gain += std::max(0.0, std::max(done, done_between) + tail - lbs_[k]);
    }
  }
  return gain;
}

// Per unplaced action, the least trip into its place that ends right before it (in_): from the
// place of a robot that may do it now, or from that of another unplaced action that may come
// right before it on one robot (Model::lead).
void Search::trips_in() {
  const int total = static_cast<int>(model_.actions.size());
  for (int x = 0; x < total; ++x) {
    if (robot_of_[x] >= 0) continue;
    const ActionInfo& a = model_.actions[x];
    double in = kInf;
    for_robots(x, [&](int r) { in = std::min(in, model_.time(r, robot_loc_[r], a.location)); });
    const double* lead = &model_.lead[static_cast<std::size_t>(x) * total];
    for (int y = 0; y < total && in > 0; ++y) {
      if (robot_of_[y] < 0) in = std::min(in, lead[y]);
    }
    in_[x] = in;
  }
}

// A lower bound of the cost of every completion of the current state (optimum.h): the larger
// of the per-task bounds' sum - raised by the robots' queues of bound_robots_gain() - and, per
// capability (and once for all work on all robots), two machines on the open tasks' remaining
// work of that capability:
// - capacity_completions(): a task's work is its unplaced actions' durations plus the least
//   trip into each one's place - from a robot's place now, or from the place of another
//   unplaced action that may come right before it on one robot (Model::lead); each such trip
//   is the last leg before its action, so one robot's legs never overlap. The robots are
//   available from their ends (they may travel before the canonical floor or a release);
// - srpt_completions(): the durations alone, each task's work released at the least start of
//   its actions (task_bounds()), the robots available from their ends or the canonical floor.
// A task completes no earlier than its work plus the least tail after an action of that
// capability. Sorted task bounds and each machine's sorted completions all bound the sorted
// completions, so their element-wise maximum does.
//
// Without travel before release (optimum.cc's header): every part holds for any feasible
// completion with starts no earlier than the floor, not only semi-active ones, and a schedule
// under that rule is feasible under the other - its starts are no earlier than the releases,
// the predecessors' ends and the robots' ends plus their trips, all the bounds use. Where a
// part lets a trip overlap the time before a release (the capacity machine's robots available
// from their ends, the robots' queues, the per-task trips from a robot's end) it only is
// weaker than it could be, never above the cost. The per-task bound's release plus in_ holds
// under that rule only, and is used only then.
double Search::bound() {
  ++nodes_;
  const int tasks = static_cast<int>(model_.tasks.size());
  const double floor = std::max(0.0, last_.start);
  if (!ahead_) trips_in();  // task_completion() reads in_
  task_bounds(floor);
  double releases = 0;
  double plain = 0;
  for (int t = 0; t < tasks; ++t) {
    if (task_left_[t] == 0) continue;
    releases += model_.tasks[t].release;
    plain += task_lb_[t];
  }
  const double base = cost_ - releases;
  if (base + plain >= best_ - tolerance()) return base + plain;  // cut anyway
  if (ahead_) trips_in();
  double best = std::max(plain, plain + bound_robots_gain());
  for (int c = -1; c < model_.capabilities; ++c) {
    works_.clear();
    jobs_.clear();
    lbs_.clear();
    double tail = kInf;
    double outside = 0;  // tasks without such work keep their own bound
    for (int t = 0; t < tasks; ++t) {
      if (task_left_[t] == 0) continue;
      double work = 0;
      Job job{kInf, 0};
      bool has = false;
      for (int x : model_.tasks[t].actions) {
        if (robot_of_[x] >= 0) continue;
        const ActionInfo& a = model_.actions[x];
        if (c >= 0 && a.capability != c) continue;
        has = true;
        work += a.duration + in_[x];
        job.release = std::min(job.release, earliest_[x]);
        job.work += a.duration;
        tail = std::min(tail, a.tail);
      }
      if (has) {
        works_.push_back(work);
        jobs_.push_back(job);
        lbs_.push_back(task_lb_[t]);
      } else {
        outside += task_lb_[t];
      }
    }
    if (works_.empty()) continue;
    avail_.clear();
    if (c < 0) {
      avail_.assign(robot_end_.begin(), robot_end_.end());
    } else {
      for (int r : model_.capability_robots[c]) avail_.push_back(robot_end_[r]);
    }
    std::sort(avail_.begin(), avail_.end());
    capacity_completions(&works_, avail_, &completions_);
    for (double& a : avail_) a = std::max(a, floor);
    srpt_completions(&jobs_, avail_, &released_completions_, &srpt_left_);
    std::sort(lbs_.begin(), lbs_.end());
    double sum = outside;
    for (std::size_t k = 0; k < lbs_.size(); ++k) {
      sum += std::max({lbs_[k], completions_[k] + tail, released_completions_[k] + tail});
    }
    best = std::max(best, sum);
  }
  return base + best;
}

}  // namespace fleetplan::dispatcher::bench::optimum_detail
