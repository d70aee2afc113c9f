// Robot faults: a robot goes out of service (fails or leaves) or comes back (recovers or joins)
// - from a scenario's `events` list (queued like releases) or from live mode (external.cc). Both
// take the same path: take_out_of_service() gives every held action back to the auction (binding
// groups whole), and return_to_service() puts the robot back in the rounds.
//
// Partly done work (docs/reliability.md): after a fault the robot's started actions keep their
// remaining time for it. If that robot starts such an action again (it recovered and won it
// back) it resumes; anybody else starts it from scratch, and the first attempt's execute bars
// become kAborted (lost work). A robot that leaves, and an action failure reported live, keep
// nothing: the next start is fresh.
//
// An action nobody in service can do waits while a capable robot is out of service with a
// `recover` or `join` still to come (RobotRun::returns); without one it is reported
// unassignable with the reason, together with whatever depends on it.
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher::sim_detail {
namespace {

const char* default_reason(FleetEventKind kind) {
  switch (kind) {
    case FleetEventKind::kFail:
      return "robot failure";
    case FleetEventKind::kLeave:
      return "robot left";
    case FleetEventKind::kRecover:
    case FleetEventKind::kJoin:
      break;
  }
  return "";
}

}  // namespace

void Faults::expect_return(int r) {
  if (static_cast<int>(returns_.size()) <= r) returns_.resize(r + 1, 0);
  ++returns_[r];
}

void Faults::returned(int r) {
  if (r < static_cast<int>(returns_.size())) returns_[r] = std::max(0, returns_[r] - 1);
}

void Faults::forget_robot(int r) {
  if (r < static_cast<int>(returns_.size())) returns_[r] = 0;
}

Faults::Partial& Faults::partial(int action) {
  if (static_cast<int>(partials_.size()) <= action) partials_.resize(action + 1);
  return partials_[action];
}

void Faults::keep(int action, int r, double remaining) {
  Partial& kept = partial(action);
  kept.robot = r;
  kept.remaining = remaining;
}

void Faults::drop(int action, int r) {
  if (action < static_cast<int>(partials_.size()) && partials_[action].robot == r) {
    partials_[action].robot = -1;
  }
}

void Faults::executed(int action, int segment) {
  partial(action).segments.push_back(segment);
}

Faults::Attempt Faults::begin(int action, int r) {
  Attempt attempt;
  if (action >= static_cast<int>(partials_.size())) return attempt;
  Partial& kept = partials_[action];
  if (kept.robot == r) {
    attempt.resumes = true;
    attempt.remaining = kept.remaining;
  } else {
    attempt.lost = std::move(kept.segments);
    kept.segments.clear();
  }
  kept.robot = -1;
  return attempt;
}

std::vector<int> Faults::lost(int action) {
  if (action >= static_cast<int>(partials_.size())) return {};
  std::vector<int> bars = std::move(partials_[action].segments);
  partials_[action].segments.clear();
  return bars;
}

int Faults::first_bar() const {
  int first = std::numeric_limits<int>::max();
  for (const Partial& kept : partials_) {
    for (int k : kept.segments) first = std::min(first, k);
  }
  return first;
}

void Faults::bars_folded(int folded) {
  for (Partial& kept : partials_) {
    for (int& k : kept.segments) k -= folded;
  }
}

bool Engine::may_serve(int r) const {
  return robots_[r].state != RobotState::kFailed || faults_.returning(r);
}

// Fleet events after the last work would only stretch the run (and its charts): the run stops
// when nothing is left for them to change.
bool Engine::work_left() const {
  for (const TaskRun& task : tasks_) {
    if (!task.released) return true;
  }
  return std::any_of(actions_.begin(), actions_.end(), [](const ActionState& a) {
    return a.status == ActionStatus::kPending || a.status == ActionStatus::kOpen ||
           a.status == ActionStatus::kHeld;
  });
}

// Queues the scenario's fleet events. A robot whose first event (in time) is a join is not in
// the fleet before it: out of service from minute 0.
void Engine::schedule_fleet_events() {
  const auto& events = scenario_.events;
  std::vector<int> order(events.size());
  for (int i = 0; i < static_cast<int>(order.size()); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return events[a].time < events[b].time; });
  std::vector<char> seen(robots_.size(), 0);
  for (int i : order) {
    const FleetEvent& event = events[i];
    int r = -1;
    for (int k = 0; k < static_cast<int>(robots_.size()); ++k) {
      if (scenario_.robots[k].name == event.robot) r = k;
    }
    if (r < 0)
      throw std::invalid_argument("fleet event for an unknown robot '" + event.robot + "'");
    if (!seen[r] && event.kind == FleetEventKind::kJoin) {
      robots_[r].state = RobotState::kFailed;
      open_segment(r, SegmentKind::kDown, -1);
    }
    seen[r] = 1;
    if (event.kind == FleetEventKind::kRecover || event.kind == FleetEventKind::kJoin) {
      faults_.expect_return(r);
    }
    push(event.time, QueuedKind::kRobotEvent, i, 0);
  }
}

