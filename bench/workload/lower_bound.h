// A lower bound of each task's completion time (release -> completion), whatever the policy.
//
// The bound is the task alone with every capable robot free and standing at its best place at
// the release: the longest path through the action graph where an action costs its duration,
// and an action b of a binding group that must come after an action a of the same group (b is
// reachable from a by ordering edges) starts no earlier than a's end plus the travel from a's
// place to b's at the fastest speed among the robots able to do the whole group - 0 if one of
// them is a fixed robot (it does both within its reach without moving).
//
// Why it is sound (no policy, not even a clairvoyant one, finishes a task sooner):
// - the simulator offers a task's actions at its release, so nothing starts earlier;
// - an action executes for exactly its duration (a preempted one resumes with what is left, so
//   its execution still adds up to the duration), and starts only when all its predecessors
//   have finished - so every path through the graph is a chain of durations end to end;
// - the actions of a binding group go to one robot, which must be at a's place when a ends and
//   at b's place when b starts; it cannot cover the distance (the shortest path on a road map,
//   the straight line otherwise) faster than the fastest robot able to do the group;
// - everything else the bound leaves out - the trip to the first action, other tasks taking the
//   robots, the order of a group's unordered actions, timed orderings and present robots of
//   temporal plans - can only delay the task.
// A task no robot can do gets +infinity.
#pragma once

#include <vector>

#include "dispatcher/model/scenario.h"

namespace fleetplan::dispatcher::bench {

// The task's actions by binding unit: each binding group's members (in index order), and each
// action without a group alone. Units are ordered by their first member.
std::vector<std::vector<int>> binding_units(const ActionGraph& graph);

// Whether `robot` could ever do all of `actions` (indices into task.graph.actions) itself:
// every capability, each place within reach of a fixed robot (Euclidean, as the simulator
// measures reach), and connected to its start on a road map.
bool can_do_all(const Scenario& scenario, const Robot& robot, const Task& task,
                const std::vector<int>& actions);

// Minutes from the release to the earliest possible completion of the task (see above).
double completion_lower_bound(const Scenario& scenario, const Task& task);
// Per task, in scenario.tasks order.
std::vector<double> completion_lower_bounds(const Scenario& scenario);

}  // namespace fleetplan::dispatcher::bench
