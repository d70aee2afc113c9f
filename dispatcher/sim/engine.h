// The dispatcher's state and event loop, shared by the simulator and live mode (internal to
// sim/ and live/; the APIs are sim/simulator.h and live/live_dispatcher.h).
//
// One core, two drivers. The simulator (simulate()) queues every release, arrival and finish
// itself and runs the queue to the end. Live mode (external_execution) queues only the releases
// of tasks a scenario file gave; robots report their arrivals, completions and failures, the
// bridge drives the clock, and tasks and robots come and go. Allocation rounds, the agenda rules
// and preemption are the same code in both (simulator.h lists the rules).
//
// The engine itself is the event loop and the robots' agendas and execution; it owns the run's
// state (run_state.h). Its other parts own their state and read the run through a View; what
// they find that the engine must act on they return (an assignment, an impossible action, a
// robot to re-decide), and the engine acts.
//
// engine.cc: the event loop, releases and offers, task bookkeeping.
// execution.cc: a robot's trips, the start, pause and end of its actions, the Gantt segments.
// replans.cc: action failures, and planning a task again from the world.
// outcomes.cc: the end of a run - every action's and task's fate, with the reason.
// rounds.cc: applying a round's answer; what nobody can do, propagated.
// offers.cc: what is on offer, who can ever do it (the check at release), and the round's
//            RoundProblem built from the fleet's state - a part with its own state (offers.h).
// external.cc: the inputs of live mode (tasks, robots joining and leaving, reports).
// faults.cc: robots out of service and back (scenario `events`, and live mode's leave/join);
//            the returns to come and the partly done work are a part with its own state
//            (faults.h).
// temporal_demands.cc: separated actions and reserved (present) robots of temporal plans - a
//                     part with its own state (temporal_demands.h).
// estimates.cc: expected finishes, robots' free times and the per-pair times of a round, for
//               policies that value time (policies/timed_values.h) - a part with its own
//               state (estimates.h), which reads the run's (run_state.h).
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <optional>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "dispatcher/model/scenario.h"
#include "dispatcher/policies/policy.h"
#include "dispatcher/sim/estimates.h"
#include "dispatcher/sim/faults.h"
#include "dispatcher/sim/offers.h"
#include "dispatcher/sim/renumbering.h"
#include "dispatcher/sim/result.h"
#include "dispatcher/sim/run_state.h"
#include "dispatcher/sim/simulator.h"
#include "dispatcher/sim/temporal_demands.h"

namespace boost::archive {
class binary_oarchive;
class binary_iarchive;
}  // namespace boost::archive

namespace fleetplan::dispatcher::sim_detail {

// kOffer: a released task's actions go on offer after its planning latency.
// kRobotEvent: a scenario fleet event (index into scenario_.events), after the rest of its batch.
// kWake: a round the policy asked for (RoundAssignment::wake_at).
enum class QueuedKind {
  kFinish = 0,
  kArrive = 1,
  kRelease = 2,
  kOffer = 3,
  kRobotEvent = 4,
  kWake = 5,
  kActionFailure = 6,  // Scenario::action_failures[index]
};

struct QueuedEvent {
  double time = 0;
  QueuedKind kind = QueuedKind::kRelease;
  int index = 0;  // robot or task
  std::uint64_t token = 0;
  std::uint64_t seq = 0;
  bool operator>(const QueuedEvent& o) const {
    if (time != o.time) return time > o.time;
    if (kind != o.kind) return kind > o.kind;
    if (index != o.index) return index > o.index;
    return seq > o.seq;
  }
};

// The event queue; compaction reaches its container to renumber what is queued.
class EventQueue
    : public std::priority_queue<QueuedEvent, std::vector<QueuedEvent>, std::greater<>> {
 public:
  std::vector<QueuedEvent>& items() { return c; }
  void reorder() { std::make_heap(c.begin(), c.end(), comp); }
};

class Engine {
 public:
  // external_execution: live mode (see the top of this file).
  Engine(const Scenario& scenario, const SimulationOptions& options,
         bool external_execution = false);
  SimulationResult run();  // simulation: to the end of the queue

