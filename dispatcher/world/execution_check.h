// The execution check (docs/world.md): the steps a run executed, replayed on the world in the
// order the dispatcher ran them, checked by the lifted validator's semantics.
//
// Events are replayed in the run's order. At a step's start its precondition must hold in the
// world as the finished steps left it, and also once the steps still running beside it have
// had their effects (overlapping steps must be independent: neither may depend on the other
// having finished); its effects are worked out then and applied when it finishes, and two
// overlapping steps must not write one fact in opposite directions. When a task is reported
// done its goal must hold. A violation is a bug (the planner's, the deordering's, the
// dispatcher's) and names the step, the robot, the time and the failed condition.
#pragma once

#include <string>
#include <vector>

#include "dispatcher/model/scenario.h"
#include "dispatcher/sim/result.h"
#include "dispatcher/world/world.h"

namespace fleetplan::dispatcher {

// One task of the scenario as the check sees it (index-aligned with Scenario::tasks).
struct WorldTask {
  World* world = nullptr;  // null: a task outside any world (given as actions)
  planner::Formula goal;   // what must hold when it is reported done
};

struct ExecutionReport {
  int steps = 0;  // steps replayed (started and checked)
  int goals = 0;  // goals checked at their task's completion
  std::vector<std::string> violations;
  bool ok() const { return violations.empty(); }
};

// Facts set or cleared in a world from outside the run's steps - live mode's sensing (`observe`,
// a `failed` report's observed facts) - just before the run's event `before_event`.
struct Observation {
  std::size_t before_event = 0;
  World* world = nullptr;
  std::vector<planner::GroundAtom> set, clear;
};

// `scenario` holds the graphs the run dispatched (Action::step names each step); `observations`
// in the order they came. Throws WorldError when a step does not fit its task's world (a bug:
// the plan came from it).
ExecutionReport check_execution(const Scenario& scenario, const std::vector<WorldTask>& tasks,
                                const SimulationResult& result,
                                const std::vector<Observation>& observations = {});

}  // namespace fleetplan::dispatcher
