// The engine's estimates (a part of engine.h with its own state): expected finishes of actions,
// robots' expected free times and places, and the per-pair times of a round for the policies
// that value time (RoundProblem::arrival, span, delay; policies/timed_values.h). It reads the
// run's state (run_state.h) through a View and never changes it; its memo lasts one round.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "dispatcher/policies/policy.h"
#include "dispatcher/sim/run_state.h"

namespace fleetplan::dispatcher::sim_detail {

// Per-round memo: an action's expected finish, and the longest chain of
// durations from it (valid when the stamp is the round's).
struct Estimate {
  std::uint64_t stamp = 0;
  bool done = false;  // false while being estimated (a cycle of the estimate is cut there)
  double finish = 0;
  std::uint64_t chain_stamp = 0;
  double chain = 0;
};

// A robot's agenda as it is expected to be served: when and where it is free again.
struct RobotPlan {
  std::uint64_t stamp = 0;
  double free_at = 0;
  Location free_location;
};

class Estimates {
 public:
  // What it reads of the run (owned by the engine, which outlives it).
  struct View {
    const Scenario& scenario;
    const double& now;
    const std::vector<ActionState>& actions;
    const std::vector<RobotRun>& robots;
    const std::vector<TaskRun>& tasks;
    std::function<Location(int robot)> current_location;
    std::function<bool(int action)> ready;     // its predecessors and companions are there
    std::function<bool(int robot)> may_serve;  // in service, or out with a return to come
  };
  explicit Estimates(View view) : view_(std::move(view)) {}

  // A round's times: per action its ready time, task and tail; per robot its free time and held
  // work; per pair arrival, span and delay (where suitability > 0). Starts a fresh memo. With
  // keep > 0 (Policy::candidates_per_action: the policy values each action by its best `keep`
  // rows only), first drops the rows that cannot be among any action's best (select_rows).
  void fill_round_times(RoundProblem& problem, int keep = 0);
  // Compaction (compaction.cc): the memo is per round, and the actions are numbered anew.
  void forget() { std::vector<Estimate>().swap(estimates_); }

 private:
  // Where and when a row's robot would leave from.
  struct Origin {
    Location from;
    double leave = 0;
    double road_rest = 0;  // a road map trip it must finish first (minutes)
    int held = -1;         // the held work a win puts off
  };
  void prepare_round(RoundProblem& problem);  // per action and per row; origins_
  void select_rows(RoundProblem& problem, int keep);
  void fill_pair_times(RoundProblem& problem);
  void begin_estimates();
  double expected_finish(int action);
  double expected_ready(int action);  // its predecessors all expected done (>= now)
  double expected_completion(int task);
  void plan_robot(int robot);
  double earliest_arrival(int action);
  double tail_after(int rep);
  void group_extent(int rep, double* duration, double* distance) const;
  double travel_minutes(int robot, const Location& from, const Location& to) const;
  TaskTiming task_timing(int task) const;

  View view_;
  std::uint64_t estimate_stamp_ = 0;
  std::vector<Estimate> estimates_;  // per action
  std::vector<RobotPlan> robot_plans_;
  // The round being built: per row, and per action its binding group's work and travel.
  std::vector<Origin> origins_;
  std::vector<double> group_duration_, group_distance_;
};

}  // namespace fleetplan::dispatcher::sim_detail
