// The event loop: releases, batches of simultaneous events, offers and the choice of each robot's
// next action (choose_target()). See simulator.h for the rules; a robot's trips and execution
// (advance()) are in execution.cc.
#include "dispatcher/sim/engine.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace fleetplan::dispatcher::sim_detail {
namespace {

double default_epsilon(const Scenario& scenario) {
  if (scenario.auction.epsilon > 0) return scenario.auction.epsilon;
  return 1.0 / (static_cast<double>(scenario.robots.size()) + 1);
}

}  // namespace

Engine::Engine(const Scenario& scenario, const SimulationOptions& options, bool external_execution)
    : scenario_(scenario),
      options_(options),
      external_(external_execution),
      offers_{
          Offers::View{scenario_, now_, actions_, robots_, temporal_, estimates_,
                       [this](int r) { return current_location(r); },
                       [this](int a) { return ready(a); }, [this](int r) { return may_serve(r); }},
          options.policy == "auction" ? make_auction_policy(options.auction)
                                      : make_policy(options.policy),
          default_epsilon(scenario)} {
  const int fleet = static_cast<int>(scenario_.robots.size());
  robots_.resize(fleet);
  dirty_.assign(fleet, 0);
  for (int r = 0; r < fleet; ++r) {
    robots_[r].position = scenario_.robots[r].start;
    offers_.index_robot(r);
  }
  // Plan at release: a task's actions are indexed when the source gives its graph.
  if (options_.task_source) {
    tasks_.resize(scenario_.tasks.size());
    for (TaskRun& task : tasks_) task.from_source = true;
  } else {
    for (int t = 0; t < static_cast<int>(scenario_.tasks.size()); ++t) index_task(t);
    for (int t = 0; t < static_cast<int>(scenario_.tasks.size()); ++t) link_dependencies(t);
  }
  for (int t = 0; t < static_cast<int>(tasks_.size()); ++t) {
    push(scenario_.tasks[t].release, QueuedKind::kRelease, t, 0);
  }
  schedule_fleet_events();
  schedule_action_failures();
  result_.policy = offers_.policy().name();
  result_.scenario = scenario_.name;
}

void Engine::index_task(int t) {
  tasks_.resize(std::max<std::size_t>(tasks_.size(), t + 1));
  index_actions(t, scenario_.tasks[t].graph);
  tasks_[t].left = static_cast<int>(scenario_.tasks[t].graph.actions.size());
  temporal_.index_task(t);  // separations and present robots (temporal_demands.h)
}

// The graph's actions join task t after those it has (a plan made again appends its own).
int Engine::index_actions(int t, const ActionGraph& graph) {
  const std::vector<int> order = graph.topological_order();  // throws on a cycle
  const int base = static_cast<int>(actions_.size());
  const int first_index = static_cast<int>(tasks_[t].actions.size());
  for (int a = 0; a < static_cast<int>(graph.actions.size()); ++a) {
    ActionState state;
    state.task = t;
    state.index = first_index + a;
    state.action = &graph.actions[a];
    state.remaining = graph.actions[a].duration;
    actions_.push_back(std::move(state));
    tasks_[t].actions.push_back(base + a);
  }
  for (int rank = 0; rank < static_cast<int>(order.size()); ++rank) {
    actions_[base + order[rank]].topo_rank = rank;
  }
  for (const auto& [pred, succ] : graph.edges) {
    actions_[base + pred].successors.push_back(base + succ);
    actions_[base + succ].predecessors.push_back(base + pred);
    ++actions_[base + succ].preds_left;
  }
  // Timed orderings: `to`'s start (or end) waits for `from`'s start (or end); see reach_timed.
  const int count = static_cast<int>(graph.actions.size());
  for (const TimedOrdering& o : graph.timed_orderings) {
    if (o.from < 0 || o.from >= count || o.to < 0 || o.to >= count || o.from == o.to) {
      throw std::invalid_argument(fmt::format("task {}: timed ordering {} -> {} out of range",
                                              scenario_.tasks[t].id, o.from, o.to));
    }
    ActionState& from = actions_[base + o.from];
    (o.from_end ? from.on_end : from.on_start).emplace_back(base + o.to, o.to_end);
    ++(o.to_end ? actions_[base + o.to].end_waits : actions_[base + o.to].start_waits);
  }
  // Binding groups: the member first in topological order stands for the group.
  for (int a : order) {
    ActionState& member = actions_[base + a];
    const std::string& group = member.action->binding_group;
    member.group_rep = base + a;
    if (!group.empty()) {
      for (int b : order) {
        if (graph.actions[b].binding_group == group) {
          member.group_rep = base + b;
          break;
        }
      }
    }
    actions_[member.group_rep].group.push_back(base + a);
  }
  for (int a : order) {
    ActionState& rep = actions_[base + a];
    for (int member : rep.group) {
      const int id = offers_.capability_id(actions_[member].action->capability);
      if (std::find(rep.capability_ids.begin(), rep.capability_ids.end(), id) ==
          rep.capability_ids.end()) {
        rep.capability_ids.push_back(id);
      }
    }
  }
  return base;
}

