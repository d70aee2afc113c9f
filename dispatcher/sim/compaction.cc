// Compaction of a live session (docs/live.md, "Compaction"): a session left running for days
// must not keep every task it ever finished. The finished tasks leave the run - their outcomes,
// and the bars, events and rounds before them, folded into the result's CompactedRun, which
// the metrics start from - and the tasks and actions left are numbered anew, in the same order,
// so that every later round, agenda and queued event comes out as it would have without
// compaction (tests/dispatcher/live/compaction_test.cc replays sessions both ways).
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <unordered_map>

#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher::sim_detail {
namespace {

// Actions point into their task's graph (ActionState::action): a task moved down the list must
// take its graph's buffers with it.
static_assert(std::is_nothrow_move_assignable_v<Task>);

bool settled(ActionStatus status) {
  return status == ActionStatus::kDone || status == ActionStatus::kImpossible ||
         status == ActionStatus::kReplaced;
}

}  // namespace

// Finished, and nothing that stays counts on it: every action done, impossible or replaced, no
// ordering or completion wait across tasks, no robot holding, travelling to, standing at or
// reserved for one of its actions (`pinned`).
bool Engine::removable(int t, const std::vector<char>& pinned) const {
  const TaskRun& task = tasks_[t];
  if (!task.released || task.from_source || !task.awaits.empty()) return false;
  for (int id : task.actions) {
    const ActionState& state = actions_[id];
    if (!settled(state.status) || pinned[id] || !state.completion_waiters.empty()) return false;
    for (int other : state.successors) {
      if (actions_[other].task != t) return false;
    }
    for (int other : state.predecessors) {
      if (actions_[other].task != t) return false;
    }
  }
  return true;
}

// The task's outcome and its actions' into the compacted figures, as finalize() would count them
// at the end of the session (outcomes.cc): an open task misses any finite deadline.
void Engine::fold_task(int t, std::set<std::string>& failed) {
  CompactedRun& folded = result_.compacted;
  const Task& spec = scenario_.tasks[t];
  const TaskRun& task = tasks_[t];
  for (int id : task.actions) {
    const ActionState& state = actions_[id];
    if (state.status == ActionStatus::kDone) {
      folded.makespan = std::max(folded.makespan, state.end);
      if (state.robot >= 0) ++folded.robots[state.robot].actions_done;
    } else {
      if (state.status != ActionStatus::kReplaced) ++folded.actions_not_done;
      for (int k : faults_.lost(id)) result_.segments[k].kind = SegmentKind::kAborted;
    }
  }
  ++folded.tasks_total;
  if (task.first_start >= 0) {
    ++folded.tasks_started;
    folded.response_sum += task.first_start - spec.release;
    if (spec.is_emergency()) {
      ++folded.emergencies_started;
      folded.emergency_response_sum += task.first_start - spec.release;
    }
  }
  if (task.done) {
    ++folded.tasks_done;
    folded.completion_sum += task.completion - spec.release;
  }
  if (task.missed || (!task.done && std::isfinite(spec.deadline))) ++folded.deadline_misses;
  if (failed.erase(spec.id) > 0 && task.done) ++folded.tasks_recovered;
  folded.actions += task.actions.size();
  ++folded.tasks;
}

// The events and rounds so far, and the bars before the first one an unfinished action's
// attempts still count on (faults.h), into the compacted figures - the bars in their order, so
// each robot's sums are those compute_metrics() would add up.
void Engine::fold_history(std::set<std::string>& failed) {
  CompactedRun& folded = result_.compacted;
  for (const Event& event : result_.events) {
    folded.robot_faults += event.kind == EventKind::kRobotFailed;
    folded.action_failures += event.kind == EventKind::kActionFailed;
    folded.replans += event.kind == EventKind::kTaskReplanned;
    if (event.kind == EventKind::kActionFailed) failed.insert(event.task);
  }
  folded.events += result_.events.size();
  std::vector<Event>().swap(result_.events);
  folded.rounds += result_.rounds.size();
  std::vector<RoundStatistics>().swap(result_.rounds);

  std::unordered_map<std::string, int> robot_of;
  for (int r = 0; r < static_cast<int>(scenario_.robots.size()); ++r) {
    robot_of.emplace(scenario_.robots[r].name, r);
  }
  const std::size_t end =
      std::min<std::size_t>(result_.segments.size(), static_cast<std::size_t>(faults_.first_bar()));
  for (std::size_t k = 0; k < end; ++k) {
    Segment& segment = result_.segments[k];
    const auto it = robot_of.find(segment.robot);
    if (segment.kind == SegmentKind::kDown || it == robot_of.end()) {
      folded.down.push_back(std::move(segment));  // clipped at the makespan at the end
      continue;
    }
    add_bar(segment, folded.robots[it->second], folded.lost_work);
  }
  result_.segments.erase(result_.segments.begin(),
                         result_.segments.begin() + static_cast<std::ptrdiff_t>(end));
  folded.segments += end;
  faults_.bars_folded(static_cast<int>(end));
}

