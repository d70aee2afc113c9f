#include "dispatcher/live/live_dispatcher.h"

#include <fmt/format.h>

#include <stdexcept>

#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher {

const char* to_string(CommandKind kind) {
  switch (kind) {
    case CommandKind::kAssign:
      return "assign";
    case CommandKind::kGoto:
      return "goto";
    case CommandKind::kStart:
      return "start";
    case CommandKind::kPreempt:
      return "preempt";
    case CommandKind::kResume:
      return "resume";
    case CommandKind::kCancel:
      return "cancel";
    case CommandKind::kUnassignable:
      return "unassignable";
    case CommandKind::kTaskDone:
      return "task_done";
    case CommandKind::kDeadlineMissed:
      return "deadline_missed";
    case CommandKind::kReplanned:
      return "replanned";
    case CommandKind::kTaskFailed:
      return "task_failed";
  }
  return "?";
}

LiveError::LiveError(std::string field, const std::string& message)
    : planner::InputError({}, field.empty() ? message : field + ": " + message),
      field_(std::move(field)) {}

LiveDispatcher::LiveDispatcher(const Scenario& fleet, const LiveOptions& options) {
  SimulationOptions sim;
  sim.policy = options.policy;
  sim.task_source = options.task_source;
  sim.replan = options.replan;
  compact_after_ = options.compact_after;
  remembered_ids_ = options.remembered_ids;
  engine_ = std::make_unique<sim_detail::Engine>(fleet, sim, /*external_execution=*/true);
  engine_->advance_to(0);  // tasks of the fleet file released at minute 0
}

LiveDispatcher::~LiveDispatcher() = default;

double LiveDispatcher::now() const {
  return engine_->now();
}

const Scenario& LiveDispatcher::scenario() const {
  return engine_->scenario();
}

void LiveDispatcher::advance_to(double minute) {
  if (finished_) throw LiveError("", "the session has ended");
  if (minute < now()) {
    throw LiveError("time",
                    fmt::format("the clock cannot go back (now {}, got {})", now(), minute));
  }
  engine_->advance_to(minute);
}

void LiveDispatcher::release_task(Task task, bool planned_at_release) {
  if (finished_) throw LiveError("", "the session has ended");
  if (has_task(task.id)) throw LiveError("task.id", "task " + task.id + " was released before");
  try {
    task.graph.validate();
  } catch (const std::invalid_argument& e) {
    throw LiveError("task.actions", e.what());
  }
  engine_->add_task(std::move(task), planned_at_release);
}

RunProgress LiveDispatcher::progress() const {
  return engine_->progress();
}

std::size_t LiveDispatcher::event_count() const {
  return engine_->events().size();
}

void LiveDispatcher::index_names() const {
  const Scenario& s = scenario();
  for (; tasks_indexed_ < s.tasks.size(); ++tasks_indexed_) {
    task_of_id_.emplace(s.tasks[tasks_indexed_].id, static_cast<int>(tasks_indexed_));
  }
  // A robot that joins again under its name keeps its index.
  for (; robots_indexed_ < s.robots.size(); ++robots_indexed_) {
    robot_of_name_.emplace(s.robots[robots_indexed_].name, static_cast<int>(robots_indexed_));
  }
}

int LiveDispatcher::task_index(const std::string& id) const {
  index_names();
  const auto it = task_of_id_.find(id);
  return it == task_of_id_.end() || it->second < 0 ? -1 : it->second;
}

bool LiveDispatcher::has_task(const std::string& id) const {
  index_names();
  return task_of_id_.count(id) > 0;  // also one that left in a compaction
}

const Action& LiveDispatcher::action(int task, int index) const {
  return *engine_->action_state(task, index).action;
}

void LiveDispatcher::check_report(const std::string& robot, const std::string& task,
                                  const std::string& action) const {
  check_current(robot_index(robot), task, action);
}

void LiveDispatcher::robot_joined(Robot robot) {
  if (finished_) throw LiveError("", "the session has ended");
  if (robot.capabilities.empty()) throw LiveError("robot.capabilities", "a robot needs one");
  try {
    engine_->add_robot(std::move(robot));
  } catch (const std::invalid_argument& e) {
    throw LiveError("robot.name", e.what());
  }
}

int LiveDispatcher::robot_index(const std::string& name) const {
  index_names();
  const auto it = robot_of_name_.find(name);
  if (it == robot_of_name_.end()) throw LiveError("robot", "unknown robot '" + name + "'");
  if (engine_->robot_state(it->second) == RobotState::kFailed) {
    throw LiveError("robot", "robot " + name + " has left the fleet");
  }
  return it->second;
}

void LiveDispatcher::check_current(int r, const std::string& task,
                                   const std::string& action) const {
  const int target = engine_->robot_target(r);
  if (target < 0) {
    throw LiveError("robot", "robot " + scenario().robots[r].name + " holds no current action");
  }
  const sim_detail::ActionState& state = engine_->action_state(target);
  const std::string& task_id = scenario().tasks[state.task].id;
  if (!task.empty() && task != task_id) {
    throw LiveError("task", fmt::format("robot {} works on task {}, not {}",
                                        scenario().robots[r].name, task_id, task));
  }
  if (!action.empty() && action != state.action->name) {
    throw LiveError("action", fmt::format("robot {} works on action {}, not {}",
                                          scenario().robots[r].name, state.action->name, action));
  }
}

