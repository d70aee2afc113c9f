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

#include <deque>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "dispatcher/model/scenario.h"
#include "dispatcher/sim/result.h"
#include "dispatcher/sim/simulator.h"
#include "planner/errors.h"

namespace boost::archive {
class binary_oarchive;
class binary_iarchive;
}  // namespace boost::archive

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
  kReplanned,       // the task was planned again after a failure (`reason`: why, the new steps)
  kTaskFailed,      // the task can no longer be done (`reason`: not planned, no plan any more)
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
  std::string reason;  // cancel, unassignable, deadline_missed, replanned, task_failed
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
  // Plan at release and after failures, as in the simulator (sim/simulator.h): the fleet's
  // tasks and those released with planned_at_release get their graphs from the source; a failed
  // action's task is planned again by the replanner. LiveSession sets both for a planning
  // scenario (pipeline/release_planner.h).
  TaskSource task_source;
  TaskReplanner replan;
  // Compaction (docs/live.md, "Compaction"): once this many tasks finished since the last
  // compaction, and at least a quarter of the tasks listed, the finished ones leave the run -
  // memory stays flat in a session left running. finish() then reports the events, bars and
  // outcomes since, and metrics over the whole session. 0: never (`fleetplan serve` compacts
  // after 256; a session with a world never compacts yet).
  std::size_t compact_after = 0;
  // The ids of the last this many compacted tasks are still refused for a new task (a bridge
  // that reuses one by mistake is told); older ones may be used again - remembering every id of a
  // session left running for months would let its memory grow.
  std::size_t remembered_ids = 10000;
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
  // id may not be released twice. `planned_at_release`: the graph comes from the task source
  // (LiveOptions::task_source), now; a task it cannot plan gets task_failed.
  void release_task(Task task, bool planned_at_release = false);
  void robot_joined(Robot robot);  // a new name, or one that left
  void robot_left(const std::string& robot, const std::string& reason = "robot left");

  // What robots report. `task`/`action`, when not empty, must name the robot's current action.
  void arrived(const std::string& robot);
  void finished(const std::string& robot, const std::string& task = {},
                const std::string& action = {});
  void failed(const std::string& robot, const std::string& reason, const std::string& task = {},
              const std::string& action = {});
  void position(const std::string& robot, const Point& point);
  // Throws the LiveError finished() or failed() would for these arguments, and changes nothing.
  void check_report(const std::string& robot, const std::string& task = {},
                    const std::string& action = {}) const;

  // What the run has done and has in flight (the world's projection, docs/world.md).
  RunProgress progress() const;
  bool has_task(const std::string& id) const;
  std::size_t event_count() const;  // the run's events so far (finish() reports them)
  // Task `task`'s `index`-th action: its graph's, then those of plans made again ("pick@2").
  const Action& action(int task, int index) const;

  // The commands produced since the last call, in order. Compacts (LiveOptions::compact_after)
  // when it is time.
  std::vector<Command> take_commands();
  std::size_t compactions() const { return compactions_; }
  std::size_t tasks_compacted() const { return tasks_compacted_; }

  // A snapshot of the session (session_snapshot.cc, docs/live.md "Durable state"), read over a
  // dispatcher made from the same fleet and options. Not with a world (task source, replanner).
  bool can_snapshot() const;
  void save(boost::archive::binary_oarchive& archive);
  void load(boost::archive::binary_iarchive& archive);
  // Ends the session: open bars are closed at now() and the run is reported as the simulator
  // reports one (events, Gantt segments, outcomes with reasons, metrics). No input after it.
  SimulationResult finish();
  const Scenario& scenario() const;  // the fleet and every task so far

 private:
  int robot_index(const std::string& name) const;
  int task_index(const std::string& id) const;  // -1 if unknown
  // The names of the robots and tasks the scenario has gained since the last look, indexed
  // (a session of 100,000 tasks looks one up at every command).
  void index_names() const;
  void check_current(int robot, const std::string& task, const std::string& action) const;

  std::unique_ptr<sim_detail::Engine> engine_;
  std::size_t next_event_ = 0;
  bool finished_ = false;
  void compact();

  // The first of a name; a task that left in a compaction stays, as kCompacted, while it is one of
  // the last LiveOptions::remembered_ids that left (compacted_ids_, oldest first).
  static constexpr int kCompacted = -2;
  mutable std::unordered_map<std::string, int> robot_of_name_, task_of_id_;
  std::deque<std::string> compacted_ids_;
  std::size_t remembered_ids_ = 0;
  mutable std::size_t robots_indexed_ = 0, tasks_indexed_ = 0;
  std::size_t compact_after_ = 0;
  std::size_t finished_since_compaction_ = 0;  // tasks done or failed, actions unassignable
  std::size_t compactions_ = 0, tasks_compacted_ = 0;
};

}  // namespace fleetplan::dispatcher
