// Discrete-event simulation of a scenario under an allocation policy (docs/method.md).
//
// Time is in simulated minutes. Events: task releases, departures, arrivals, starts,
// completions, preemptions, resumptions. An allocation round runs after every batch of
// simultaneous events that contains a task release or an action completion (paper fig. 1),
// over every released action nobody holds; actions left over wait for the next round. Under a
// policy that plans ahead (the default `auction`: a busy robot may win an action for when it
// is free, which keeps it on offer) an arrival triggers a round too, since the robot may now
// wait there, free for that action.
//
// Rules the simulator fixes (documented in docs/ by the lead; summarised here):
// - Binding groups: a group is offered as its first action in topological order; only robots
//   able to do every action of the group may take it, and the winner holds the whole group.
// - A robot's agenda is the list of actions it holds. An action won in a round goes to the
//   front (the robot serves it, then comes back to what it held). The robot works on: the first
//   ready emergency action, else the first ready action, else the first emergency action, else
//   the first action (for these two it goes there and waits). "Ready" = all predecessors
//   finished, and the `from` point of every timed ordering on its start reached (temporal
//   plans; ActionGraph::timed_orderings). An action with one on its end (end -> end) is held by
//   its robot, executing, past its duration until that point (docs/temporal.md).
// - Separation (temporal plans, sim/separation.h): two actions that must overlap (required
//   concurrency) never go to one robot: a robot that holds one of them, or is bound to it by its
//   binding group, is given c = 0 for the other while the first is unfinished - so every policy
//   keeps the rule - and also when it is the only robot left that could do the other. If a
//   single robot could do either, both are reported at release with a reason naming the
//   orderings. A fault gives an action back to the auction and lifts the block with it.
// - Present robots (Action::present): the robot that did the present abstract robot's step
//   before the action is reserved once that step is done - it takes part in no round, does only
//   what must start before the action ends, and waits at the action's location (waiting time; a
//   wait bar of that action) until the action ends; the action starts only when it stands there.
//   The action and that step are separated (two robots).
// - A waiting robot takes part in rounds (it is Available) but only for ready actions: it may
//   serve another action and come back (docs/method.md); taking one that must wait as well would
//   only park it elsewhere while holding work that others could do.
// - An executing robot switches only for a ready emergency action (preemption): its normal
//   action is paused with its remaining duration and resumed later at its location. An
//   emergency action that must still wait for a predecessor is served after the current one.
// - A travelling robot that gets a new target turns at once on the Euclidean plane; on a road
//   map it first reaches the end of its current trip (distances for bidding include the rest
//   of that trip).
// - A fixed robot (speed 0) never moves; it does actions within `reach` of its position.
// - If nothing is pending but released actions are still free, one more round runs (so that a
//   quiet fleet still picks them up); the run ends when that round assigns nothing.
// - Plan at release (options.task_source): a task's graph comes from the source when the task
//   is released; its actions are offered then, or `delay` minutes later (planning latency). A
//   task the source could not plan is released without actions and reported ("not planned").
// - Orderings across tasks (Task::after): an action waits for a step of an earlier task like
//   for a predecessor; a task's completion may wait for one (TaskDependency::kTaskCompletion).
// - Action failures (replans.cc, docs/world.md): a scenario `action_failed` event, or a draw of
//   Scenario::failure_probability, fails an executing action - its effects do not happen; with
//   options.replan its task is planned again (its actions not started replaced, the tasks that
//   counted on them too), else the action is offered again.
// Deterministic: ties go to the lower index; failure draws use the scenario's seed.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dispatcher/model/scenario.h"
#include "dispatcher/model/task_plan.h"
#include "dispatcher/policies/timed_values.h"
#include "dispatcher/sim/result.h"

namespace fleetplan::dispatcher {

// What a task source sees of the run when it is asked for a task (plan from the world as it is,
// docs/world.md): steps as (task index, action index).
struct RunProgress {
  std::vector<std::pair<int, int>> done;  // finished, in the order they finished
  // Released and neither done nor impossible: each task's in topological order, the tasks in
  // the order they were released.
  std::vector<std::pair<int, int>> in_flight;
};
// Called once per run for each task, at its release, in release order, with the simulated time
// and the run's progress (and at the end of the run for a task the run never released, so that
// its actions are reported); it may block, e.g. until the task is planned. It gives the task's
// plan (model/task_plan.h): its graph, replacing the scenario's (empty) one, its orderings on
// earlier tasks' actions (`after`) and its planning latency (`delay`); or, not ok, why it
// could not be planned (reason()): the task gets no actions. nullopt: the task keeps the
// scenario's graph.
using TaskSource = std::function<std::optional<PlannedTask>(int index, const Task& task,
                                                            double now,
                                                            const RunProgress& progress)>;

// Planning again after a failure (docs/world.md): called when an action of task `index` fails,
// or when a step its plan counted on was planned away, with the run's progress (the task's
// steps not started left out: they are to be replaced). nullopt: the task is not planned again
// (the failed action is offered again, to be started afresh); not ok: the task can no longer
// be achieved (reason()). The graph's action names must not repeat the task's earlier
// ones; `after` indexes the new graph.
using TaskReplanner = std::function<std::optional<PlannedTask>(
    int index, const Task& task, double now, const RunProgress& progress)>;

struct SimulationOptions {
  std::string policy = "auction";  // see policy_names()
  TimedValueOptions auction;       // the parts and weights of `auction`'s values
  bool log_rounds = false;         // spdlog::debug a line per allocation round
  TaskSource task_source;          // empty: every task has its graph from the start
  TaskReplanner replan;            // empty: a failed action is offered again
};

// Runs the scenario under the policy; deterministic for a scenario (and its seed).
// Throws std::invalid_argument for an unknown policy name.
SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options);

// The metrics of result.h from a run's segments and outcomes (simulate() fills them already).
Metrics compute_metrics(const Scenario& scenario, const SimulationResult& result);
// One bar's time into its robot's figures (a kAborted bar is busy time and lost work; a kDown
// bar is not counted here: it is clipped at the makespan, known only at the end).
void add_bar(const Segment& segment, RobotMetrics& robot, double& lost_work);

// Invariant violations (empty = none): no action held by two robots, no robot doing two
// actions at once, dependencies respected, binding groups on one robot, every action of every
// released task done or reported with a reason, a done action executed for exactly its
// duration, events in time order; temporal plans: timed orderings kept, separated actions never
// held by one robot at once, a present robot waiting at its action while the action runs.
// `listed_durations` false: a live session's, whose actions take as long as the robots say.
std::vector<std::string> check_invariants(const Scenario& scenario, const SimulationResult& result,
                                          bool listed_durations = true);

}  // namespace fleetplan::dispatcher
