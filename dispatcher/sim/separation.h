// What the orderings of a temporal plan's action graph demand of the allocation (internal to
// sim/; docs/temporal.md, "Required concurrency" and "A second robot").
//
// A robot executes one action at a time, and an action held past its duration (an end -> end
// ordering) keeps its robot. So two actions that must overlap - each one's start comes, through
// a chain of edges and timed orderings, no later than the other's end (required concurrency:
// start -> start one way, end -> end the other) - can never run on one robot: the robot would
// wait for ever. They are *separated*: the dual of a binding group, they must go to two robots.
// An action that needs another abstract robot present (Action::present) is separated from that
// robot's step before it (its *companion* step): the robot that did it stays with the action.
#pragma once

#include <string>
#include <vector>

#include "dispatcher/model/task.h"

namespace fleetplan::dispatcher {

// The order of the actions' start and end points: edges (end -> start), timed orderings and each
// action's own start -> end, closed transitively. The graph is one task's: small.
class PointOrder {
 public:
  explicit PointOrder(const ActionGraph& graph);
  // Whether a's point (its end if a_end) comes no later than b's point in every schedule that
  // keeps the graph, through a chain of at least one ordering between different actions.
  bool before(int a, bool a_end, int b, bool b_end) const;

 private:
  int n_ = 0;
  std::vector<std::vector<char>> reach_;  // point x -> point y; point = 2 * action + is_end
};

struct Separation {
  int first = 0;
  int second = 0;
  std::string why;  // names the orderings, e.g. "timed orderings light start -> mend start, ..."
};

// Whether the graph asks anything of the allocation (timed orderings, or a present robot); a
// classical graph does not, and the functions below have nothing to say about it.
bool has_temporal_demands(const ActionGraph& graph);

// The step of abstract robot `robot` (Action::actor) that must end before `action` starts and
// that no other such step follows; -1 if the plan gives that robot none.
int companion_step(const ActionGraph& graph, const PointOrder& order, int action,
                   const std::string& robot);

// Every pair of actions that must never be on one robot at the same time, each pair once.
std::vector<Separation> separations(const ActionGraph& graph, const PointOrder& order);

}  // namespace fleetplan::dispatcher