  // Live mode (external.cc). Every input is at the current time; each runs the same
  // re-decide / allocation round / re-decide step as a batch of simulated events.
  double now() const { return now_; }
  // Moves the clock forward (never back) and releases the queued tasks due by then.
  void advance_to(double time);
  // Released now; returns its index. `from_source`: its graph comes from the task source at
  // the release (plan at release, live mode), like a scenario task's.
  int add_task(Task task, bool from_source = false);
  int add_robot(Robot robot);  // joins, or rejoins under a name that left; returns its index
  void remove_robot(int robot, const std::string& reason);  // its actions go back on offer
  void report_arrival(int robot);
  void report_finished(int robot);                           // the action it executes is done
  void report_failed(int robot, const std::string& reason);  // its current action
  void report_position(int robot, const Point& point);
  const Scenario& scenario() const { return scenario_; }
  RobotState robot_state(int robot) const { return robots_[robot].state; }
  int robot_target(int robot) const { return robots_[robot].target; }  // global action id or -1
  const std::vector<Event>& events() const { return result_.events; }
  const ActionState& action_state(int task, int index) const {
    return actions_[tasks_[task].actions[index]];
  }
  const ActionState& action_state(int id) const { return actions_[id]; }
  // Task `task`'s actions so far: its graph's, then those of the plans made again.
  int action_count(int task) const {
    return task < static_cast<int>(tasks_.size()) ? static_cast<int>(tasks_[task].actions.size())
                                                  : 0;
  }
  SimulationResult finish_run();  // outcomes and metrics so far; once, the last call

  // Live mode (compaction.cc, docs/live.md "Compaction"): the finished tasks - done, or with
  // nothing left that can happen - leave the run, and the others are numbered anew (in the same
  // order); their figures, and those of the events and bars so far, are folded into the
  // result's CompactedRun. Call it when every event so far has been read: the events go too.
  // Returns the ids of the tasks that left (none without compaction: a run with a task source
  // or a replanner keeps a world that counts on every step's number).
  std::vector<std::string> compact();

  // Live mode (engine_snapshot.cc, docs/live.md "Durable state"): the whole run's state written,
  // and read over an engine built from the same fleet file and options. Not for a run with a
  // task source or a replanner (its world is kept outside the engine): can_snapshot() says.
  bool can_snapshot() const;
  void save(boost::archive::binary_oarchive& archive);
  void load(boost::archive::binary_iarchive& archive);
  // The steps done and in flight (what a task source and a replanner see).
  RunProgress progress() const;

 private:
  // engine.cc
  void push(double time, QueuedKind kind, int index, std::uint64_t token);
  void index_task(int task);
  int index_actions(int task, const ActionGraph& graph);  // returns the first global id
  bool process_batch();  // the events at the queue's next time; false past the time limit
  void settle(bool trigger);
  void release(int task);
  void offer(int task);  // its actions go on offer (at release, or after a planning latency)
  // Each of `ids` that waits for an action that can no longer be done, with the reason.
  void add_impossible_waits(const std::vector<int>& ids,
                            std::vector<std::pair<int, std::string>>& out) const;
  // Plan at release: the task's graph from options_.task_source, indexed; false if not planned.
  bool take_from_source(int task, double* delay, std::string* detail);
  // Task::after: the task's actions wait for actions of earlier tasks (global ids linked).
  void link_dependencies(int task);
  void step_done_for(int task);  // execution.cc
  void complete_task(int task);
  // replans.cc: action failures, and planning a task again from the world.
  void schedule_action_failures();
  void apply_action_failure(int index);
  bool draw_failure(int action);  // Scenario::failure_probability, at a start
  void fail_action(int robot, const std::string& reason);
  void replan_task(int task, const std::string& why);
  void retire(int action, const std::string& reason);
  void install_plan(int task, std::optional<PlannedTask> given, const std::string& why);
  void link_new_dependencies(int task, const std::vector<TaskDependency>& after, int first_index);
  void arrive(int robot);
  void finish(int robot);
  void advance(int robot);
  int choose_target(int robot) const;
  bool at_location(int robot, int action) const;
  void depart(int robot, int action);
  void start(int robot, int action);
  void pause(int robot);
  Location current_location(int robot) const;
  void open_segment(int robot, SegmentKind kind, int action);
  void close_segment(int robot);
  void emit(EventKind kind, int robot, int action, std::string detail = {});
  void emit_task(EventKind kind, int task, std::string detail = {});
  void finalize(bool stopped);  // outcomes.cc
  // compaction.cc
  bool removable(int task, const std::vector<char>& pinned) const;
  void fold_task(int task, std::set<std::string>& failed);
  void fold_history(std::set<std::string>& failed);
  void renumber(const Renumbering& numbers);
  template <class Archive>
  void state(Archive& archive);  // engine_snapshot.cc
  bool is_emergency(int action) const;
  bool ready(int action) const {
    return actions_[action].preds_left == 0 && actions_[action].start_waits == 0 &&
           temporal_.companions_present(action);
  }
  // A timed ordering's `from` point was reached: its targets' counts go down; a held action
  // whose last end wait this was finishes now.
  void reach_timed(const std::vector<std::pair<int, bool>>& targets);

