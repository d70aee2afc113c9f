// Live dispatch: feed a running fleet's events to the dispatcher, read its commands.
//
// This is the dispatcher's public API for embedding (docs/embedding.md) and the engine behind
// `fleetplan serve` (docs/live.md, the JSON-lines protocol in live/protocol.h). It runs the
// simulator's core (sim/engine.h) with the robots in the loop: allocation rounds at every task
// release and action completion, the same agendas, waiting and preemption rules
// (sim/simulator.h) - but travel and execution happen in the world, so robots report when they
// arrive and when an action is finished or failed, and the caller drives the clock.
//
//   LiveDispatcher live(fleet);                 // robots (and tasks released later, if any)
//   live.release_task(task);                    // now, at live.now()
//   for (const Command& c : live.take_commands()) send(c);   // assign, goto, start, ...
//   live.advance_to(3.5); live.arrived("turtlebot1"); live.finished("ur5_1"); ...
//
// Times are minutes on the caller's clock, which only moves forward. Every method either
// applies the whole input or throws LiveError and changes nothing.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dispatcher/model/scenario.h"
#include "dispatcher/sim/result.h"
#include "planner/errors.h"

namespace fleetplan::dispatcher {

namespace sim_detail {
class Engine;
}

enum class CommandKind {
  kAssign,          // robot now holds the action (its agenda grew)
  kGoto,            // drive to the action's location
  kStart,           // execute the action now (`duration` minutes, or `remaining`)
  kPreempt,         // pause the (normal) action for an emergency one; `remaining` is kept
  kResume,          // resume the paused action
  kCancel,          // robot no longer holds the action (`reason`); someone else may get it
  kUnassignable,    // nobody can ever do the action (`reason`); no robot named
  kTaskDone,        // last action of the task finished
  kDeadlineMissed,  // the task finished after its deadline
};
const char* to_string(CommandKind kind);

struct Command {
  CommandKind kind = CommandKind::kAssign;
  double time = 0;
  std::string robot;  // empty for task-level commands
  std::string task;
  std::string action;
  std::string capability;  // assign, goto, start
  Location at;             // assign, goto, start: where the action is done
  double duration = 0;     // assign, start: listed execution time
  double remaining = 0;    // start, preempt, resume: execution time left
  bool emergency = false;
  std::string reason;  // cancel, unassignable, deadline_missed
};

// A live input that cannot be applied; `field` names the input that is wrong ("robot",
// "time", "task.id", ...), as the protocol reports it.
class LiveError : public planner::InputError {
 public:
  LiveError(std::string field, const std::string& message);
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

struct LiveOptions {
  std::string policy = "auction";  // see policy_names()
};

class LiveDispatcher {
 public:
  // `fleet`'s robots start at their positions at minute 0; its tasks (may be none) are released
  // when the clock passes their release times. Throws std::invalid_argument for an unknown
  // policy.
  explicit LiveDispatcher(const Scenario& fleet, const LiveOptions& options = {});
  ~LiveDispatcher();
  LiveDispatcher(const LiveDispatcher&) = delete;
  LiveDispatcher& operator=(const LiveDispatcher&) = delete;

  double now() const;
  void advance_to(double minute);  // LiveError("time") if it goes back

  // A task with its action graph (ActionGraph::validate()d), released now. A task of the same
  // id may not be released twice.
  void release_task(Task task);
  void robot_joined(Robot robot);  // a new name, or one that left
  void robot_left(const std::string& robot, const std::string& reason = "robot left");

  // What robots report. `task`/`action`, when not empty, must name the robot's current action.
  void arrived(const std::string& robot);
  void finished(const std::string& robot, const std::string& task = {},
                const std::string& action = {});
  void failed(const std::string& robot, const std::string& reason, const std::string& task = {},
              const std::string& action = {});
  void position(const std::string& robot, const Point& point);

  // The commands produced since the last call, in order.
  std::vector<Command> take_commands();
  // Ends the session: open bars are closed at now() and the run is reported as the simulator
  // reports one (events, Gantt segments, outcomes with reasons, metrics). No input after it.
  SimulationResult finish();
  const Scenario& scenario() const;  // the fleet and every task so far

 private:
  int robot_index(const std::string& name) const;
  void check_current(int robot, const std::string& task, const std::string& action) const;

  std::unique_ptr<sim_detail::Engine> engine_;
  std::size_t next_event_ = 0;
  bool finished_ = false;
};

}  // namespace fleetplan::dispatcher
