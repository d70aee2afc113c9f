// The state of a run that the engine's parts share (engine.h): per action, per robot and per
// task. The engine owns it and changes it; a part such as the estimates (estimates.h) reads it.
#pragma once

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "dispatcher/model/scenario.h"
#include "dispatcher/sim/result.h"

namespace fleetplan::dispatcher::sim_detail {

// kReplaced: not started when its task was planned again (replans.cc); it never will be.
enum class ActionStatus { kPending, kOpen, kHeld, kDone, kImpossible, kReplaced };

// ActionState points into the tasks' action vectors; live mode appends tasks, and a moved Task
// keeps its vectors' buffers only if moving it cannot throw (then std::vector moves, not copies).
static_assert(std::is_nothrow_move_constructible_v<Task>);

struct ActionState {
  int task = 0;
  int index = 0;  // within the task
  const Action* action = nullptr;
  std::vector<int> successors;    // global ids
  std::vector<int> predecessors;  // global ids
  int preds_left = 0;
  int group_rep = -1;      // global id of the binding group's offered action (self if none)
  std::vector<int> group;  // rep only: every member, topological order, rep first
  int topo_rank = 0;
  std::vector<int> capability_ids;  // rep only: capabilities the group needs
  // rep only, while on offer: per robot, c of eq. 9 if it can ever do the group, else 0
  // (capabilities, reach, road map); computed once at release.
  std::vector<double> suitability;
  ActionStatus status = ActionStatus::kPending;
  int robot = -1;
  double remaining = 0;
  bool started = false;
  double first_start = -1;
  double end = -1;
  std::string reason;
  // Partly done work kept after a robot fault is the engine's Faults part's (faults.h).
  // Tasks whose completion waits for this action (Task::after, TaskDependency::kTaskCompletion).
  std::vector<int> completion_waiters;
  bool fails = false;  // this execution fails at its end (Scenario::failure_probability)
  // Timed orderings (ActionGraph::timed_orderings, temporal plans): this action may start only
  // when start_waits is 0, and may end only when end_waits is 0 - at the end of its duration
  // it holds (a wait segment, still executing) until then. on_start / on_end: the orderings
  // whose `from` point is this action's start / end: (action, its end rather than its start).
  int start_waits = 0;
  int end_waits = 0;
  std::vector<std::pair<int, bool>> on_start;
  std::vector<std::pair<int, bool>> on_end;
  bool start_announced = false;  // on_start applied (once, also if the action restarts)
  bool holding = false;          // its duration is over, it waits for end_waits
  // A temporal plan's demands on this action (separations, companions) are the engine's
  // TemporalDemands part's (temporal_demands.h).
};

struct RobotRun {
  Location position;        // where it stands, or where its current trip started
  std::vector<int> agenda;  // held actions, in order of service
  RobotState state = RobotState::kIdle;
  int target = -1;  // action it travels to, waits at or executes
  Location destination;
  double depart = 0;
  double arrive = 0;
  double exec_start = 0;
  std::uint64_t token = 0;  // bumped to cancel a scheduled arrival or finish
  bool segment_open = false;
  SegmentKind segment_kind = SegmentKind::kWait;
  double segment_start = 0;
  int segment_action = -1;
};

struct TaskRun {
  std::vector<int> actions;  // global ids in task order
  bool released = false;
  int left = 0;
  double first_start = -1;
  double completion = -1;
  bool done = false;
  bool missed = false;
  bool from_source = false;  // plan at release: its graph still comes from the task source
  std::string reason;        // why it has no actions: "not planned: ..."
  std::vector<int> awaits;   // steps of other tasks its completion waits for (Task::after)
  int plans = 1;             // its plans so far (replans.cc)
};

}  // namespace fleetplan::dispatcher::sim_detail
