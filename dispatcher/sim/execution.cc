// A robot's side of the event loop: where it is, its trips, the start, pause and end of its
// actions (advance() decides its next step), and the segments of the Gantt chart.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher::sim_detail {
namespace {

constexpr double kAtLocation = 1e-9;

}  // namespace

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
  int target = choose_target(r);
  if (robot.state == RobotState::kExecuting) {
    if (actions_[robot.target].holding) return;  // its time is over: nothing to preempt
    if (temporal_.reserved(r)) return;           // reserved: no preemption either
    // Only a ready emergency action interrupts execution (preemption), and only of a normal one.
    if (target == robot.target || is_emergency(robot.target) || !is_emergency(target)) return;
    pause(r);
    target = choose_target(r);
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
  if (temporal_.reserved_for(r, target)) {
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
    state.fails = draw_failure(action);  // Scenario::failure_probability: fails at its end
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
  if (state.fails) {
    const std::string& capability = state.action->capability;
    fail_action(r, fmt::format("failed by chance (failures: {}: {})", capability,
                               scenario_.failure_probability.at(capability)));
    return;
  }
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
  done_steps_.emplace_back(state.task, state.index);
  state.remaining = 0;
  state.end = now_;
  robot.agenda.erase(std::find(robot.agenda.begin(), robot.agenda.end(), id));
  robot.state = RobotState::kIdle;
  robot.target = -1;
  emit(EventKind::kCompleted, r, id);
  temporal_.reserve(r, id);  // a companion step: r stays for the action it serves
  release_reservations(id);  // robots reserved for this one are free
  for (int succ : state.successors) --actions_[succ].preds_left;
  step_done_for(state.task);
  for (int waiter : state.completion_waiters) step_done_for(waiter);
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
    const ActionState& state = actions_[robot.segment_action];
    segment.task = scenario_.tasks[state.task].id;
    segment.action = state.action->name;
    segment.emergency = is_emergency(robot.segment_action);
    if (segment.kind == SegmentKind::kExecute) {
      faults_.executed(robot.segment_action, static_cast<int>(result_.segments.size()));
    }
  }
  result_.segments.push_back(std::move(segment));
}

// One of the steps task t waits for is done (its own action, or one its completion awaits).
void Engine::step_done_for(int t) {
  if (--tasks_[t].left != 0 || !tasks_[t].released) return;  // before its release: offer()
  complete_task(t);
}

void Engine::complete_task(int t) {
  TaskRun& task = tasks_[t];
  task.done = true;
  task.completion = now_;
  emit_task(EventKind::kTaskCompleted, t);
  const double deadline = scenario_.tasks[t].deadline;
  if (now_ > deadline) {
    task.missed = true;
    emit_task(EventKind::kDeadlineMissed, t,
              fmt::format("finished at {:.3f}, deadline {:.3f}", now_, deadline));
  }
}

}  // namespace fleetplan::dispatcher::sim_detail