void Engine::push(double time, QueuedKind kind, int index, std::uint64_t token) {
  if (kind == QueuedKind::kWake) ++wakes_in_queue_;
  queue_.push(QueuedEvent{time, kind, index, token, seq_++});
}

SimulationResult Engine::run() {
  bool stopped = false;
  while (true) {
    if (queue_.empty()) {
      // Quiet fleet, free actions left: one more round, in which nothing may be put off (the
      // queue is empty: no event would follow, allocation_round); the run ends if nobody takes any.
      if (!offers_.any_open() || allocation_round() == 0) break;
      settle(false);
    } else if (queue_.top().kind == QueuedKind::kRobotEvent && !work_left()) {
      break;  // only fleet events are left, and no work they could change (faults.cc)
    } else if (!process_batch()) {
      stopped = true;
      now_ = scenario_.time_limit;
      break;
    }
  }
  // Tasks never released still get their actions, each reported as not released.
  for (int t = 0; t < static_cast<int>(tasks_.size()); ++t) {
    double delay = 0;
    std::string detail;
    if (tasks_[t].from_source) take_from_source(t, &delay, &detail);
  }
  finalize(stopped);
  for (int t = 0; t < static_cast<int>(tasks_.size()); ++t) {
    if (!tasks_[t].reason.empty()) result_.tasks[t].reason = tasks_[t].reason;
  }
  return std::move(result_);
}

bool Engine::process_batch() {
  const double time = queue_.top().time;
  if (time > scenario_.time_limit) return false;
  now_ = time;
  bool trigger = false;
  while (!queue_.empty() && queue_.top().time == time) {
    const QueuedEvent event = queue_.top();
    queue_.pop();
    if (event.kind == QueuedKind::kWake) --wakes_in_queue_;
    switch (event.kind) {
      case QueuedKind::kRelease:
        release(event.index);
        trigger = true;
        break;
      case QueuedKind::kOffer:
        offer(event.index);
        trigger = true;
        break;
      case QueuedKind::kArrive:
        if (event.token == robots_[event.index].token) {
          arrive(event.index);
          // A robot that plans ahead may have been promised work for when it is free: if it
          // waits on arrival, it is (simulator.h).
          trigger = trigger || offers_.policy().plans_ahead();
        }
        break;
      case QueuedKind::kRobotEvent:
        apply_fleet_event(event.index);
        trigger = true;
        break;
      case QueuedKind::kWake:
        trigger = true;
        break;
      case QueuedKind::kActionFailure:
        apply_action_failure(event.index);
        trigger = true;
        break;
      case QueuedKind::kFinish:
        if (event.token == robots_[event.index].token) {
          finish(event.index);
          trigger = true;
        }
        break;
    }
  }
  settle(trigger);
  return true;
}

// Robots re-decide first, so that the round sees who is executing and who waits; then once more
// for what the round assigned.
void Engine::settle(bool trigger) {
  for (int r = 0; r < static_cast<int>(robots_.size()); ++r) {
    if (dirty_[r]) {
      dirty_[r] = 0;
      advance(r);
    }
  }
  if (trigger && offers_.any_open()) allocation_round();
  // Until nobody is left to re-decide: a start can make another action ready (a timed ordering;
  // without timed orderings this runs once).
  for (bool again = true; again;) {
    again = false;
    for (int r = 0; r < static_cast<int>(robots_.size()); ++r) {
      if (dirty_[r]) {
        dirty_[r] = 0;
        again = true;
        advance(r);
      }
    }
  }
}

bool Engine::take_from_source(int t, double* delay, std::string* detail) {
  tasks_[t].from_source = false;
  std::optional<PlannedTask> given =
      options_.task_source(t, scenario_.tasks[t], now_, progress());
  if (given && !given->ok) {
    tasks_[t].reason = "not planned: " + given->reason();
    return false;
  }
  if (given) {
    scenario_.tasks[t].graph = std::move(given->graph);
    scenario_.tasks[t].after = std::move(given->after);
    *delay = std::max(0.0, given->delay);
    *detail = std::move(given->detail);
  }
  index_task(t);
  link_dependencies(t);
  return true;
}