  // rounds.cc: what the offers part (offers_) finds, acted on.
  void mark_impossible(int task);
  void propagate_impossible(std::vector<std::pair<int, std::string>> work);
  // Returns the number of assignments made. In a simulation whose queue holds no event but
  // requested rounds (a quiet fleet's last round) nothing may be put off (RoundProblem::may_defer).
  int allocation_round();
  void assign(int robot, int rep);

  // What the temporal demands part (temporal_.*, temporal_demands.h) finds, acted on.
  void check_separations(const std::vector<int>& reps);  // impossible ones reported
  void release_reservations(int action);                 // the action ended, or can never be done
  void drop_reservations(int robot);                     // it left for good

  // external.cc
  // keep_partial: a robot fault - its partly done work waits for it (Faults::keep)
  void give_back(int robot, std::vector<int> reps, const std::string& reason,
                 bool keep_partial = false);
  void reoffer(int old_rep);

  // faults.cc: scenario fleet events, and the out-of-service core live mode shares
  void schedule_fleet_events();
  void apply_fleet_event(int index);
  void take_out_of_service(int robot, const std::string& reason, bool keep_partial);
  void return_to_service(int robot, bool at_start);
  bool may_serve(int robot) const;            // in service, or out with a recover/join to come
  void begin_attempt(int robot, int action);  // a given-back action: resume or fresh start
  bool drop_held(int action, const std::string& reason);  // impossible now; false if executing
  bool work_left() const;  // a task to release, or an action pending, on offer or held

  Scenario scenario_;  // own copy: live mode appends tasks and robots
  SimulationOptions options_;
  bool external_ = false;
  double now_ = 0;
  std::vector<std::pair<int, int>> done_steps_;  // (task, action) in the order they finished
  std::deque<ActionGraph> replanned_graphs_;     // the graphs of plans made again (stable)
  std::mt19937_64 failure_rng_;                  // Scenario::failure_probability draws
  std::optional<PlannedTask> probe_;            // replan_task: the failed task's new plan
  std::uint64_t seq_ = 0;
  EventQueue queue_;
  std::vector<ActionState> actions_;
  std::vector<RobotRun> robots_;
  std::vector<TaskRun> tasks_;
  std::vector<char> dirty_;     // robots to re-decide after this batch
  double wake_queued_ = -1;     // the latest kWake in the queue (no second one before it)
  int wakes_in_queue_ = 0;
  SimulationResult result_;
  bool finished_ = false;  // finish_run() moved result_ out
  Faults faults_;  // returns to come, partly done work (faults.h)
  // Separations and reserved robots of temporal plans (temporal_demands.h).
  TemporalDemands temporal_{TemporalDemands::View{scenario_, actions_, robots_, tasks_,
                                                  [this](int r) { return may_serve(r); }}};
  // The times of rounds for policies that value time; reads the state above (estimates.h).
  Estimates estimates_{Estimates::View{
      scenario_, now_, actions_, robots_, tasks_, [this](int r) { return current_location(r); },
      [this](int a) { return ready(a); }, [this](int r) { return may_serve(r); }}};
  // What is on offer, who can do it, and the rounds (offers.h); the policy is its.
  Offers offers_;
};

}  // namespace fleetplan::dispatcher::sim_detail
