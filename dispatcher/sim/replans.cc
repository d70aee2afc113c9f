// Action failures and planning a task again (docs/world.md, "Failures").
//
// An executing action fails - a scenario `action_failed` event while it runs, a draw of
// Scenario::failure_probability at its start (it fails at its end), or live mode's `failed`.
// Its effects did not happen: the robot stops where it is (the execution is lost work) and
// the task is planned again from the world as it is (SimulationOptions::replan): its actions
// not started are replaced by the new plan's, and the steps of the new plan wait for the steps
// in flight they depend on, as at a release. A task whose plan counted on a replaced step (an
// ordering across tasks) is planned again too. Without a replanner, or when the replanner does
// not plan this task (nullopt), the failed action is offered again and started afresh. A task
// that can no longer be achieved is reported with the planner's reason; nothing else stops.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <set>

#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher::sim_detail {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

void Engine::schedule_action_failures() {
  failure_rng_.seed(scenario_.seed);
  for (int i = 0; i < static_cast<int>(scenario_.action_failures.size()); ++i) {
    push(scenario_.action_failures[i].time, QueuedKind::kActionFailure, i, 0);
  }
}

// The named action (or a later plan's action of that name, "pick@2") fails if it is executing
// now; an action that is not executing then is not affected.
void Engine::apply_action_failure(int index) {
  const ActionFailure& failure = scenario_.action_failures[index];
  for (int t = 0; t < static_cast<int>(tasks_.size()); ++t) {
    if (scenario_.tasks[t].id != failure.task) continue;
    for (int id : tasks_[t].actions) {
      const std::string& name = actions_[id].action->name;
      const bool named = name == failure.action || name.rfind(failure.action + "@", 0) == 0;
      const int r = actions_[id].robot;
      if (!named || actions_[id].status != ActionStatus::kHeld || r < 0) continue;
      if (robots_[r].target != id || robots_[r].state != RobotState::kExecuting) continue;
      fail_action(r, failure.reason.empty() ? "failed (scenario event)" : failure.reason);
      return;
    }
  }
}

bool Engine::draw_failure(int action) {
  if (scenario_.failure_probability.empty() || external_) return false;
  const auto it = scenario_.failure_probability.find(actions_[action].action->capability);
  if (it == scenario_.failure_probability.end() || it->second <= 0) return false;
  return std::uniform_real_distribution<double>(0, 1)(failure_rng_) < it->second;
}

void Engine::fail_action(int r, const std::string& reason) {
  const int id = robots_[r].target;
  const int t = actions_[id].task;
  emit(EventKind::kActionFailed, r, id, reason);
  actions_[id].fails = false;
  // The robot stops; the execution is thrown away (a new attempt starts afresh).
  // The lost work is marked when it starts afresh (begin_attempt) or at the end (finalize).
  give_back(r, {actions_[id].group_rep}, "failed: " + reason, /*keep_partial=*/false);
  if (options_.replan) {
    const auto t0 = std::chrono::steady_clock::now();
    replan_task(t, fmt::format("{} failed at {:.3f} ({})", actions_[id].action->name, now_, reason));
    result_.replanning_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
}

// Planning task t again: its actions not started are replaced by the new plan's. So are those
// of every task whose plan counted on a replaced step (transitively); all of them leave the
// world's projection first, t is planned again, then the others in release order, each from
// the world the ones before it now leave.
void Engine::replan_task(int t, const std::string& why) {
  std::vector<int> order;  // the tasks to plan again
  std::vector<std::vector<int>> rests;
  std::set<int> seen;
  std::vector<int> work{t};
  while (!work.empty()) {
    const int u = work.back();
    work.pop_back();
    if (!seen.insert(u).second || tasks_[u].done) continue;
    std::vector<int> rest;  // not started (a paused one is started: it resumes)
    for (int id : tasks_[u].actions) {
      const ActionStatus status = actions_[id].status;
      if ((status == ActionStatus::kOpen || status == ActionStatus::kHeld ||
           status == ActionStatus::kPending) &&
          !actions_[id].started) {
        rest.push_back(id);
        for (int succ : actions_[id].successors) work.push_back(actions_[succ].task);
        for (int waiter : actions_[id].completion_waiters) work.push_back(waiter);
      }
    }
    order.push_back(u);
    rests.push_back(std::move(rest));
  }
  if (order.empty()) return;
  // Without a plan made again for t, nothing changes (its failed action is offered again).
  {
    RunProgress now = progress();
    std::set<int> leaving;
    for (const auto& rest : rests) leaving.insert(rest.begin(), rest.end());
    std::erase_if(now.in_flight, [&](const std::pair<int, int>& step) {
      return leaving.count(tasks_[step.first].actions[step.second]) > 0;
    });
    probe_ = options_.replan(t, scenario_.tasks[t], now_, now);
    if (!probe_) return;
  }
  const std::string replaced = "replaced: the task was planned again (" + why + ")";
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (int id : rests[k]) retire(id, replaced);
    TaskRun& task = tasks_[order[k]];
    // Its completion waited on other tasks' steps for the old plan's goal: the new plan says anew.
    for (int awaited : task.awaits) {
      if (actions_[awaited].status == ActionStatus::kDone) continue;  // counted off already
      std::erase(actions_[awaited].completion_waiters, order[k]);
      --task.left;
    }
    task.awaits.clear();
    ++task.plans;
  }
  // t first (its plan was made without the others' rest), then the others in release order, each
  // from the world the ones before it now leave.
  std::vector<std::pair<int, double>> by_release;
  for (int u : order) by_release.emplace_back(u, u == t ? -kInfinity : scenario_.tasks[u].release);
  std::stable_sort(by_release.begin(), by_release.end(),
                   [](const auto& a, const auto& b) { return a.second < b.second; });
  for (const auto& [u, release] : by_release) {
    std::optional<PlannedTask> given;
    if (u == t) {
      given = std::move(probe_);  // planned above, from the same world: nothing finished since
    } else {
      given = options_.replan(u, scenario_.tasks[u], now_, progress());  // timed by fail_action
    }
    install_plan(u, std::move(given),
                 u == t ? why : fmt::format("{} was planned again", scenario_.tasks[t].id));
  }
}