RunProgress Engine::progress() const {
  RunProgress out;
  out.done = done_steps_;
  // In flight: released, neither done, impossible nor replaced - in an order every ordering
  // (within a task and across tasks) agrees with; ties go to the earlier task, then to the
  // task's topological order.
  std::vector<int> order_of(tasks_.size(), 0);
  {
    std::vector<int> released;
    for (int t = 0; t < static_cast<int>(tasks_.size()); ++t) {
      if (tasks_[t].released) released.push_back(t);
    }
    std::stable_sort(released.begin(), released.end(), [&](int a, int b) {
      return scenario_.tasks[a].release < scenario_.tasks[b].release;
    });
    for (int k = 0; k < static_cast<int>(released.size()); ++k) order_of[released[k]] = k;
  }
  std::vector<int> ids;
  std::vector<char> in(actions_.size(), 0);
  for (int t = 0; t < static_cast<int>(tasks_.size()); ++t) {
    if (!tasks_[t].released) continue;
    for (int id : tasks_[t].actions) {
      const ActionStatus status = actions_[id].status;
      if (status == ActionStatus::kDone || status == ActionStatus::kImpossible ||
          status == ActionStatus::kReplaced) {
        continue;
      }
      ids.push_back(id);
      in[id] = 1;
    }
  }
  std::vector<int> waiting(actions_.size(), 0);
  for (int id : ids) {
    for (int p : actions_[id].predecessors) waiting[id] += in[p];
  }
  const auto later = [&](int a, int b) {  // for a min-heap on (task order, topological rank)
    const int ta = order_of[actions_[a].task], tb = order_of[actions_[b].task];
    return ta != tb ? ta > tb : actions_[a].topo_rank > actions_[b].topo_rank;
  };
  std::priority_queue<int, std::vector<int>, decltype(later)> ready(later);
  for (int id : ids) {
    if (waiting[id] == 0) ready.push(id);
  }
  std::size_t placed = 0;
  while (!ready.empty()) {
    const int id = ready.top();
    ready.pop();
    ++placed;
    out.in_flight.emplace_back(actions_[id].task, actions_[id].index);
    for (int succ : actions_[id].successors) {
      if (in[succ] && --waiting[succ] == 0) ready.push(succ);
    }
  }
  if (placed != ids.size()) {  // a cycle cannot be: orderings only point to later plans
    throw std::logic_error("the orderings of the steps in flight form a cycle");
  }
  return out;
}

void Engine::link_dependencies(int t) { link_new_dependencies(t, scenario_.tasks[t].after, 0); }

// `after` indexes the graph whose first action is the task's `first_index`-th (0: its graph; a
// plan made again: after the actions it had). An ordering may name an action of the task
// itself only after a plan made again (an action of its first plan still running).
void Engine::link_new_dependencies(int t, const std::vector<TaskDependency>& after,
                                   int first_index) {
  const Task& task = scenario_.tasks[t];
  const int count = static_cast<int>(tasks_[t].actions.size()) - first_index;
  for (const TaskDependency& d : after) {
    int before = -1;
    for (int u = 0; u < static_cast<int>(scenario_.tasks.size()) && before < 0; ++u) {
      if (scenario_.tasks[u].id != d.before_task || u >= static_cast<int>(tasks_.size())) continue;
      for (int id : tasks_[u].actions) {
        if (actions_[id].action->name == d.before_action) before = id;
      }
    }
    const bool on_completion = d.action == TaskDependency::kTaskCompletion;
    if (before < 0 || (!on_completion && (d.action < 0 || d.action >= count))) {
      throw std::invalid_argument(fmt::format("task {}: an ordering on {}/{}, which is not an "
                                              "action of a task indexed before it",
                                              task.id, d.before_task, d.before_action));
    }
    ActionState& first = actions_[before];
    if (first.status == ActionStatus::kDone) continue;
    if (on_completion) {
      first.completion_waiters.push_back(t);
      tasks_[t].awaits.push_back(before);
      ++tasks_[t].left;  // done when its own actions and these are
      continue;
    }
    const int later = tasks_[t].actions[first_index + d.action];
    first.successors.push_back(later);
    actions_[later].predecessors.push_back(before);
    ++actions_[later].preds_left;
  }
}

