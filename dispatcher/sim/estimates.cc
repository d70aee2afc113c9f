// Expected times for policies that value time (policies/timed_values.h): when each action is
// expected to finish, when each robot is expected to be free and where, and the per-pair times
// of a RoundProblem (arrival, span, the delay a win causes to held work).
//
// The estimates follow the agendas as the robots will serve them if nothing changes: a robot
// ends its current action (started: its start plus what remained; travelling: on arrival plus
// the duration), then its other held actions in agenda order, each after the trip there at its
// speed and not before the action's predecessors are expected done. An action on offer is
// expected to start when its predecessors are done and the first robot able to do it could be
// there (each from the end of its agenda), and to take its duration. Where
// two robots' agendas wait on each other (a cycle of the estimate, not of the plan), the action
// met the second time is taken as starting when its predecessors are done.
//
// Estimates are memoised per round (estimate_stamp_): a round costs time in what it looks at,
// not in the whole history of the run.
#include <algorithm>
#include <cmath>
#include <limits>

#include "dispatcher/sim/estimates.h"
#include "dispatcher/sim/row_selection.h"

namespace fleetplan::dispatcher::sim_detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

double Estimates::travel_minutes(int r, const Location& from, const Location& to) const {
  const Robot& robot = view_.scenario.robots[r];
  if (robot.is_fixed()) return 0;
  return view_.scenario.map.distance(from, to) / robot.speed;
}

TaskTiming Estimates::task_timing(int t) const {
  const Task& task = view_.scenario.tasks[t];
  return TaskTiming{task.release, task.deadline, task.is_emergency()};
}

void Estimates::begin_estimates() {
  ++estimate_stamp_;
  estimates_.resize(view_.actions.size());
  robot_plans_.resize(view_.robots.size());
}

double Estimates::expected_ready(int a) {
  double ready = view_.now;
  for (int p : view_.actions[a].predecessors) ready = std::max(ready, expected_finish(p));
  return ready;
}

double Estimates::expected_finish(int a) {
  const ActionState& state = view_.actions[a];
  if (state.status == ActionStatus::kDone) return state.end;
  Estimate& memo = estimates_[a];
  if (memo.stamp == estimate_stamp_) {
    if (memo.done) return memo.finish;
    // Met again while being estimated: a cycle of the estimate, broken here.
    return view_.now + state.remaining;
  }
  memo.stamp = estimate_stamp_;
  memo.done = false;
  double finish = 0;
  if (state.status == ActionStatus::kHeld && state.robot >= 0 && view_.may_serve(state.robot)) {
    plan_robot(state.robot);
    finish = estimates_[a].done ? estimates_[a].finish : expected_ready(a) + state.remaining;
  } else if (state.status == ActionStatus::kOpen) {
    finish = std::max(expected_ready(a), earliest_arrival(a)) + state.remaining;
  } else {
    finish = expected_ready(a) + state.remaining;
  }
  estimates_[a].finish = finish;
  estimates_[a].done = true;
  return finish;
}

// An action on offer: the earliest any robot that can do its binding group could be there, each
// from the end of its agenda (an idle robot: now, where it is).
double Estimates::earliest_arrival(int a) {
  const ActionState& rep = view_.actions[view_.actions[a].group_rep];
  double earliest = kInfinity;
  for (int r = 0; r < static_cast<int>(rep.suitability.size()); ++r) {
    if (rep.suitability[r] <= 0 || view_.robots[r].state == RobotState::kFailed) continue;
    plan_robot(r);
    const RobotPlan& plan = robot_plans_[r];
    earliest = std::min(earliest, plan.free_at + travel_minutes(r, plan.free_location,
                                                                view_.actions[a].action->location));
  }
  return std::isfinite(earliest) ? earliest : view_.now;
}

// The robot's agenda as it would serve it: sets each held action's expected finish and the
// robot's expected free time and place.
void Estimates::plan_robot(int r) {
  RobotPlan& plan = robot_plans_[r];
  if (plan.stamp == estimate_stamp_) return;
  plan.stamp = estimate_stamp_;
  const RobotRun& robot = view_.robots[r];
  // A travelling robot is reckoned from the end of its trip (on a road map, a point between two
  // waypoints is no place to measure from).
  const bool travelling = robot.state == RobotState::kTravelling;
  double t = travelling ? std::max(view_.now, robot.arrive) : view_.now;
  Location at = travelling ? robot.destination : view_.current_location(r);
  plan.free_at = t;  // what a cycle of the estimate through this robot sees meanwhile
  plan.free_location = at;
  const auto set = [&](int a, double finish) {
    Estimate& memo = estimates_[a];
    memo.stamp = estimate_stamp_;
    memo.finish = finish;
    memo.done = true;
  };
  int current = -1;
  if (robot.target >= 0 && view_.actions[robot.target].robot == r &&
      view_.actions[robot.target].status == ActionStatus::kHeld) {
    current = robot.target;
    const ActionState& state = view_.actions[current];
    if (robot.state == RobotState::kExecuting) {
      t = state.holding ? view_.now : std::max(view_.now, robot.exec_start + state.remaining);
    } else {
      double arrive = view_.now;
      if (robot.state == RobotState::kTravelling) arrive = std::max(view_.now, robot.arrive);
      estimates_[current].stamp = estimate_stamp_;  // a cycle through it falls back
      estimates_[current].done = false;
      t = std::max(arrive, expected_ready(current)) + state.remaining;
    }
    at = state.action->location;
    set(current, t);
  }
  for (int a : robot.agenda) {
    if (a == current) continue;
    const ActionState& state = view_.actions[a];
    estimates_[a].stamp = estimate_stamp_;
    estimates_[a].done = false;
    const double arrive = t + travel_minutes(r, at, state.action->location);
    t = std::max(arrive, expected_ready(a)) + state.remaining;
    at = state.action->location;
    set(a, t);
  }
  plan.free_at = t;
  plan.free_location = at;
}

