#include "dispatcher/policies/timed_values.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace fleetplan::dispatcher {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();
// An action counts as not ready when its predecessors are expected later than this after now.
constexpr double kReadySlack = 1e-9;
// Completion times are capped here (minutes; about two million years), so values stay finite.
constexpr double kLatest = 1e12;

// The paper's bidder rules, with one restriction: a robot busy with a normal action bids only on
// emergency actions that are ready - those preempt at once. For one that must still wait it
// would finish its own first; winning it then only parks the emergency on a busy robot (and a
// busy robot would collect several so). Its prospective row bids for it instead.
bool allowed(const Candidate& robot, const OfferedAction& action, double now) {
  if (robot.prospective) return true;
  switch (robot.availability) {
    case Availability::kAvailable:
      return true;
    case Availability::kInNormal:
      return action.emergency && !(action.ready > now + kReadySlack);
    case Availability::kInEmergency:
      return false;
  }
  return false;
}

struct Part {
  const char* name;
  bool TimedValueOptions::*flag;
};
constexpr Part kParts[] = {
    {"plan_ahead", &TimedValueOptions::plan_ahead},
    {"defer_unready", &TimedValueOptions::defer_unready},
    {"waiting_cost", &TimedValueOptions::waiting_cost},
    {"deadlines", &TimedValueOptions::deadlines},
    {"aging", &TimedValueOptions::aging},
    {"displacement", &TimedValueOptions::displacement},
    {"completion", &TimedValueOptions::completion},
};
struct Weight {
  const char* name;
  double TimedValueOptions::*value;
};
constexpr Weight kWeights[] = {
    {"emergency_weight", &TimedValueOptions::emergency_weight},
    {"wait_weight", &TimedValueOptions::wait_weight},
    {"lateness_weight", &TimedValueOptions::lateness_weight},
    {"miss_penalty", &TimedValueOptions::miss_penalty},
    {"aging_minutes", &TimedValueOptions::aging_minutes},
    {"wake_minutes", &TimedValueOptions::wake_minutes},
    {"candidates_per_action", &TimedValueOptions::candidates_per_action},
    {"epsilon_minutes", &TimedValueOptions::epsilon_minutes},
};

// f(C) of the header for a task of weight w.
double weighted_cost(double weight, double deadline, double completion, double now,
                     const TimedValueOptions& options) {
  double cost = weight * (completion - now);
  if (options.deadlines && completion > deadline) {
    cost += weight * (options.lateness_weight * (completion - deadline) + options.miss_penalty);
  }
  return cost;
}

}  // namespace

void set_timed_value_option(TimedValueOptions& options, const std::string& key,
                            const std::string& value) {
  for (const Part& part : kParts) {
    if (key != part.name) continue;
    if (value == "true" || value == "on" || value == "1") {
      options.*part.flag = true;
    } else if (value == "false" || value == "off" || value == "0") {
      options.*part.flag = false;
    } else {
      throw std::invalid_argument(fmt::format("{}: expected on or off, got '{}'", key, value));
    }
    return;
  }
  for (const Weight& weight : kWeights) {
    if (key != weight.name) continue;
    std::size_t used = 0;
    double number = 0;
    try {
      number = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || !std::isfinite(number) || number < 0) {
      throw std::invalid_argument(fmt::format("{}: expected a number >= 0, got '{}'", key, value));
    }
    options.*weight.value = number;
    return;
  }
  std::vector<std::string> known;
  for (const Part& part : kParts) known.emplace_back(part.name);
  for (const Weight& weight : kWeights) known.emplace_back(weight.name);
  throw std::invalid_argument(
      fmt::format("unknown auction option '{}' (known: {})", key, fmt::join(known, ", ")));
}

std::vector<std::pair<std::string, TimedValueOptions>> timed_value_ablation() {
  std::vector<std::pair<std::string, TimedValueOptions>> variants;
  for (const Part& part : kParts) {
    TimedValueOptions options;
    options.*part.flag = false;
    variants.emplace_back(std::string("-") + part.name, options);
  }
  return variants;
}

