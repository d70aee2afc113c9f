// The event loop: releases, trips, execution, preemption, completion. See simulator.h for the
// rules; this file keeps them in one place (advance() and choose_target()).
#include "dispatcher/sim/engine.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fleetplan::dispatcher::sim_detail {
namespace {

constexpr double kAtLocation = 1e-9;

}  // namespace

Engine::Engine(const Scenario& scenario, const SimulationOptions& options, bool external_execution)
    : scenario_(scenario),
      options_(options),
      external_(external_execution),
      policy_(make_policy(options.policy)) {
  const int fleet = static_cast<int>(scenario_.robots.size());
  epsilon_ = scenario_.auction.epsilon > 0 ? scenario_.auction.epsilon : 1.0 / (fleet + 1);
  robots_.resize(fleet);
  dirty_.assign(fleet, 0);
  for (int r = 0; r < fleet; ++r) {
    robots_[r].position = scenario_.robots[r].start;
    index_robot(r);
  }
  // Plan at release: a task's actions are indexed when the source gives its graph.
  if (options_.task_source) {
    tasks_.resize(scenario_.tasks.size());
    for (TaskRun& task : tasks_) task.from_source = true;
  } else {
    for (int t = 0; t < static_cast<int>(scenario_.tasks.size()); ++t) index_task(t);
  }
  for (int t = 0; t < static_cast<int>(tasks_.size()); ++t) {
    push(scenario_.tasks[t].release, QueuedKind::kRelease, t, 0);
  }
  schedule_fleet_events();
  result_.policy = policy_->name();
  result_.scenario = scenario_.name;
}

void Engine::index_task(int t) {
  tasks_.resize(std::max<std::size_t>(tasks_.size(), t + 1));
  const ActionGraph& graph = scenario_.tasks[t].graph;
  const std::vector<int> order = graph.topological_order();  // throws on a cycle
  const int base = static_cast<int>(actions_.size());
  for (int a = 0; a < static_cast<int>(graph.actions.size()); ++a) {
    ActionState state;
    state.task = t;
    state.index = a;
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
      const int id = capability_id(actions_[member].action->capability);
      if (std::find(rep.capability_ids.begin(), rep.capability_ids.end(), id) ==
          rep.capability_ids.end()) {
        rep.capability_ids.push_back(id);
      }
    }
  }
  tasks_[t].left = static_cast<int>(graph.actions.size());
  index_temporal_demands(t);  // separations and present robots (temporal_demands.cc)
}

void Engine::push(double time, QueuedKind kind, int index, std::uint64_t token) {
  queue_.push(QueuedEvent{time, kind, index, token, seq_++});
}

