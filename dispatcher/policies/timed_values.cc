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
};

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
      throw std::invalid_argument(
          fmt::format("{}: expected a number >= 0, got '{}'", key, value));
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
  const double w = task_weight(task, now, options);
  double cost = w * (completion - now);
  if (options.deadlines && completion > task.deadline) {
    cost += w * (options.lateness_weight * (completion - task.deadline) + options.miss_penalty);
  }
  return cost;
}

TimedValues timed_values(const RoundProblem& problem, const TimedValueOptions& options) {
  const int n = static_cast<int>(problem.robots.size());
  const int m = static_cast<int>(problem.actions.size());
  const double now = problem.time;
  TimedValues out;

  // Costs of every allowed pair (before the horizon is known): completion time, waiting and
  // displaced work. -infinity marks a pair that is not allowed.
  Eigen::MatrixXd completion = Eigen::MatrixXd::Constant(n, m, kNone);
  Eigen::MatrixXd extra = Eigen::MatrixXd::Zero(n, m);  // waiting + displaced work
  std::vector<double> fastest_travel(m, std::numeric_limits<double>::infinity());
  std::vector<double> shortest_span(m, std::numeric_limits<double>::infinity());
  for (int i = 0; i < n; ++i) {
    const Candidate& robot = problem.robots[i];
    if (robot.prospective && (!options.plan_ahead || !problem.may_defer)) continue;
    for (int j = 0; j < m; ++j) {
      const OfferedAction& action = problem.actions[j];
      if (problem.suitability(i, j) <= 0 || !allowed(robot, action, now)) continue;
      const double arrival = problem.arrival(i, j);
      const double start = std::max(arrival, action.ready);
      const double span = problem.span(i, j);
      completion(i, j) = options.completion ? start + span + action.tail : start;
      if (options.waiting_cost) extra(i, j) += options.wait_weight * std::max(0.0, action.ready - arrival);
      if (options.displacement && robot.displaces && problem.delay(i, j) > 0) {
        extra(i, j) += completion_cost(robot.displaced_task,
                                       robot.displaced_completion + problem.delay(i, j), now,
                                       options) -
                       completion_cost(robot.displaced_task, robot.displaced_completion, now,
                                       options);
      }
      if (!robot.prospective) {
        fastest_travel[j] = std::min(fastest_travel[j], arrival - robot.free_at);
        shortest_span[j] = std::min(shortest_span[j], span);
      }
    }
  }
  // Deferral rows: actions not ready, for which the fastest robot free now would have to leave
  // only later than wake_minutes from now to arrive when they are ready.
  std::vector<double> deferred_completion;
  if (options.defer_unready && problem.may_defer) {
    for (int j = 0; j < m; ++j) {
      const OfferedAction& action = problem.actions[j];
      if (!std::isfinite(fastest_travel[j])) continue;
      const double leave = action.ready - fastest_travel[j];
      if (!(leave > now + options.wake_minutes)) continue;
      out.deferred_action.push_back(j);
      out.wake.push_back(leave);
      deferred_completion.push_back(options.completion
                                        ? action.ready + shortest_span[j] + action.tail
                                        : action.ready);
    }
  }
  // The horizon T: every allowed pair must be worth more than 0. f_j(T) - f_j(C) >= w_j (T - C)
  // (f_j rises at least at w_j per minute), so T > C_ij + extra_ij / w_j is enough.
  std::vector<double> weight(m);
  for (int j = 0; j < m; ++j) weight[j] = task_weight(problem.actions[j].task, now, options);
  double latest = now;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      if (completion(i, j) == kNone) continue;
      latest = std::max(latest, completion(i, j) + extra(i, j) / weight[j]);
    }
  }
  for (double c : deferred_completion) latest = std::max(latest, c);
  out.horizon = latest + 1;

  const int rows = n + static_cast<int>(out.deferred_action.size());
  out.values.setConstant(rows, m, kNone);
  std::vector<double> at_horizon(m);
  for (int j = 0; j < m; ++j) {
    at_horizon[j] = completion_cost(problem.actions[j].task, out.horizon, now, options);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      if (completion(i, j) == kNone) continue;
      out.values(i, j) =
          at_horizon[j] -
          completion_cost(problem.actions[j].task, completion(i, j), now, options) - extra(i, j);
    }
  }
  // Each action keeps its best `candidates_per_action` robots (the others cannot matter unless
  // all of those are busier elsewhere, and the round stays fast: no action is fought over by
  // the whole fleet).
  if (options.candidates_per_action > 0 && n > options.candidates_per_action) {
    const int keep = static_cast<int>(options.candidates_per_action);
    std::vector<double> column;
    for (int j = 0; j < m; ++j) {
      column.clear();
      for (int i = 0; i < n; ++i) {
        if (out.values(i, j) != kNone) column.push_back(out.values(i, j));
      }
      if (static_cast<int>(column.size()) <= keep) continue;
      std::nth_element(column.begin(), column.begin() + (keep - 1), column.end(),
                       std::greater<>());
      const double threshold = column[keep - 1];
      int kept = 0;
      for (int i = 0; i < n; ++i) {
        if (out.values(i, j) == kNone) continue;
        // ties at the threshold: the lower rows (robots in index order) stay
        if (out.values(i, j) > threshold || (out.values(i, j) == threshold && kept < keep)) {
          ++kept;
        } else {
          out.values(i, j) = kNone;
        }
      }
    }
  }
  for (std::size_t k = 0; k < out.deferred_action.size(); ++k) {
    const int j = out.deferred_action[k];
    out.values(n + static_cast<int>(k), j) =
        at_horizon[j] -
        completion_cost(problem.actions[j].task, deferred_completion[k], now, options);
  }
  return out;
}

}  // namespace fleetplan::dispatcher
