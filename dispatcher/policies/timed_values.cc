#include "dispatcher/policies/timed_values.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetplan::dispatcher {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();
// An action counts as not ready when its predecessors are expected later than this.
constexpr double kReadySlack = 1e-9;

bool allowed(const Candidate& robot, const OfferedAction& action) {
  if (robot.prospective) return true;
  switch (robot.availability) {
    case Availability::kAvailable:
      return true;
    case Availability::kInNormal:
      return action.emergency;
    case Availability::kInEmergency:
      return false;
  }
  return false;
}

}  // namespace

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
      if (problem.suitability(i, j) <= 0 || !allowed(robot, action)) continue;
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
  // Deferral rows: actions not ready, with a robot free now that could do them.
  std::vector<double> deferred_completion;
  if (options.defer_unready && problem.may_defer) {
    for (int j = 0; j < m; ++j) {
      const OfferedAction& action = problem.actions[j];
      if (!(action.ready > now + kReadySlack) || !std::isfinite(fastest_travel[j])) continue;
      out.deferred_action.push_back(j);
      const double start = action.ready + fastest_travel[j];
      deferred_completion.push_back(options.completion ? start + shortest_span[j] + action.tail
                                                       : start);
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
  for (std::size_t k = 0; k < out.deferred_action.size(); ++k) {
    const int j = out.deferred_action[k];
    out.values(n + static_cast<int>(k), j) =
        at_horizon[j] -
        completion_cost(problem.actions[j].task, deferred_completion[k], now, options);
  }
  return out;
}

}  // namespace fleetplan::dispatcher