SimulationResult Engine::run() {
  bool stopped = false;
  while (true) {
    if (queue_.empty()) {
      // Quiet fleet, free actions left: one more round; the run ends if nobody takes any.
      if (open_reps_.empty() || allocation_round() == 0) break;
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
        if (event.token == robots_[event.index].token) arrive(event.index);
        break;
      case QueuedKind::kRobotEvent:
        apply_fleet_event(event.index);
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
  if (trigger && !open_reps_.empty()) allocation_round();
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
  std::optional<ReleasedTask> given = options_.task_source(t, scenario_.tasks[t], now_);
  if (given && !given->planned) {
    tasks_[t].reason = "not planned: " + given->reason;
    return false;
  }
  if (given) {
    scenario_.tasks[t].graph = std::move(given->graph);
    *delay = std::max(0.0, given->delay);
    *detail = std::move(given->detail);
  }
  index_task(t);
  return true;
}

void Engine::release(int t) {
  double delay = 0;
  std::string detail;
  if (tasks_[t].from_source && !take_from_source(t, &delay, &detail)) {
    tasks_[t].released = true;  // reported, with no actions: it can never be done
    emit_task(EventKind::kTaskReleased, t, tasks_[t].reason);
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

void Engine::offer(int t) {
  TaskRun& task = tasks_[t];
  for (int id : task.actions) actions_[id].status = ActionStatus::kOpen;
  mark_impossible(t);
  std::vector<int> reps;
  for (int id : task.actions) {
    if (actions_[id].status == ActionStatus::kOpen && actions_[id].group_rep == id)
      reps.push_back(id);
  }
  std::sort(reps.begin(), reps.end(),
            [&](int a, int b) { return actions_[a].topo_rank < actions_[b].topo_rank; });
  open_reps_.insert(open_reps_.end(), reps.begin(), reps.end());
  if (task.left == 0) {  // an empty task is done on release
    task.done = true;
    task.completion = now_;
    emit_task(EventKind::kTaskCompleted, t);
  }
}

bool Engine::is_emergency(int action) const {
  return scenario_.tasks[actions_[action].task].is_emergency();
}

int Engine::choose_target(const RobotRun& robot) const {
  // A reserved robot (Action::present) does only what must start before the action it stays
  // for ends; else it holds at that action (the target is then an action it does not hold).
  const bool reserved = !robot.reserved_for.empty();
  const auto may = [&](int a) { return !reserved || reserved_may_do(robot, a); };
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
  return reserved ? robot.reserved_for.front() : -1;
}

Location Engine::current_location(int r) const {
  const RobotRun& robot = robots_[r];
  if (robot.state != RobotState::kTravelling || robot.arrive <= robot.depart) return robot.position;
  const double f = std::clamp((now_ - robot.depart) / (robot.arrive - robot.depart), 0.0, 1.0);
  Location here;
  here.point.x = robot.position.point.x + f * (robot.destination.point.x - robot.position.point.x);
  here.point.y = robot.position.point.y + f * (robot.destination.point.y - robot.position.point.y);
  return here;
}

bool Engine::at_location(int r, int action) const {
  if (scenario_.robots[r].is_fixed()) return true;  // acts within reach (checked at release)
  return scenario_.map.distance(robots_[r].position, actions_[action].action->location) <=
         kAtLocation;
}

void Engine::advance(int r) {
  RobotRun& robot = robots_[r];
  if (robot.state == RobotState::kFailed) return;
  int target = choose_target(robot);
  if (robot.state == RobotState::kExecuting) {
    if (actions_[robot.target].holding) return;  // its time is over: nothing to preempt
    if (!robot.reserved_for.empty()) return;     // reserved: no preemption either
    // Only a ready emergency action interrupts execution (preemption), and only of a normal one.
    if (target == robot.target || is_emergency(robot.target) || !is_emergency(target)) return;
    pause(r);
    target = choose_target(robot);
  }
  if (robot.state == RobotState::kTravelling) {
    if (target == robot.target) return;
    if (scenario_.map.is_road_map()) return;  // re-decides on arrival
    const Location here = current_location(r);
    close_segment(r);
    ++robot.token;
    robot.position = here;
    robot.state = RobotState::kIdle;
  }
  if (target < 0) {
    close_segment(r);
    robot.state = RobotState::kIdle;
    robot.target = -1;
    return;
  }
  if (std::find(robot.reserved_for.begin(), robot.reserved_for.end(), target) !=
      robot.reserved_for.end()) {
    // Reserved: to the action's location, and wait there until it ends.
    if (robot.state == RobotState::kWaiting && target == robot.target) return;
    robot.target = target;
    if (!at_location(r, target)) {
      depart(r, target);
      return;
    }
    close_segment(r);
    robot.state = RobotState::kWaiting;
    open_segment(r, SegmentKind::kWait, target);
    if (actions_[target].robot >= 0) dirty_[actions_[target].robot] = 1;  // it may start now
    return;
  }
  if (robot.state == RobotState::kWaiting && target == robot.target && !ready(target)) return;
  robot.target = target;
  if (!at_location(r, target)) {
    depart(r, target);
  } else if (ready(target)) {
    start(r, target);
  } else {
    close_segment(r);
    robot.state = RobotState::kWaiting;
    open_segment(r, SegmentKind::kWait, target);
  }
}

void Engine::depart(int r, int action) {
  RobotRun& robot = robots_[r];
  close_segment(r);
  const Location& to = actions_[action].action->location;
  const double distance = scenario_.map.distance(robot.position, to);
  robot.state = RobotState::kTravelling;
  robot.destination = to;
  robot.depart = now_;
  robot.arrive = now_ + distance / scenario_.robots[r].speed;
  open_segment(r, SegmentKind::kTravel, action);
  emit(EventKind::kDeparted, r, action, fmt::format("distance {:.3f}", distance));
  ++robot.token;
  if (!external_) push(robot.arrive, QueuedKind::kArrive, r, robot.token);  // live: reported
}

void Engine::arrive(int r) {
  RobotRun& robot = robots_[r];
  close_segment(r);
  robot.position = robot.destination;
  robot.state = RobotState::kIdle;
  emit(EventKind::kArrived, r, robot.target);
  dirty_[r] = 1;
}

void Engine::start(int r, int action) {
  RobotRun& robot = robots_[r];
  ActionState& state = actions_[action];
  close_segment(r);
  begin_attempt(r, action);
  state.holding = false;
  robot.state = RobotState::kExecuting;
  robot.target = action;
  robot.exec_start = now_;
  if (state.started) {
    emit(EventKind::kResumed, r, action, fmt::format("{:.3f} min left", state.remaining));
  } else {
    state.started = true;
    state.first_start = now_;
    TaskRun& task = tasks_[state.task];
    if (task.first_start < 0) task.first_start = now_;
    emit(EventKind::kStarted, r, action);
  }
  open_segment(r, SegmentKind::kExecute, action);
  ++robot.token;
  if (!external_)
    push(now_ + state.remaining, QueuedKind::kFinish, r, robot.token);  // live: reported
  if (!state.start_announced) {
    state.start_announced = true;
    reach_timed(state.on_start);
  }
}

void Engine::pause(int r) {
  RobotRun& robot = robots_[r];
  ActionState& state = actions_[robot.target];
  state.remaining = std::max(0.0, state.remaining - (now_ - robot.exec_start));
  close_segment(r);
  ++robot.token;  // cancels the scheduled finish
  robot.state = RobotState::kIdle;
  emit(EventKind::kPreempted, r, robot.target, fmt::format("{:.3f} min left", state.remaining));
}

void Engine::finish(int r) {
  RobotRun& robot = robots_[r];
  const int id = robot.target;
  ActionState& state = actions_[id];
  if (state.end_waits > 0) {
    // A timed ordering keeps it running (e.g. a hold while another robot loads): the robot
    // stays at its place, executing, shown as a wait segment, until the last wait is reached.
    if (!state.holding) {
      close_segment(r);
      state.holding = true;
      state.remaining = 0;
      open_segment(r, SegmentKind::kWait, id);
    }
    return;
  }
  state.holding = false;
  close_segment(r);
  state.status = ActionStatus::kDone;
  state.remaining = 0;
  state.end = now_;
  robot.agenda.erase(std::find(robot.agenda.begin(), robot.agenda.end(), id));
  robot.state = RobotState::kIdle;
  robot.target = -1;
  emit(EventKind::kCompleted, r, id);
  reserve(r, id);            // a companion step: r stays for the action it serves
  release_reservations(id);  // robots reserved for this one are free
  for (int succ : state.successors) --actions_[succ].preds_left;
  TaskRun& task = tasks_[state.task];
  if (--task.left == 0) {
    task.done = true;
    task.completion = now_;
    emit_task(EventKind::kTaskCompleted, state.task);
    const double deadline = scenario_.tasks[state.task].deadline;
    if (now_ > deadline) {
      task.missed = true;
      emit_task(EventKind::kDeadlineMissed, state.task,
                fmt::format("finished at {:.3f}, deadline {:.3f}", now_, deadline));
    }
  }
  // A finished predecessor may let any robot start: everybody not executing re-decides.
  for (int other = 0; other < static_cast<int>(robots_.size()); ++other) {
    if (robots_[other].state != RobotState::kExecuting &&
        robots_[other].state != RobotState::kFailed)
      dirty_[other] = 1;
  }
  reach_timed(state.on_end);
}

void Engine::reach_timed(const std::vector<std::pair<int, bool>>& targets) {
  for (const auto& [id, at_end] : targets) {
    ActionState& target = actions_[id];
    if (at_end) {
      // Still held by its robot (a fault may have given it back: it restarts later).
      if (--target.end_waits == 0 && target.holding && target.robot >= 0 &&
          robots_[target.robot].state == RobotState::kExecuting &&
          robots_[target.robot].target == id)
        finish(target.robot);
    } else if (--target.start_waits == 0) {
      for (int other = 0; other < static_cast<int>(robots_.size()); ++other) {
        if (robots_[other].state != RobotState::kExecuting &&
            robots_[other].state != RobotState::kFailed)
          dirty_[other] = 1;
      }
    }
  }
}

void Engine::open_segment(int r, SegmentKind kind, int action) {
  RobotRun& robot = robots_[r];
  robot.segment_open = true;
  robot.segment_kind = kind;
  robot.segment_start = now_;
  robot.segment_action = action;
}

void Engine::close_segment(int r) {
  RobotRun& robot = robots_[r];
  if (!robot.segment_open) return;
  robot.segment_open = false;
  if (now_ <= robot.segment_start) return;
  Segment segment;
  segment.robot = scenario_.robots[r].name;
  segment.kind = robot.segment_kind;
  segment.start = robot.segment_start;
  segment.end = now_;
  if (robot.segment_action >= 0) {  // -1: out of service (kDown)
    ActionState& state = actions_[robot.segment_action];
    segment.task = scenario_.tasks[state.task].id;
    segment.action = state.action->name;
    segment.emergency = is_emergency(robot.segment_action);
    if (segment.kind == SegmentKind::kExecute) {
      state.exec_segments.push_back(static_cast<int>(result_.segments.size()));
    }
  }
  result_.segments.push_back(std::move(segment));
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