// An action not started leaves the run: its task was planned again.
void Engine::retire(int id, const std::string& reason) {
  ActionState& state = actions_[id];
  if (state.status == ActionStatus::kHeld && state.robot >= 0) drop_held(id, reason);
  state.status = ActionStatus::kReplaced;
  state.reason = reason;
  state.robot = -1;
  release_reservations(id);
  for (int succ : state.successors) --actions_[succ].preds_left;
  state.successors.clear();
  for (int waiter : state.completion_waiters) {
    std::erase(tasks_[waiter].awaits, id);
    --tasks_[waiter].left;
  }
  state.completion_waiters.clear();
  --tasks_[state.task].left;
}

// The plan made again for task u joins it and goes on offer (like a release).
void Engine::install_plan(int u, std::optional<PlannedTask> given, const std::string& why) {
  TaskRun& task = tasks_[u];
  if (!given) {
    task.reason = "not planned again after " + why;
    emit_task(EventKind::kTaskReplanned, u, task.reason);
    emit_task(EventKind::kTaskFailed, u, task.reason);
    return;
  }
  if (!given->ok) {
    task.reason = "cannot be achieved any more: " + given->reason() + " (after " + why + ")";
    emit_task(EventKind::kTaskReplanned, u, task.reason);
    emit_task(EventKind::kTaskFailed, u, task.reason);
    return;
  }
  replanned_graphs_.push_back(std::move(given->graph));
  const ActionGraph& graph = replanned_graphs_.back();
  const int first_index = static_cast<int>(task.actions.size());
  const int base = index_actions(u, graph);
  const int count = static_cast<int>(graph.actions.size());
  task.left += count;
  link_new_dependencies(u, given->after, first_index);
  std::vector<std::string> steps;
  for (const Action& action : graph.actions) steps.push_back(action.name);
  emit_task(EventKind::kTaskReplanned, u,
            fmt::format("{}; new plan: {}", why,
                        steps.empty() ? std::string("nothing left to do")
                                      : fmt::format("{}", fmt::join(steps, " "))));
  std::vector<int> added;
  for (int k = 0; k < count; ++k) {
    actions_[base + k].status = ActionStatus::kOpen;
    added.push_back(base + k);
  }
  std::vector<std::pair<int, std::string>> impossible;
  add_impossible_waits(added, impossible);
  // The roles its robots played go on: a placeholder's new steps go to the robot that did its
  // steps before (it stands where they left it, holding what they loaded).
  std::map<std::string, int> played;
  for (int k = 0; k < first_index; ++k) {
    const ActionState& old = actions_[task.actions[k]];
    if (!old.action->actor.empty() && old.robot >= 0 &&
        (old.status == ActionStatus::kDone || old.started)) {
      played[old.action->actor] = old.robot;
    }
  }
  for (int k = 0; k < count; ++k) {
    const int id = base + k;
    if (actions_[id].group_rep != id) continue;
    const std::string reason = offers_.compute(id);
    if (!reason.empty()) {
      for (int member : actions_[id].group) impossible.emplace_back(member, reason);
      continue;
    }
    // Offered to that robot only (the policy decides when); should it fail, the offer is made
    // to everyone again (reoffer).
    const auto role = played.find(actions_[id].action->actor);
    const int r = role == played.end() ? -1 : role->second;
    if (r >= 0 && may_serve(r) && robots_[r].state != RobotState::kFailed &&
        actions_[id].suitability[r] > 0) {
      offers_.restrict_to(id, r);
    }
    offers_.open(id);
  }
  if (!impossible.empty()) propagate_impossible(std::move(impossible));
  if (task.left == 0 && !task.done) complete_task(u);  // the goal holds already
}

}  // namespace fleetplan::dispatcher::sim_detail