void Engine::release(int t) {
  double delay = 0;
  std::string detail;
  if (tasks_[t].from_source && !take_from_source(t, &delay, &detail)) {
    tasks_[t].released = true;  // reported, with no actions: it can never be done
    emit_task(EventKind::kTaskReleased, t, tasks_[t].reason);
    emit_task(EventKind::kTaskFailed, t, tasks_[t].reason);
    return;
  }
  TaskRun& task = tasks_[t];
  task.released = true;
  std::string text = fmt::format("{} actions, priority {}", task.actions.size(),
                                 static_cast<int>(scenario_.tasks[t].priority));
  if (!detail.empty()) text += ", " + detail;
  if (delay > 0) {
    // Planning latency: released now, its actions wait for the plan.
    emit_task(EventKind::kTaskReleased, t,
              fmt::format("{}, offered at {:.3f} (planning latency {:.3f} min)", text, now_ + delay,
                          delay));
    push(now_ + delay, QueuedKind::kOffer, t, 0);
    return;
  }
  emit_task(EventKind::kTaskReleased, t, text);
  offer(t);
}

// Each of `ids` that waits for an action that can no longer be done, with the reason.
void Engine::add_impossible_waits(const std::vector<int>& ids,
                                  std::vector<std::pair<int, std::string>>& out) const {
  for (int id : ids) {
    for (int p : actions_[id].predecessors) {
      if (actions_[p].status != ActionStatus::kImpossible) continue;
      out.emplace_back(id, fmt::format("waits for {}/{}, which cannot be done",
                                       scenario_.tasks[actions_[p].task].id,
                                       actions_[p].action->name));
    }
  }
}

void Engine::offer(int t) {
  TaskRun& task = tasks_[t];
  for (int id : task.actions) actions_[id].status = ActionStatus::kOpen;
  // An ordering on an action of an earlier task that can no longer be done (Task::after).
  std::vector<std::pair<int, std::string>> waits;
  add_impossible_waits(task.actions, waits);
  if (!waits.empty()) propagate_impossible(std::move(waits));
  mark_impossible(t);
  std::vector<int> reps;
  for (int id : task.actions) {
    if (actions_[id].status == ActionStatus::kOpen && actions_[id].group_rep == id)
      reps.push_back(id);
  }
  std::sort(reps.begin(), reps.end(),
            [&](int a, int b) { return actions_[a].topo_rank < actions_[b].topo_rank; });
  offers_.open(reps);
  if (task.left == 0) {  // an empty task is done on release
    task.done = true;
    task.completion = now_;
    emit_task(EventKind::kTaskCompleted, t);
  }
}

bool Engine::is_emergency(int action) const {
  return scenario_.tasks[actions_[action].task].is_emergency();
}

int Engine::choose_target(int r) const {
  // A reserved robot (Action::present) does only what must start before the action it stays
  // for ends; else it holds at that action (the target is then an action it does not hold).
  const RobotRun& robot = robots_[r];
  const bool reserved = temporal_.reserved(r);
  const auto may = [&](int a) { return !reserved || temporal_.reserved_may_do(r, a); };
  for (int a : robot.agenda) {
    if (may(a) && is_emergency(a) && ready(a)) return a;
  }
  for (int a : robot.agenda) {
    if (may(a) && ready(a)) return a;
  }
  for (int a : robot.agenda) {
    if (may(a) && is_emergency(a)) return a;
  }
  for (int a : robot.agenda) {
    if (may(a)) return a;
  }
  return temporal_.reserved_target(r);
}

// Temporal plans: open groups whose separations nobody can satisfy any more (at release, after
// a fault) are impossible, with the reason naming the orderings.
void Engine::check_separations(const std::vector<int>& reps) {
  propagate_impossible(temporal_.unsatisfiable(reps));
}

void Engine::release_reservations(int action) {
  for (int r : temporal_.release_reservations(action)) dirty_[r] = 1;
}

// A reserved robot that leaves for good: what it stays for can never start.
void Engine::drop_reservations(int r) {
  propagate_impossible(temporal_.drop_reservations(r));
}

void Engine::emit(EventKind kind, int r, int action, std::string detail) {
  Event event;
  event.time = now_;
  event.kind = kind;
  if (r >= 0) event.robot = scenario_.robots[r].name;
  if (action >= 0) {
    event.task = scenario_.tasks[actions_[action].task].id;
    event.action = actions_[action].action->name;
  }
  event.detail = std::move(detail);
  result_.events.push_back(std::move(event));
}

void Engine::emit_task(EventKind kind, int t, std::string detail) {
  Event event;
  event.time = now_;
  event.kind = kind;
  event.task = scenario_.tasks[t].id;
  event.detail = std::move(detail);
  result_.events.push_back(std::move(event));
}

}  // namespace fleetplan::dispatcher::sim_detail
