// The inputs of live mode: the clock, new tasks, robots joining and leaving, and what robots
// report (arrival, completion, failure, position). Each input ends with the same step as a
// batch of simulated events (settle), so rounds and agendas follow the simulator's rules.
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher::sim_detail {

void Engine::advance_to(double time) {
  while (!queue_.empty() && queue_.top().time <= time) {
    // Past the scenario's time limit nothing queued happens any more (as in a simulation).
    if (queue_.top().time > scenario_.time_limit) break;
    if (queue_.top().kind != QueuedKind::kWake) {
      process_batch();
      continue;
    }
    // Rounds the policy asked for: in live mode nothing is simulated between two reports (a
    // robot's estimated arrival may pass unreported), so a round asking for another soon
    // after could repeat all the way to a far clock. The wakes due before the next other event
    // (or the new time) are one round, then.
    while (!queue_.empty() && queue_.top().kind == QueuedKind::kWake && queue_.top().time <= time) {
      queue_.pop();
      --wakes_in_queue_;
    }
    const double at =
        std::min(!queue_.empty() && queue_.top().time <= time ? queue_.top().time : time,
                 std::max(now_, scenario_.time_limit));
    push(at, QueuedKind::kWake, 0, 0);
    wake_queued_ = at;
    process_batch();  // its new wakes come after `at`
  }
  now_ = std::max(now_, time);
}

int Engine::add_task(Task task, bool from_source) {
  task.release = now_;
  scenario_.tasks.push_back(std::move(task));
  const int t = static_cast<int>(scenario_.tasks.size()) - 1;
  tasks_.resize(t + 1);
  if (from_source && options_.task_source) {
    tasks_[t].from_source = true;  // release() takes its graph from the source
  } else {
    index_task(t);
    link_dependencies(t);
  }
  release(t);
  settle(true);
  return t;
}

int Engine::add_robot(Robot robot) {
  int r = -1;
  for (int i = 0; i < static_cast<int>(robots_.size()); ++i) {
    if (scenario_.robots[i].name == robot.name) r = i;
  }
  if (r >= 0 && robots_[r].state != RobotState::kFailed) {
    throw std::invalid_argument("robot " + robot.name + " is already in the fleet");
  }
  if (r < 0) {
    scenario_.robots.push_back(std::move(robot));
    robots_.emplace_back();
    dirty_.push_back(0);
    r = static_cast<int>(robots_.size()) - 1;
  } else {
    close_segment(r);  // its time out of service
    scenario_.robots[r] = std::move(robot);
    robots_[r] = RobotRun{};
    temporal_.forget_robot(r);
    faults_.forget_robot(r);
  }
  robots_[r].position = scenario_.robots[r].start;
  robots_[r].state = RobotState::kIdle;
  offers_.index_robot(r);
  emit(EventKind::kRobotJoined, r, -1);
  // The new robot may be able to do what is on offer, and what nobody could do so far.
  offers_.robot_joined(r);
  settle(true);
  return r;
}

void Engine::remove_robot(int r, const std::string& reason) {
  if (robots_[r].state == RobotState::kFailed) return;
  emit(EventKind::kRobotLeft, r, -1, reason);
  take_out_of_service(r, reason, /*keep_partial=*/false);  // faults.cc, as scenario faults
  settle(true);
}

void Engine::report_arrival(int r) {
  if (robots_[r].state != RobotState::kTravelling) {
    throw std::invalid_argument(fmt::format("robot {} is not travelling (it is {})",
                                            scenario_.robots[r].name, to_string(robots_[r].state)));
  }
  arrive(r);
  settle(offers_.policy().plans_ahead());  // as in the simulation (engine.cc)
}

void Engine::report_finished(int r) {
  if (robots_[r].state != RobotState::kExecuting) {
    throw std::invalid_argument(fmt::format("robot {} is not executing an action (it is {})",
                                            scenario_.robots[r].name, to_string(robots_[r].state)));
  }
  finish(r);
  settle(true);
}

void Engine::report_failed(int r, const std::string& reason) {
  const RobotRun& robot = robots_[r];
  if (robot.target < 0 || robot.state == RobotState::kFailed ||
      actions_[robot.target].robot != r) {  // reserved: it stays with another robot's action
    throw std::invalid_argument(
        fmt::format("robot {} has no current action", scenario_.robots[r].name));
  }
  fail_action(r, reason);
  settle(true);
}

void Engine::report_position(int r, const Point& point) {
  RobotRun& robot = robots_[r];
  if (scenario_.robots[r].is_fixed()) return;  // a fixed robot acts from where it stands
  Location here{"", point, -1};
  if (scenario_.map.is_road_map()) {
    // On a road map a robot stands at a waypoint: distances are measured between waypoints.
    const auto& waypoints = scenario_.map.waypoints();
    for (int w = 0; w < static_cast<int>(waypoints.size()) && here.waypoint < 0; ++w) {
      if (euclidean(waypoints[w].point, point) <= 1e-6) here = {waypoints[w].name, point, w};
    }
    if (here.waypoint < 0) {
      throw std::invalid_argument(fmt::format(
          "({}, {}) is not a waypoint: with a road map a position must be one", point.x, point.y));
    }
  }
  if (robot.state == RobotState::kTravelling) {
    // The trip goes on from here: bids measure from the reported point.
    const double left = scenario_.map.distance(here, robot.destination);
    robot.position = here;
    robot.depart = now_;
    robot.arrive = now_ + left / scenario_.robots[r].speed;
  } else if (robot.state == RobotState::kIdle) {
    robot.position = here;
  }
}

// The robot gives back the binding groups `reps` stand for: the actions not done go back on
// offer, each with a cancel event. Whoever takes them starts them afresh - except, after a
// fault (keep_partial), this robot itself, which resumes with the time that was left.
void Engine::give_back(int r, std::vector<int> reps, const std::string& reason, bool keep_partial) {
  RobotRun& robot = robots_[r];
  for (int rep : reps) {
    for (int member : actions_[rep].group) {
      ActionState& state = actions_[member];
      if (state.status != ActionStatus::kHeld || state.robot != r) continue;
      double left = state.remaining;
      if (robot.target == member) {
        // On a road map a robot stopped mid-trip stands where the trip began (a waypoint).
        if (robot.state == RobotState::kTravelling && !scenario_.map.is_road_map()) {
          robot.position = current_location(r);
        }
        if (robot.state == RobotState::kExecuting) {
          left = std::max(0.0, left - (now_ - robot.exec_start));
        }
        close_segment(r);
        ++robot.token;  // cancels a scheduled arrival or finish
        robot.state = RobotState::kIdle;
        robot.target = -1;
      }
      if (keep_partial && state.started) {
        faults_.keep(member, r, left);
      } else if (!keep_partial) {
        faults_.drop(member, r);
      }
      state.status = ActionStatus::kOpen;
      state.robot = -1;
      state.remaining = state.action->duration;
      state.started = false;
      robot.agenda.erase(std::find(robot.agenda.begin(), robot.agenda.end(), member));
      emit(EventKind::kUnassigned, r, member, reason);
    }
    reoffer(rep);
  }
  dirty_[r] = 1;
}

// A group whose first actions are done is offered as its first action not done yet.
void Engine::reoffer(int old_rep) {
  std::vector<int> left;
  for (int member : actions_[old_rep].group) {
    if (actions_[member].status != ActionStatus::kDone) left.push_back(member);
  }
  if (left.empty()) return;
  const int rep = left.front();
  if (rep != old_rep) {
    actions_[old_rep].group.clear();
    actions_[rep].group = left;
    actions_[rep].capability_ids = actions_[old_rep].capability_ids;
    for (int member : left) actions_[member].group_rep = rep;
  }
  const std::string why = offers_.compute(rep);
  if (!why.empty()) {
    std::vector<std::pair<int, std::string>> work;
    for (int member : left) work.emplace_back(member, why);
    propagate_impossible(std::move(work));
    return;
  }
  offers_.open_once(rep);
}

// The result moves out (a long session's events and bars are most of its memory: a copy would
// double it at the end); the engine takes no input after it.
SimulationResult Engine::finish_run() {
  if (finished_) throw std::logic_error("the run was finished before");
  finished_ = true;
  finalize(false);
  return std::move(result_);
}

}  // namespace fleetplan::dispatcher::sim_detail