// Minutes of work after the binding group `rep` stands for: the longest chain of durations
// through the actions that depend on a member and are not members themselves.
double Estimates::tail_after(int rep) {
  const std::vector<int>& group = view_.actions[rep].group;
  // Longest chain from an action (its own duration included), memoised in the estimates.
  const auto chain = [&](auto&& self, int a) -> double {
    Estimate& memo = estimates_[a];
    if (memo.chain_stamp == estimate_stamp_) return memo.chain;
    double longest = 0;
    for (int s : view_.actions[a].successors) longest = std::max(longest, self(self, s));
    memo.chain_stamp = estimate_stamp_;
    memo.chain = view_.actions[a].remaining + longest;
    return memo.chain;
  };
  double tail = 0;
  for (int member : group) {
    for (int s : view_.actions[member].successors) {
      if (view_.actions[s].group_rep == rep) continue;
      tail = std::max(tail, chain(chain, s));
    }
  }
  return tail;
}

// Expected completion of a task: the latest expected finish of its actions not done.
double Estimates::expected_completion(int t) {
  double completion = view_.now;
  for (int a : view_.tasks[t].actions) {
    const ActionStatus status = view_.actions[a].status;
    if (status == ActionStatus::kImpossible || status == ActionStatus::kReplaced) continue;
    completion = std::max(completion, expected_finish(a));
  }
  return completion;
}

// The group's durations, and the distance travelled between its members in order.
void Estimates::group_extent(int rep, double* duration, double* distance) const {
  *duration = 0;
  *distance = 0;
  const std::vector<int>& group = view_.actions[rep].group;
  for (std::size_t k = 0; k < group.size(); ++k) {
    *duration += view_.actions[group[k]].remaining;
    if (k > 0) {
      *distance += view_.scenario.map.distance(view_.actions[group[k - 1]].action->location,
                                               view_.actions[group[k]].action->location);
    }
  }
}

// The times of the round problem for the policies that value time: per action its ready time,
// task and tail; per robot its free time and held work; per pair arrival, span and delay.
void Estimates::fill_round_times(RoundProblem& problem, int keep) {
  prepare_round(problem);
  if (keep > 0 && static_cast<int>(problem.robots.size()) > keep) select_rows(problem, keep);
  fill_pair_times(problem);
}

void Estimates::prepare_round(RoundProblem& problem) {
  begin_estimates();
  const int n = static_cast<int>(problem.robots.size());
  const int m = static_cast<int>(problem.actions.size());
  group_duration_.assign(m, 0.0);
  group_distance_.assign(m, 0.0);
  for (int j = 0; j < m; ++j) {
    OfferedAction& offered = problem.actions[j];
    const int id = offered.id;
    offered.task = task_timing(view_.actions[id].task);
    offered.ready = expected_ready(id);
    offered.tail = tail_after(id);
    group_extent(id, &group_duration_[j], &group_distance_[j]);
  }
  origins_.assign(n, Origin{});
  for (int i = 0; i < n; ++i) {
    Candidate& candidate = problem.robots[i];
    const int r = candidate.robot;
    const RobotRun& run = view_.robots[r];
    Origin& o = origins_[i];
    o.leave = view_.now;
    if (candidate.prospective) {
      plan_robot(r);
      o.leave = robot_plans_[r].free_at;
      o.from = robot_plans_[r].free_location;
    } else if (run.state == RobotState::kTravelling && view_.scenario.map.is_road_map()) {
      o.road_rest = std::max(0.0, run.arrive - view_.now);
      o.from = run.destination;
    } else {
      o.from = view_.current_location(r);
    }
    candidate.free_at = o.leave;
    // The held work a win puts off: a waiting robot's action, or the one an emergency preempts.
    if (!candidate.prospective && run.target >= 0 && view_.actions[run.target].robot == r) {
      o.held = run.target;
      candidate.displaces = true;
      candidate.displaced_task = task_timing(view_.actions[o.held].task);
      candidate.displaced_completion = expected_completion(view_.actions[o.held].task);
    }
  }
}