std::vector<std::string> Engine::compact() {
  std::vector<std::string> removed;
  // A world (task source, replanner) keeps the steps by their numbers (RunProgress).
  if (options_.task_source || options_.replan || !replanned_graphs_.empty()) return removed;
  const int task_count = static_cast<int>(tasks_.size());
  const int action_count = static_cast<int>(actions_.size());

  std::vector<char> pinned(action_count, 0);
  for (const RobotRun& robot : robots_) {
    for (int id : robot.agenda) pinned[id] = 1;
    if (robot.target >= 0) pinned[robot.target] = 1;
    if (robot.segment_open && robot.segment_action >= 0) pinned[robot.segment_action] = 1;
  }
  temporal_.pin_reserved(pinned);
  std::vector<char> queued(task_count, 0);
  for (const QueuedEvent& event : queue_.items()) {
    if (event.kind == QueuedKind::kRelease || event.kind == QueuedKind::kOffer) {
      queued[event.index] = 1;
    }
  }

  CompactedRun& folded = result_.compacted;
  for (int r = static_cast<int>(folded.robots.size()); r < static_cast<int>(robots_.size()); ++r) {
    folded.robots.push_back(RobotMetrics{scenario_.robots[r].name});
  }
  std::set<std::string> failed(folded.failed_tasks.begin(), folded.failed_tasks.end());
  // A done action's attempts are never lost work: the bars it kept are let go.
  for (int id = 0; id < action_count; ++id) {
    if (actions_[id].status == ActionStatus::kDone) faults_.lost(id);
  }
  fold_history(failed);  // before the tasks: their failures are among the events

  Renumbering numbers;
  numbers.task.assign(task_count, -1);
  numbers.action.assign(action_count, -1);
  int next_task = 0;
  for (int t = 0; t < task_count; ++t) {
    if (!queued[t] && removable(t, pinned)) {
      fold_task(t, failed);
      removed.push_back(scenario_.tasks[t].id);
    } else {
      numbers.task[t] = next_task++;
    }
  }
  folded.failed_tasks.assign(failed.begin(), failed.end());
  if (removed.empty()) return removed;
  int next_action = 0;
  for (int id = 0; id < action_count; ++id) {
    if (numbers.task[actions_[id].task] >= 0) numbers.action[id] = next_action++;
  }
  renumber(numbers);
  return removed;
}

// Every task and action number the engine and its parts keep, renumbered; what left is dropped.
void Engine::renumber(const Renumbering& numbers) {
  numbers.move_tasks(scenario_.tasks);  // a moved Task keeps its actions' buffer (run_state.h)
  numbers.move_tasks(tasks_);
  for (TaskRun& task : tasks_) {
    numbers.actions_in(task.actions);
    numbers.actions_in(task.awaits);
  }
  numbers.move_actions(actions_);
  for (ActionState& state : actions_) {
    state.task = numbers.new_task(state.task);
    numbers.actions_in(state.successors);
    numbers.actions_in(state.predecessors);
    state.group_rep = numbers.new_action(state.group_rep);
    numbers.actions_in(state.group);
    numbers.tasks_in(state.completion_waiters);
    for (auto* timed : {&state.on_start, &state.on_end}) {
      std::size_t kept = 0;
      for (const auto& [to, at_end] : *timed) {
        if (numbers.new_action(to) >= 0) (*timed)[kept++] = {numbers.new_action(to), at_end};
      }
      timed->resize(kept);
    }
  }
  for (RobotRun& robot : robots_) {
    numbers.actions_in(robot.agenda);
    robot.target = numbers.new_action(robot.target);
    if (robot.segment_action >= 0) robot.segment_action = numbers.new_action(robot.segment_action);
  }
  for (QueuedEvent& event : queue_.items()) {
    if (event.kind == QueuedKind::kRelease || event.kind == QueuedKind::kOffer) {
      event.index = numbers.new_task(event.index);
    }
  }
  queue_.reorder();  // the same order: the numbers of queued tasks keep theirs
  std::size_t kept = 0;
  for (const auto& [t, index] : done_steps_) {
    if (numbers.new_task(t) >= 0) done_steps_[kept++] = {numbers.new_task(t), index};
  }
  done_steps_.resize(kept);
  faults_.renumber(numbers);
  temporal_.renumber(numbers);
  estimates_.forget();
  offers_.renumber(numbers);
}

}  // namespace fleetplan::dispatcher::sim_detail
