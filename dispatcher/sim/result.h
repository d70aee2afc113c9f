// What one simulated run produces: the event log, the per-robot timeline (for the Gantt chart),
// the fate of every action and task, auction statistics and the metrics.
//
// The simulator (sim/simulator.h) fills it; report/ renders it (table, SVG, JSON, JSON lines).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace fleetplan::dispatcher {

enum class EventKind {
  kTaskReleased,
  kAuction,             // an allocation round ran (detail: actions, bidders, iterations)
  kAssigned,            // robot now holds action
  kUnassigned,          // robot gave an action back (a fault, or it left the fleet)
  kDeparted,            // robot starts travelling to the action's location
  kArrived,             // robot reached the location
  kStarted,             // execution began
  kPreempted,           // robot paused this (normal) action for an emergency one
  kResumed,             // robot resumed the paused action
  kCompleted,           // action done
  kTaskCompleted,       // last action of the task done
  kDeadlineMissed,      // a task finished after (or is still open at) its deadline
  kActionUnassignable,  // reported with a reason: no capable robot, unreachable, ...
  kRobotFailed,         // robot out of service (a fault, detail: the reason); its actions go back
  kRobotRecovered,      // a failed robot is back in service where it stopped
  kRobotJoined,         // a robot entered the fleet (scenario `join`, live robot_joined)
  kRobotLeft,           // a robot left the fleet (scenario `leave`, live robot_left)
  kActionFailed,        // an executing action failed (detail: why); its effects did not happen
  kTaskReplanned,       // a task's remaining goal planned again (detail: why, the new steps)
  kTaskFailed,          // a task that can no longer be done (detail: why - not planned at its
                        // release, or no plan for it any more after a failure)
};
const char* to_string(EventKind kind);

struct Event {
  double time = 0;
  EventKind kind = EventKind::kTaskReleased;
  std::string robot;   // may be empty
  std::string task;    // may be empty
  std::string action;  // may be empty
  std::string detail;  // human-readable extra information
};

// kDown: out of service (failed, or not in the fleet). kAborted: execution a fault interrupted
// and whose work was thrown away (the action was started afresh, or never finished).
enum class SegmentKind { kTravel, kWait, kExecute, kDown, kAborted };
const char* to_string(SegmentKind kind);

// One bar of the Gantt chart: robot did `kind` for `action` of `task` over [start, end).
struct Segment {
  std::string robot;
  SegmentKind kind = SegmentKind::kExecute;
  double start = 0;
  double end = 0;
  std::string task;
  std::string action;
  bool emergency = false;
};

struct ActionOutcome {
  std::string task;
  std::string action;
  std::string robot;  // who did it; empty if nobody
  bool done = false;
  double start = -1;  // first execution start
  double end = -1;    // completion
  std::string reason;  // why not done (e.g. "no robot has capability weld")
  bool replaced = false;  // never started: its task was planned again (reason says why)
};

struct TaskOutcome {
  std::string id;
  bool emergency = false;
  double release = 0;
  double deadline = 0;   // +inf when none
  double first_start = -1;  // first execution start of any of its actions
  double completion = -1;   // when its last action finished; -1 if not done
  bool done = false;
  bool deadline_missed = false;
  // Why it was not done where no action of it says: "not planned: <why>" (plan at release), or
  // "its goal counts on <task>/<action>, which cannot be done" (docs/world.md).
  std::string reason;
};

struct RobotMetrics {
  std::string robot;
  double wait = 0;  // at an action's location, waiting for a predecessor (docs/method.md)
  double travel = 0;
  double busy = 0;  // executing
  double idle = 0;  // makespan - wait - travel - busy - down
  int actions_done = 0;
  double down = 0;  // out of service (failed, or not in the fleet) within the makespan
};

struct Metrics {
  double total_wait = 0;  // the paper's metric, first
  std::vector<RobotMetrics> robots;
  double total_travel = 0;
  double total_busy = 0;
  double total_idle = 0;
  double mean_response = 0;     // release -> first start, over tasks that started
  double mean_completion = 0;   // release -> completion, over completed tasks
  double emergency_response = 0;  // mean release -> first start over emergency tasks (0 if none)
  double makespan = 0;          // last completion time
  int deadline_misses = 0;
  double busy_cv = 0;  // coefficient of variation of per-robot busy time (load balance)
  int tasks_done = 0;
  int tasks_total = 0;
  int actions_not_done = 0;  // each reported with a reason in ActionOutcome (replaced ones not)
  int robot_faults = 0;      // robots that failed (scenario `fail` events, live reports)
  double lost_work = 0;      // minutes of execution thrown away by faults (kAborted segments)
  int action_failures = 0;   // executions that failed (kActionFailed)
  int replans = 0;           // tasks planned again after a failure (kTaskReplanned)
  double replanning_seconds = 0;  // wall time of those plans
  int tasks_recovered = 0;   // tasks done although one of their actions failed
};

struct RoundStatistics {
  double time = 0;   // simulated minute
  int actions = 0;   // actions on offer
  int bidders = 0;   // robots allowed to bid
  int iterations = 0;  // bids placed (auction) or augmentations (optimal-round)
  double seconds = 0;  // wall time of the round
  double total_value = 0;  // sum of v_ij of the assignments made
};

// What a live session's compaction (docs/live.md, "Compaction") took out of a result: the
// finished tasks' outcomes and the bars, events and rounds before them, as the figures the
// metrics need (compute_metrics() starts from these and goes on with what the result still
// lists, in the same order, so the sums come out as without compaction).
struct CompactedRun {
  std::vector<RobotMetrics> robots;  // wait, travel, busy and actions_done so far, by name
  std::vector<Segment> down;         // kDown bars (clipped at the makespan only at the end)
  double lost_work = 0;
  double makespan = 0;
  int actions_not_done = 0;
  int robot_faults = 0;
  int action_failures = 0;
  int replans = 0;
  int tasks_recovered = 0;
  std::vector<std::string> failed_tasks;  // tasks still listed with an action failure folded
  int tasks_total = 0;
  int tasks_done = 0;
  int tasks_started = 0;
  int emergencies_started = 0;
  int deadline_misses = 0;
  double response_sum = 0;
  double completion_sum = 0;
  double emergency_response_sum = 0;
  // How much left the result: tasks, actions, events, bars (not counting `down`), rounds.
  std::size_t tasks = 0, actions = 0, events = 0, segments = 0, rounds = 0;
};

struct SimulationResult {
  std::string policy;
  std::string scenario;
  std::vector<Event> events;  // in time order
  std::vector<Segment> segments;
  std::vector<ActionOutcome> actions;
  std::vector<TaskOutcome> tasks;
  std::vector<RoundStatistics> rounds;
  double replanning_seconds = 0;  // wall time spent planning tasks again (Metrics has it too)
  CompactedRun compacted;         // live mode: what compaction took out of the lists above
  Metrics metrics;
};

}  // namespace fleetplan::dispatcher
