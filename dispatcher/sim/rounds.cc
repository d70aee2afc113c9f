// Allocation rounds, the engine's side: the offers part (offers.h) builds a round's problem and
// asks the policy; here its answer is applied and the round it asks for later queued. And what
// nobody can do: at release (mark_impossible) and after, with whatever depends on it.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher::sim_detail {

void Engine::mark_impossible(int t) {
  std::vector<std::pair<int, std::string>> work;
  for (int id : tasks_[t].actions) {
    if (actions_[id].group_rep != id) continue;
    const std::string reason = offers_.compute(id);
    if (!reason.empty()) {
      for (int member : actions_[id].group) work.emplace_back(member, reason);
    }
  }
  propagate_impossible(std::move(work));
  check_separations(tasks_[t].actions);  // two robots needed where one can do both
}

// Whatever depends on an impossible action, or shares its binding group, is impossible too.
void Engine::propagate_impossible(std::vector<std::pair<int, std::string>> work) {
  while (!work.empty()) {
    auto [id, reason] = std::move(work.back());
    work.pop_back();
    ActionState& state = actions_[id];
    if (state.status == ActionStatus::kImpossible || state.status == ActionStatus::kDone ||
        state.status == ActionStatus::kReplaced)
      continue;
    if (state.status == ActionStatus::kHeld && !drop_held(id, reason)) continue;
    state.status = ActionStatus::kImpossible;
    state.reason = reason;
    offers_.taken(id);
    emit(EventKind::kActionUnassignable, -1, id, reason);
    release_reservations(id);
    for (int waiter : state.completion_waiters) {
      if (!tasks_[waiter].reason.empty()) continue;
      tasks_[waiter].reason =
          fmt::format("its goal counts on {}/{}, which cannot be done ({})",
                      scenario_.tasks[state.task].id, state.action->name, reason);
    }
    const std::string because =
        fmt::format("depends on an action that cannot be done ({})", state.action->name);
    for (int succ : state.successors) work.emplace_back(succ, because);
    for (int member : actions_[state.group_rep].group) {
      work.emplace_back(member,
                        fmt::format("its binding group holds an action that cannot be done ({})",
                                    state.action->name));
    }
  }
}

int Engine::allocation_round() {
  const auto started = std::chrono::steady_clock::now();
  // In a simulation whose queue holds nothing but rounds asked for, no event would make an action
  // put off any readier: nothing may be put off (in live mode the robots' reports are the events).
  const Offers::Round round =
      offers_.run(external_ || queue_.size() > static_cast<std::size_t>(wakes_in_queue_));
  if (!round.held) return 0;
  const RoundProblem& problem = round.problem;
  const RoundAssignment& answer = round.answer;
  const int n = static_cast<int>(problem.robots.size());
  const int m = static_cast<int>(problem.actions.size());
  int assigned = 0;
  for (int j = 0; j < m; ++j) {
    const int i = answer.robot_of_action[j];
    if (i < 0 || problem.robots[i].prospective) continue;  // kept on offer for a busy robot
    // A policy giving one robot two separated actions in a round: the second waits.
    if (temporal_.separation_blocks(problem.robots[i].robot, problem.actions[j].id)) continue;
    assign(problem.robots[i].robot, problem.actions[j].id);
    ++assigned;
  }
  // Put off until later: a round then, unless one is queued already by that time.
  if (answer.wake_at > now_ && std::isfinite(answer.wake_at) &&
      !(wake_queued_ > now_ && wake_queued_ <= answer.wake_at)) {
    push(answer.wake_at, QueuedKind::kWake, 0, 0);
    wake_queued_ = answer.wake_at;
  }
  RoundStatistics stats;
  stats.time = now_;
  stats.actions = m;
  stats.bidders = answer.bidders;
  stats.iterations = answer.iterations;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  stats.total_value = answer.total_value;
  result_.rounds.push_back(stats);
  emit(EventKind::kAuction, -1, -1,
       fmt::format("actions={} bidders={} iterations={} assigned={} value={:.3f}", m,
                   answer.bidders, answer.iterations, assigned, answer.total_value));
  if (options_.log_rounds) {
    spdlog::debug("{} round at {:.2f}: {} actions, {} robots, {} assigned", offers_.policy().name(),
                  now_, m, n, assigned);
  }
  return assigned;
}

void Engine::assign(int r, int rep) {
  RobotRun& robot = robots_[r];
  const std::vector<int>& group = actions_[rep].group;
  offers_.taken(rep);
  for (int member : group) {
    actions_[member].status = ActionStatus::kHeld;
    actions_[member].robot = r;
    emit(EventKind::kAssigned, r, member,
         member == rep ? std::string() : fmt::format("bound to {}", actions_[rep].action->name));
  }
  // Won actions go first: the robot serves them, then comes back to what it held.
  robot.agenda.insert(robot.agenda.begin(), group.begin(), group.end());
  dirty_[r] = 1;
}

}  // namespace fleetplan::dispatcher::sim_detail
