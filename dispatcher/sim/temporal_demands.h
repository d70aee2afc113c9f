// What a temporal plan's graph asks of the allocation (separation.h), as a part of the engine
// (engine.h) with its own state: per action the actions it must never share a robot with, its
// companion steps and what must start before it ends; per robot the actions it is reserved for
// (Action::present). It reads the run's state (run_state.h) through a View; what it finds that
// the engine must act on (actions that became impossible, robots to re-decide) it returns.
//
// Separation is enforced where a round's problem is built (offers.cc): a robot blocked from a
// group gets c_ij = 0 for it, so every policy - auction, greedy, optimal-round and any other -
// keeps it without knowing. A robot that holds X, or is bound to it by a binding group, cannot
// take Y while X is unfinished, and the reverse; nor may it take X when it is the only robot left
// that could do Y (then Y would never find a second robot). A fault gives X back to the auction
// and lifts the block with it; a preempted X is still held and still blocks.
//
// Present robots (Action::present): when the companion step is done, its robot is reserved for
// the action - it takes part in no round, does only what must start before the action ends
// (its other held work waits), goes to the action's location and waits there (a wait segment of
// that action: waiting time in the metrics, a wait bar in the Gantt chart) until the action ends.
// The action starts only when every reserved robot stands there. A reserved robot that fails keeps
// its reservation and comes back to it when it recovers; one that leaves for good makes the
// action impossible (if not started yet), with the reason.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "dispatcher/sim/renumbering.h"
#include "dispatcher/sim/run_state.h"

namespace fleetplan::dispatcher::sim_detail {

class TemporalDemands {
 public:
  // What it reads of the run (owned by the engine, which outlives it).
  struct View {
    const Scenario& scenario;
    const std::vector<ActionState>& actions;
    const std::vector<RobotRun>& robots;
    const std::vector<TaskRun>& tasks;
    std::function<bool(int robot)> may_serve;  // in service, or out with a return to come
  };
  // (action, why it can never be done), for the engine to propagate.
  using Impossible = std::vector<std::pair<int, std::string>>;

  explicit TemporalDemands(View view) : view_(std::move(view)) {}

  // Task t's actions were indexed (global ids in tasks[t].actions): its separations, companion
  // steps and what must precede its actions' ends.
  void index_task(int t);
  bool temporal(int task) const {
    return task < static_cast<int>(temporal_.size()) && temporal_[task];
  }

  // Every companion step done and its robot waiting, reserved, at the action's location (true
  // for an action without companions).
  bool companions_present(int action) const;
  // Whether robot r may not take the group `rep` stands for: it holds an action separated from
  // a member, or it is the only robot left for such an action on offer.
  bool separation_blocks(int robot, int rep) const;
  // Why nobody can ever satisfy the group's separations (empty: somebody can).
  std::string separation_conflict(int rep) const;
  // The open groups among `reps` whose separations nobody can satisfy any more, member by member.
  Impossible unsatisfiable(const std::vector<int>& reps) const;
  // Why an open action was never assigned, when a separation is the reason (else empty).
  std::string never_assigned_reason(int action) const;
  bool has_companions(int action) const { return !demands(action).companions.empty(); }

  // Reservations (Action::present).
  void reserve(int robot, int step);  // robot's companion step `step` is done
  // The action ended or can never be done: the robots reserved for it are free (returned, to be
  // re-decided).
  std::vector<int> release_reservations(int action);
  // The robot left for good: what it stayed for can never start (returned).
  Impossible drop_reservations(int robot);
  bool reserved(int robot) const { return !reservations(robot).empty(); }
  void forget_robot(int robot);  // it joins again afresh (live mode): no reservation is left
  int reserved_target(int robot) const;  // the first action it stays for, or -1
  bool reserved_for(int robot, int action) const;
  // A reserved robot may still do what must start before the action it stays for ends.
  bool reserved_may_do(int robot, int action) const;

  // Compaction (compaction.cc): the actions robots stay for are marked in `pinned` (their
  // tasks stay); then everything under the new numbers.
  void pin_reserved(std::vector<char>& pinned) const;
  void renumber(const Renumbering& numbers);
  // The snapshot of a live run (engine_snapshot.cc).
  template <class Archive>
  void serialize(Archive& archive, unsigned version);

 private:
  struct ActionDemands {
    std::vector<std::pair<int, std::string>> separated;  // never on its robot at once, and why
    std::vector<int> companions;                         // the present robots' steps before it
    std::vector<int> reserves_for;  // the actions this one is the companion step of
    std::vector<int> must_precede;  // actions whose start must come before its end
  };
  const ActionDemands& demands(int action) const;
  const std::vector<int>& reservations(int robot) const;

  View view_;
  std::vector<ActionDemands> actions_;          // per global action id (ids past the end: none)
  std::vector<std::vector<int>> reserved_for_;  // per robot
  std::vector<char> temporal_;  // per task: its graph asks something of the allocation
};

}  // namespace fleetplan::dispatcher::sim_detail