double task_weight(const TaskTiming& task, double now, const TimedValueOptions& options) {
  double weight = task.emergency ? options.emergency_weight : 1.0;
  if (options.aging && options.aging_minutes > 0) {
    weight *= 1 + std::max(0.0, now - task.release) / options.aging_minutes;
  }
  return weight;
}

double completion_cost(const TaskTiming& task, double completion, double now,
                       const TimedValueOptions& options) {
  return weighted_cost(task_weight(task, now, options), task.deadline, completion, now, options);
}

TimedValues timed_values(const RoundProblem& problem, const TimedValueOptions& options) {
  TimedValues out;
  timed_values(problem, options, out);
  return out;
}

void timed_values(const RoundProblem& problem, const TimedValueOptions& options, TimedValues& out) {
  const int n = static_cast<int>(problem.robots.size());
  const int m = static_cast<int>(problem.actions.size());
  const double now = problem.time;
  out.deferred_action.clear();
  out.wake.clear();
  // Room for every candidate and for a deferral row per action that is not ready.
  int unready = 0;
  for (const OfferedAction& action : problem.actions) unready += action.ready > now;
  if (out.storage.rows() < n + unready || out.storage.cols() < m) {
    out.storage.resize(std::max<Eigen::Index>(n + unready, out.storage.rows()),
                       std::max<Eigen::Index>(m, out.storage.cols()));
  }

  // f_j(C), with w_j worked out once per task.
  const auto cost = [&](double weight, double deadline, double completion) {
    return weighted_cost(weight, deadline, completion, now, options);
  };
  std::vector<double> weight(m);
  for (int j = 0; j < m; ++j) weight[j] = task_weight(problem.actions[j].task, now, options);
  std::vector<char> takes_part(n);
  std::vector<double> displaced_weight(n, 0.0), displaced_cost(n, 0.0);
  for (int i = 0; i < n; ++i) {
    const Candidate& robot = problem.robots[i];
    takes_part[i] = !robot.prospective || (options.plan_ahead && problem.may_defer);
    if (options.displacement && robot.displaces) {
      displaced_weight[i] = task_weight(robot.displaced_task, now, options);
      displaced_cost[i] =
          cost(displaced_weight[i], robot.displaced_task.deadline, robot.displaced_completion);
    }
  }

  // Every allowed pair's -(f_j(C_ij) + waiting + displaced work), before the horizon is known;
  // the value adds f_j(T) once T is. -infinity marks a pair that is not allowed. Column by
  // column: the matrices are column-major.
  auto partial = out.storage.topLeftCorner(n, m);
  partial.setConstant(kNone);
  // Per action, the deferral option (below): the earliest completion of the robots free now
  // that could still leave later than wake_minutes from now and arrive when it is ready, each
  // with its own travel and span, and that robot's latest moment to leave.
  std::vector<double> deferred_completion(m, std::numeric_limits<double>::infinity());
  std::vector<double> deferred_leave(m, 0.0);
  std::vector<double> column;
  std::vector<double> reach(n);  // per row of the column: what T must exceed for the pair
  double latest = now;  // for the horizon, below
  // The rows to value each action for: all, or those the simulator listed (rows_of_action).
  const bool listed = !problem.rows_of_action.empty();
  std::vector<int> every(listed ? 0 : n);
  for (int i = 0; i < static_cast<int>(every.size()); ++i) every[i] = i;
  for (int j = 0; j < m; ++j) {
    const OfferedAction& action = problem.actions[j];
    const double deadline = action.task.deadline;
    double* out_column = &out.storage(0, j);
    const std::vector<int>& rows = listed ? problem.rows_of_action[j] : every;
    for (int i : rows) {
      const Candidate& robot = problem.robots[i];
      if (!takes_part[i] || problem.suitability(i, j) <= 0 || !allowed(robot, action, now)) {
        continue;
      }
      const double arrival = problem.arrival(i, j);
      const double start = std::max(arrival, action.ready);
      const double span = problem.span(i, j);
      // Absurd inputs (durations of 1e300 minutes) must not turn values into inf - inf.
      const double c = std::min(kLatest, options.completion ? start + span + action.tail : start);
      double x = 0;
      if (options.waiting_cost) x += options.wait_weight * std::max(0.0, action.ready - arrival);
      if (displaced_weight[i] > 0 && problem.delay(i, j) > 0) {
        x += cost(displaced_weight[i], robot.displaced_task.deadline,
                  robot.displaced_completion + problem.delay(i, j)) -
             displaced_cost[i];
      }
      out_column[i] = -cost(weight[j], deadline, c) - std::min(kLatest, x);
      // For the horizon T: every pair left must be worth more than 0. f_j(T) - f_j(C) >=
      // w_j (T - C) (f_j rises at least at w_j per minute), so T > C_ij + extra_ij / w_j will do.
      reach[i] = std::min(kLatest, c + std::min(kLatest, x) / weight[j]);
      if (!robot.prospective && action.ready > now) {
        const double leave = action.ready - (arrival - robot.free_at);
        const double later =
            std::min(kLatest, options.completion ? action.ready + span + action.tail
                                                 : action.ready);
        if (leave > now + options.wake_minutes && later < deferred_completion[j]) {
          deferred_completion[j] = later;
          deferred_leave[j] = leave;
        }
      }
    }
    // Each action keeps its best `candidates_per_action` robots (the others cannot matter unless
    // all of those are busier elsewhere, and the round stays fast: no action is fought over by
    // the whole fleet). The order within a column is the values' (f_j(T) is the column's).
    const int keep = static_cast<int>(options.candidates_per_action);
    if (keep > 0 && n > keep) {
      // The keep-th largest value: a min-heap of the largest `keep` so far (most values of a
      // large fleet lose to its top at once; a 1000-robot column costs about n comparisons).
      column.clear();
      int allowed_rows = 0;
      for (int i : rows) {
        const double v = out_column[i];
        if (v == kNone) continue;
        ++allowed_rows;
        if (static_cast<int>(column.size()) < keep) {
          column.push_back(v);
          std::push_heap(column.begin(), column.end(), std::greater<>());
        } else if (v > column.front()) {
          std::pop_heap(column.begin(), column.end(), std::greater<>());
          column.back() = v;
          std::push_heap(column.begin(), column.end(), std::greater<>());
        }
      }
      if (allowed_rows > keep) {
        // Those above the keep-th largest value stay, and of those tied with it the first in
        // order, up to `keep` in all.
        const double threshold = column.front();
        int tied = keep;
        for (int i : rows) tied -= out_column[i] > threshold;
        for (int i : rows) {
          if (out_column[i] > threshold) continue;
          if (out_column[i] == threshold && tied-- > 0) continue;
          out_column[i] = kNone;
        }
      }
    }
    // T over the pairs left (those cut above cannot win, and a round without them is the same).
    for (int i : rows) {
      if (out_column[i] != kNone) latest = std::max(latest, reach[i]);
    }
  }
  // Deferral rows: actions not ready that some robot free now could still reach in time if it
  // left only later than wake_minutes from now. Each robot's completion is its own (its travel,
  // its span), so putting off is never valued with one robot's travel and another's span.
  if (options.defer_unready && problem.may_defer) {
    for (int j = 0; j < m; ++j) {
      if (!std::isfinite(deferred_completion[j])) continue;
      out.deferred_action.push_back(j);
      out.wake.push_back(deferred_leave[j]);
      latest = std::max(latest, deferred_completion[j]);
    }
  }
  out.horizon = latest + 1;

  const int deferrals = static_cast<int>(out.deferred_action.size());
  out.rows = n + deferrals;
  out.cols = m;
  Eigen::VectorXd at_horizon(m);
  for (int j = 0; j < m; ++j) {
    at_horizon[j] = cost(weight[j], problem.actions[j].task.deadline, out.horizon);
  }
  for (int j = 0; j < m; ++j) {  // the rows valued (the others stay at -infinity)
    double* out_column = &out.storage(0, j);
    for (int i : listed ? problem.rows_of_action[j] : every) out_column[i] += at_horizon[j];
  }
  out.storage.block(n, 0, deferrals, m).setConstant(kNone);
  for (int k = 0; k < deferrals; ++k) {
    const int j = out.deferred_action[k];
    out.storage(n + k, j) =
        at_horizon[j] - cost(weight[j], problem.actions[j].task.deadline, deferred_completion[j]);
  }
}

}  // namespace fleetplan::dispatcher