void LiveDispatcher::robot_left(const std::string& robot, const std::string& reason) {
  engine_->remove_robot(robot_index(robot), reason);
}

void LiveDispatcher::arrived(const std::string& robot) {
  const int r = robot_index(robot);
  try {
    engine_->report_arrival(r);
  } catch (const std::invalid_argument& e) {
    throw LiveError("robot", e.what());
  }
}

void LiveDispatcher::finished(const std::string& robot, const std::string& task,
                              const std::string& action) {
  const int r = robot_index(robot);
  check_current(r, task, action);
  try {
    engine_->report_finished(r);
  } catch (const std::invalid_argument& e) {
    throw LiveError("robot", e.what());
  }
}

void LiveDispatcher::failed(const std::string& robot, const std::string& reason,
                            const std::string& task, const std::string& action) {
  const int r = robot_index(robot);
  check_current(r, task, action);
  try {
    engine_->report_failed(r, reason.empty() ? "failed" : reason);
  } catch (const std::invalid_argument& e) {
    throw LiveError("robot", e.what());
  }
}

void LiveDispatcher::position(const std::string& robot, const Point& point) {
  const int r = robot_index(robot);
  try {
    engine_->report_position(r, point);
  } catch (const std::invalid_argument& e) {
    throw LiveError("position", e.what());
  }
}

std::vector<Command> LiveDispatcher::take_commands() {
  const auto& events = engine_->events();
  const Scenario& s = scenario();
  std::vector<Command> commands;
  for (; next_event_ < events.size(); ++next_event_) {
    const Event& event = events[next_event_];
    Command c;
    switch (event.kind) {
      case EventKind::kAssigned:
        c.kind = CommandKind::kAssign;
        break;
      case EventKind::kDeparted:
        c.kind = CommandKind::kGoto;
        break;
      case EventKind::kStarted:
        c.kind = CommandKind::kStart;
        break;
      case EventKind::kPreempted:
        c.kind = CommandKind::kPreempt;
        break;
      case EventKind::kResumed:
        c.kind = CommandKind::kResume;
        break;
      case EventKind::kUnassigned:
        c.kind = CommandKind::kCancel;
        break;
      case EventKind::kActionUnassignable:
        c.kind = CommandKind::kUnassignable;
        break;
      case EventKind::kTaskCompleted:
        c.kind = CommandKind::kTaskDone;
        break;
      case EventKind::kDeadlineMissed:
        c.kind = CommandKind::kDeadlineMissed;
        break;
      case EventKind::kTaskReplanned:
        c.kind = CommandKind::kReplanned;
        break;
      case EventKind::kTaskFailed:
        c.kind = CommandKind::kTaskFailed;
        break;
      default:
        continue;  // rounds, arrivals, completions: the bridge knows or does not need them
    }
    finished_since_compaction_ += event.kind == EventKind::kTaskCompleted ||
                                  event.kind == EventKind::kTaskFailed ||
                                  event.kind == EventKind::kActionUnassignable;
    c.time = event.time;
    c.robot = event.robot;
    c.task = event.task;
    c.action = event.action;
    if (c.kind == CommandKind::kCancel || c.kind == CommandKind::kUnassignable ||
        c.kind == CommandKind::kDeadlineMissed || c.kind == CommandKind::kReplanned ||
        c.kind == CommandKind::kTaskFailed) {
      c.reason = event.detail;
    }
    if (const int t = task_index(event.task); t >= 0) {
      c.emergency = s.tasks[t].is_emergency();
      for (int a = 0; a < engine_->action_count(t); ++a) {
        const Action& action = this->action(t, a);
        if (action.name != event.action) continue;
        c.capability = action.capability;
        c.at = action.location;
        c.duration = action.duration;
        c.remaining = engine_->action_state(t, a).remaining;
      }
    }
    commands.push_back(std::move(c));
  }
  if (compact_after_ > 0 && finished_since_compaction_ >= compact_after_ &&
      4 * finished_since_compaction_ >= scenario().tasks.size()) {
    compact();
  }
  return commands;
}

// Every event has been read: the engine lets the finished tasks go and numbers the others anew.
void LiveDispatcher::compact() {
  index_names();
  const std::vector<std::string> removed = engine_->compact();
  next_event_ = 0;  // the events went too
  finished_since_compaction_ = 0;
  ++compactions_;
  tasks_compacted_ += removed.size();
  for (const std::string& id : removed) {
    task_of_id_[id] = kCompacted;
    compacted_ids_.push_back(id);
  }
  for (; compacted_ids_.size() > remembered_ids_; compacted_ids_.pop_front()) {
    task_of_id_.erase(compacted_ids_.front());  // still kCompacted: its id was refused since
  }
  const Scenario& s = scenario();
  for (int t = 0; t < static_cast<int>(s.tasks.size()); ++t) task_of_id_[s.tasks[t].id] = t;
  tasks_indexed_ = s.tasks.size();
}

SimulationResult LiveDispatcher::finish() {
  if (finished_) throw LiveError("", "the session has ended");
  finished_ = true;
  return engine_->finish_run();
}

}  // namespace fleetplan::dispatcher