// The rows worth valuing per action (row_selection.h); a row listed for none leaves the round.
void Estimates::select_rows(RoundProblem& problem, int keep) {
  const int n = static_cast<int>(problem.robots.size());
  const int m = static_cast<int>(problem.actions.size());
  std::vector<SelectionRow> rows(n);
  for (int i = 0; i < n; ++i) {
    const Origin& o = origins_[i];
    const Candidate& candidate = problem.robots[i];
    const Robot& robot = view_.scenario.robots[candidate.robot];
    SelectionRow& row = rows[i];
    row.from = o.from.point;
    row.leave = o.leave + o.road_rest;
    row.free_at = candidate.free_at;
    row.speed = robot.is_fixed() ? 0 : robot.speed;
    row.plain =
        o.held < 0 && (candidate.prospective || candidate.availability == Availability::kAvailable);
    row.prospective = candidate.prospective;
  }
  std::vector<SelectionAction> actions(m);
  for (int j = 0; j < m; ++j) {
    const OfferedAction& offered = problem.actions[j];
    actions[j] = {view_.actions[offered.id].action->location.point, offered.ready,
                  group_duration_[j], group_distance_[j], offered.tail};
  }
  RowTravel road_travel;
  if (view_.scenario.map.is_road_map()) {
    road_travel = [&](int i, int j) {
      return travel_minutes(problem.robots[i].robot, origins_[i].from,
                            view_.actions[problem.actions[j].id].action->location);
    };
  }
  std::vector<std::vector<int>> listed =
      sim_detail::select_rows(rows, actions, problem.suitability, keep, road_travel);
  // The rows listed somewhere, numbered anew in their order.
  std::vector<int> number(n, -1), kept;
  for (const std::vector<int>& column : listed) {
    for (int i : column) number[i] = 0;
  }
  for (int i = 0; i < n; ++i) {
    if (number[i] < 0) continue;
    number[i] = static_cast<int>(kept.size());
    kept.push_back(i);
  }
  for (std::vector<int>& column : listed) {
    for (int& i : column) i = number[i];
  }
  problem.rows_of_action = std::move(listed);
  if (kept.empty() || static_cast<int>(kept.size()) == n) return;  // nothing to value, or all
  for (int k = 0; k < static_cast<int>(kept.size()); ++k) {
    problem.robots[k] = problem.robots[kept[k]];
    origins_[k] = origins_[kept[k]];
  }
  problem.robots.resize(kept.size());
  origins_.resize(kept.size());
  const Eigen::MatrixXd suitability = problem.suitability(kept, Eigen::all);
  problem.suitability = suitability;
}

void Estimates::fill_pair_times(RoundProblem& problem) {
  const int n = static_cast<int>(problem.robots.size());
  const int m = static_cast<int>(problem.actions.size());
  problem.arrival.setConstant(n, m, kInfinity);
  problem.span.setZero(n, m);
  problem.delay.setZero(n, m);
  const bool listed = !problem.rows_of_action.empty();
  for (int j = 0; j < m; ++j) {  // column by column, as the matrices are laid out
    const int id = problem.actions[j].id;
    const Location& where = view_.actions[id].action->location;
    const bool action_ready = view_.ready(id);
    const int count = listed ? static_cast<int>(problem.rows_of_action[j].size()) : n;
    for (int k = 0; k < count; ++k) {
      const int i = listed ? problem.rows_of_action[j][k] : k;
      if (problem.suitability(i, j) <= 0) continue;
      const Candidate& candidate = problem.robots[i];
      const int r = candidate.robot;
      const Robot& robot = view_.scenario.robots[r];
      const RobotRun& run = view_.robots[r];
      const Origin& o = origins_[i];
      const int held = o.held;
      const double speed = robot.is_fixed() ? 0 : robot.speed;
      double arrival = o.leave + o.road_rest + travel_minutes(r, o.from, where);
      const bool after_held = !candidate.prospective && run.state == RobotState::kExecuting &&
                              held >= 0 && !action_ready;
      if (after_held) {
        // An executing robot is preempted only for a ready emergency: it finishes first.
        arrival =
            expected_finish(held) + travel_minutes(r, view_.actions[held].action->location, where);
      }
      problem.arrival(i, j) = arrival;
      problem.span(i, j) = group_span(group_duration_[j], group_distance_[j], speed);
      if (held >= 0 && !after_held) {
        const int last = view_.actions[id].group.back();
        const double back = std::max(arrival, problem.actions[j].ready) + problem.span(i, j) +
                            travel_minutes(r, view_.actions[last].action->location,
                                           view_.actions[held].action->location);
        // The held action would have started at its ready time (a waiting robot is there), or
        // goes on now (an executing one is paused).
        const double would_start = run.state == RobotState::kExecuting
                                       ? view_.now
                                       : std::max(view_.now, expected_ready(held));
        problem.delay(i, j) = std::max(0.0, back - would_start);
      }
    }
  }
}

}  // namespace fleetplan::dispatcher::sim_detail
