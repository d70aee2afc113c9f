// Tasks and their action graphs.
//
// The paper's Task = <TaskID, Actions, ReleaseTime, Deadline, Description, Priority>, and
// action = <capability, location> (docs/method.md, "Model"), plus what execution needs: a
// duration (execution time at the location; travel is extra), a binding group (actions of one
// task that name the same abstract robot in the plan must go to one physical robot), and
// ordering edges. Scenarios give action graphs directly, or as PDDL whose plans become them
// (decompose/).
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "dispatcher/model/geometry.h"

namespace fleetplan::dispatcher {

constexpr double kNoDeadline = std::numeric_limits<double>::infinity();

struct Action {
  std::string name;        // unique within its task, e.g. "pick"
  std::string capability;  // the one capability it needs
  Location location;
  double duration = 0;         // minutes of execution at the location
  std::string binding_group;   // empty: none; same non-empty group = same robot
  std::string robot_type;      // abstract robot type from the plan (informative); may be empty
  // The abstract robot (plan object) the action binds to, e.g. "robot_1"; may be empty. The
  // task's other actions with the same actor are that robot's steps; a plan made again after a
  // failure gives its steps to the robot that played that role before.
  std::string actor;
  // Temporal plans: other abstract robots of the plan that must stay at the action's location
  // while it runs (IROS `wait_load_at_machine ?r ?h ?m`: ?h). The robot that did the actor's
  // latest step before this action is held there, reserved, until this action ends; it must be
  // another robot than this action's (sim/simulator.h, docs/temporal.md).
  std::vector<std::string> present;
  // The plan step it executes, as the plan prints it ("(pick arm_1 tray pharmacy)"); empty for
  // an action given by hand. The world (dispatcher/world) applies its effects when it finishes.
  std::string step;
  // Which plan of its task it comes from: 1, then 2, 3, ... for the plans made again after a
  // failure (docs/world.md); each plan's placeholder robots are its own.
  int plan = 1;
};

// An ordering between two actions' start or end points that a finish-start edge cannot express,
// from a temporal plan (docs/temporal.md): `to`'s point (its end if to_end, else its start) comes
// after `from`'s point. Required concurrency gives them: an action that must run while another
// one runs (the other's start before its start, its end before the other's end).
struct TimedOrdering {
  int from = 0;
  bool from_end = false;
  int to = 0;
  bool to_end = false;
};

// Actions of one task with ordering edges (pred, succ): succ may start only when pred is done.
// Boost.Graph holds the graph; validate() rejects cycles.
struct ActionGraph {
  std::vector<Action> actions;
  std::vector<std::pair<int, int>> edges;  // indices into actions
  // Temporal plans only: the orderings the edges do not cover (empty for classical plans),
  // enforced by the dispatcher (sim/simulator.h; docs/temporal.md, "Required concurrency").
  std::vector<TimedOrdering> timed_orderings;

  // Throws std::invalid_argument naming the cycle's actions, or a bad edge index.
  void validate() const;
  // A topological order of the action indices (Boost.Graph topological_sort).
  std::vector<int> topological_order() const;
  std::vector<std::vector<int>> predecessors() const;  // per action
};

enum class Priority : int { kNormal = 1, kEmergency = 2 };

// An ordering across tasks (the world's cross-task dependencies, docs/world.md): action
// `action` of this task starts only when `before_action` of the earlier task `before_task` is
// done - it needs a fact that step adds, or would destroy one that step still needs.
struct TaskDependency {
  std::string before_task;
  std::string before_action;
  // Index into this task's graph, or kTaskCompletion: the task is done only once that step is
  // done (its goal counts on what the step adds - also a task whose plan is empty).
  int action = 0;
  static constexpr int kTaskCompletion = -1;
};

struct Task {
  std::string id;
  double release = 0;            // minutes
  double deadline = kNoDeadline;  // minutes, absolute
  Priority priority = Priority::kNormal;
  double price_base = 10;  // price_base_j of eq. 9, shared by the task's actions
  std::string description;
  ActionGraph graph;
  std::vector<TaskDependency> after;  // orderings on actions of earlier tasks

  bool is_emergency() const { return priority == Priority::kEmergency; }
};

}  // namespace fleetplan::dispatcher
