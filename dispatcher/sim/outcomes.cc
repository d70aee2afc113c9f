// The end of a run: open segments closed, the fate of every action and task, and a reason
// for every action not done - none is silently lost.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher::sim_detail {

void Engine::finalize(bool stopped) {
  SimulationResult& result = result_;
  for (int r = 0; r < static_cast<int>(robots_.size()); ++r) close_segment(r);
  const double end = now_;
  for (int id = 0; id < static_cast<int>(actions_.size()); ++id) {
    ActionState& state = actions_[id];
    // Execution of an action given back (a fault) and not finished since: lost work.
    if (state.status == ActionStatus::kOpen || state.status == ActionStatus::kImpossible ||
        state.status == ActionStatus::kReplaced) {
      for (int k : faults_.lost(id)) result_.segments[k].kind = SegmentKind::kAborted;
    }
    if (state.status == ActionStatus::kDone || state.status == ActionStatus::kImpossible ||
        state.status == ActionStatus::kReplaced)
      continue;
    const std::string holder =
        state.robot >= 0 ? fmt::format(" (held by {})", scenario_.robots[state.robot].name) : "";
    if (state.status == ActionStatus::kPending) {
      state.reason = fmt::format("task not released before the time limit {}", end);
    } else if (stopped) {
      state.reason = fmt::format("run stopped at the time limit {}{}", end, holder);
    } else if (state.status == ActionStatus::kOpen) {
      state.reason = temporal_.never_assigned_reason(id);  // a separation, if that was it
      if (state.reason.empty()) {
        state.reason =
            "never assigned: no round gave it to a robot (no positive value c * price_base * "
            "Priority - d, or every robot that could do it stayed busy)";
      }
    } else if (state.holding) {
      state.reason = fmt::format(
          "executed but never finished: a timed ordering keeps it running until an action that "
          "must end first is done, and that one never was{}",
          holder);
    } else if (state.preds_left > 0) {
      state.reason = fmt::format("never started: a predecessor was never done{}", holder);
    } else if (state.start_waits > 0) {
      state.reason = fmt::format(
          "never started: a timed ordering lets it start only after another action's start, "
          "which never came{}",
          holder);
    } else if (!temporal_.companions_present(id)) {
      state.reason = fmt::format(
          "never started: it needs {} present, and the robot reserved for that never stood at "
          "{}{}",
          fmt::join(state.action->present, ", "), state.action->location.name, holder);
    } else {
      state.reason = fmt::format("the run ended before it could start{}", holder);
    }
  }
  for (int t = 0; t < static_cast<int>(tasks_.size()); ++t) {
    TaskRun& task = tasks_[t];
    const double deadline = scenario_.tasks[t].deadline;
    // A run that ended on its own (not at the time limit) leaves open tasks open for good:
    // they miss any finite deadline, also one later than the end of the run.
    const bool never_done = !stopped && std::isfinite(deadline);
    if (task.released && !task.done && (deadline <= end || never_done) && !task.missed) {
      task.missed = true;
      Event event;
      event.time = deadline;
      event.kind = EventKind::kDeadlineMissed;
      event.task = scenario_.tasks[t].id;
      event.detail = deadline <= end ? "still open at its deadline"
                                     : "can never finish: the run ended with it open";
      result_.events.push_back(std::move(event));
    }
  }
  std::stable_sort(result_.events.begin(), result_.events.end(),
                   [](const Event& a, const Event& b) { return a.time < b.time; });

  result.actions.clear();
  for (const ActionState& state : actions_) {
    ActionOutcome outcome;
    outcome.task = scenario_.tasks[state.task].id;
    outcome.action = state.action->name;
    outcome.robot = state.robot >= 0 ? scenario_.robots[state.robot].name : std::string();
    outcome.done = state.status == ActionStatus::kDone;
    outcome.start = state.first_start;
    outcome.end = state.end;
    outcome.reason = state.reason;
    outcome.replaced = state.status == ActionStatus::kReplaced;
    result.actions.push_back(std::move(outcome));
  }
  result.tasks.clear();
  for (int t = 0; t < static_cast<int>(tasks_.size()); ++t) {
    const Task& spec = scenario_.tasks[t];
    TaskOutcome outcome;
    outcome.id = spec.id;
    outcome.emergency = spec.is_emergency();
    outcome.release = spec.release;
    outcome.deadline = spec.deadline;
    outcome.first_start = tasks_[t].first_start;
    outcome.completion = tasks_[t].done ? tasks_[t].completion : -1;
    outcome.done = tasks_[t].done;
    outcome.deadline_missed = tasks_[t].missed;
    result.tasks.push_back(std::move(outcome));
  }
  result.metrics = compute_metrics(scenario_, result);
}

}  // namespace fleetplan::dispatcher::sim_detail