// An event that does not fit the robot's state (a recover of a robot in service, say) changes
// nothing; the scenario reader rejects such lists, so only scenarios built in code have them.
void Engine::apply_fleet_event(int index) {
  const FleetEvent& event = scenario_.events[index];
  int r = -1;
  for (int k = 0; k < static_cast<int>(robots_.size()); ++k) {
    if (scenario_.robots[k].name == event.robot) r = k;
  }
  if (r < 0) return;
  RobotRun& robot = robots_[r];
  const bool out = robot.state == RobotState::kFailed;
  const std::string reason = event.reason.empty() ? default_reason(event.kind) : event.reason;
  switch (event.kind) {
    case FleetEventKind::kFail:
      if (out) return;
      emit(EventKind::kRobotFailed, r, -1, reason);
      take_out_of_service(r, reason, /*keep_partial=*/true);
      break;
    case FleetEventKind::kLeave:
      emit(EventKind::kRobotLeft, r, -1, reason);
      if (!out) take_out_of_service(r, reason, /*keep_partial=*/false);
      break;
    case FleetEventKind::kRecover:
    case FleetEventKind::kJoin:
      faults_.returned(r);
      if (!out) return;
      emit(event.kind == FleetEventKind::kJoin ? EventKind::kRobotJoined
                                               : EventKind::kRobotRecovered,
           r, -1, event.reason);
      return_to_service(r, /*at_start=*/event.kind == FleetEventKind::kJoin);
      break;
  }
}

// Out of service: every held action back on offer (with its binding group), then whatever
// nobody can do any more (no capable robot in service or coming back) is reported impossible.
void Engine::take_out_of_service(int r, const std::string& reason, bool keep_partial) {
  RobotRun& robot = robots_[r];
  if (robot.state == RobotState::kFailed) return;
  std::vector<int> reps;
  for (int id : robot.agenda) {
    if (std::find(reps.begin(), reps.end(), actions_[id].group_rep) == reps.end()) {
      reps.push_back(actions_[id].group_rep);
    }
  }
  give_back(r, reps, reason, keep_partial);
  close_segment(r);
  robot.state = RobotState::kFailed;
  robot.target = -1;
  ++robot.token;
  dirty_[r] = 0;
  open_segment(r, SegmentKind::kDown, -1);
  propagate_impossible(offers_.recheck());
  // Temporal plans: a robot reserved for an action keeps the reservation while it may come
  // back; gone for good, the action cannot start. Separated pairs may now lack a second robot.
  drop_reservations(r);
  check_separations(std::vector<int>(offers_.open_reps()));
}

// Back in service: where it stopped (recover) or at its `position` (join); the next round may
// give it work - its own partly done actions first of all, if it wins them.
void Engine::return_to_service(int r, bool at_start) {
  RobotRun& robot = robots_[r];
  if (robot.state != RobotState::kFailed) return;
  close_segment(r);
  robot.state = RobotState::kIdle;
  robot.target = -1;
  if (at_start) robot.position = scenario_.robots[r].start;
  dirty_[r] = 1;
}

// Called by start(): resuming a given-back action (its robot's kept time), or starting it
// afresh - then any earlier attempt's execution was lost work.
void Engine::begin_attempt(int r, int action) {
  ActionState& state = actions_[action];
  if (state.started) return;  // first start, or the end of a preemption
  const Faults::Attempt attempt = faults_.begin(action, r);
  if (attempt.resumes) {
    state.remaining = attempt.remaining;
    state.started = true;  // start() reports kResumed
  }
  for (int k : attempt.lost) result_.segments[k].kind = SegmentKind::kAborted;
}

// An action that became impossible while a robot holds it (a predecessor, or a member of its
// binding group, can no longer be done) leaves that robot's agenda, so the robot does not wait
// for it for ever. Returns false for an action being executed: it finishes and counts as done.
bool Engine::drop_held(int id, const std::string& reason) {
  ActionState& state = actions_[id];
  const int r = state.robot;
  RobotRun& robot = robots_[r];
  if (robot.target == id) {
    if (robot.state == RobotState::kExecuting) return false;
    if (robot.state == RobotState::kTravelling && !scenario_.map.is_road_map()) {
      robot.position = current_location(r);
    }
    close_segment(r);
    ++robot.token;
    robot.state = RobotState::kIdle;
    robot.target = -1;
  }
  robot.agenda.erase(std::find(robot.agenda.begin(), robot.agenda.end(), id));
  emit(EventKind::kUnassigned, r, id, reason);
  state.robot = -1;
  dirty_[r] = 1;
  return true;
}

}  // namespace fleetplan::dispatcher::sim_detail
