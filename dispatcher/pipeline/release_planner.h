// Plan at release (docs/end-to-end.md, "Time"): every PDDL task of a scenario is submitted to a
// TaskPlanPool ahead, in release order (the pool's threads bound how far planning runs ahead of
// the simulation), and the simulator's task source waits, at a task's release, for that task's
// future only - so later tasks are planned while the simulation runs the earlier ones.
//
// One ReleasePlanner plans each task once; its source() may drive several runs (one per policy)
// that share the futures. A task that could not be planned is handed to the simulator as
// "not planned" with its reason; the simulator reports it and the rest carries on.
//
// The world (Options::world, docs/world.md): tasks given as goals are planned from the world as
// it is at their release, projected with the remaining effects of the tasks in flight. Ahead of
// the simulation that world is predicted - the initial one with every earlier goal task's plan
// applied, in release order, which is what the projection is when every step is done - so the
// pool plans the goal tasks one after another, in a chain, while the simulation runs. At the
// release the source works out the real projection from the run's progress (the steps done, in
// the order they finished, then those in flight): when it differs from the prediction (a task
// could not be planned or done) the task is planned again, there and then, from it. The new
// plan's steps then get orderings on the steps in flight they depend on (Task::after: they need
// a fact such a step adds, or would destroy one it needs).
//
// Planning latency (pddl.planning_latency): none - the actions are offered at the release, as if
// planned instantly; <minutes> - a fixed latency; measured - the instance's measured wall time,
// `scale` simulated seconds per wall second (1: real time), so slow planning shows in the
// response and completion times.
#pragma once

#include <future>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dispatcher/decompose/task_plan_pool.h"
#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/model/task_plan.h"
#include "dispatcher/model/scenario.h"
#include "dispatcher/sim/simulator.h"
#include "dispatcher/world/execution_check.h"
#include "dispatcher/world/world.h"

namespace fleetplan::dispatcher {

// The world a planning scenario's goal tasks share (docs/world.md): its domain, objects, init
// and placeholders.
WorldDescription world_of(const PlanningScenario& scenario);

class ReleasePlanner {
 public:
  struct Options {
    int threads = 0;  // 0: one per core
    PlanningLatency latency;
    WorldDescription world;  // no domain_file: goals are planned from the initial world
    // Keep the world also without goal requests (live mode: goal tasks may come later).
    bool keep_world = false;
  };

  // `requests` name tasks of `scenario` by id, in release order (PlanningScenario::requests).
  // Throws std::invalid_argument when a request names no task of the scenario, and
  // planner::InputError when the world does not parse or check.
  ReleasePlanner(const Scenario& scenario, std::vector<TaskPlanRequest> requests,
                 DecomposeMapping mapping, const Options& options);
  ~ReleasePlanner();

  // For SimulationOptions::task_source: gives each requested task's planned graph (or its
  // failure) at its release, waiting for its future only; other tasks keep their graphs. The
  // source refers to this planner, which must outlive the runs; one run at a time (the
  // simulations of `run` are sequential), while the pool plans in the background. Each call
  // is one run (numbered from 0, for planned_scenario and world_tasks).
  TaskSource source();
  // For SimulationOptions::replan, in the run of the last source(): a goal task whose action
  // failed is planned again from the run's world (its graph grows by the new plan's actions,
  // named "<name>@<plan>"); other tasks are not (nullopt: the failed action is offered again).
  TaskReplanner replanner();

  // Waits for every task; in request order. A goal task planned again at its release in some
  // run keeps its plan ahead here (the run's own is in planned_scenario(base, run)).
  std::vector<PlannedTask> results() const;
  // The scenario as run `run` dispatched it: each planned task's graph (a task not planned
  // keeps an empty graph) and its orderings on earlier tasks, for the reports, the invariant
  // check and the execution check.
  Scenario planned_scenario(const Scenario& base, int run = 0) const;
  // For check_execution(): per task of `base`, its world and goal (goal tasks share the world;
  // a problem-file task has its own; other tasks none). Empty without a world.
  std::vector<WorldTask> world_tasks(const Scenario& base);
  // A world to check runs in: goal tasks share one, problem-file tasks have their own
  // (classical domains; docs/world.md).
  bool has_world() const { return classical_; }
  int replanned() const { return replanned_; }  // goal tasks planned again at their release
  // Wall seconds at each goal task's release, from the plan ahead in hand to the graph with its
  // orderings across tasks: when the prediction held (the projection compared, orderings
  // found), and when the task was planned again (projection, plan instance, orderings).
  const std::vector<double>& release_seconds() const { return release_seconds_; }
  const std::vector<double>& replan_seconds() const { return replan_seconds_; }
  // The same for each plan made again after a failure (replanner()): the failed step to the new
  // action graph.
  const std::vector<double>& failure_replan_seconds() const { return failure_replan_seconds_; }
  int threads() const { return pool_.threads(); }

  // Live mode (live/protocol.h) - the last source()'s run:
  // A task released in the session, planned at its release: a goal from the world as it is
  // then (the run's projection), a problem file at once in its own. Returns its request's
  // index. Throws std::invalid_argument when the task has a request already.
  int add_request(TaskPlanRequest request);
  bool has_shared_world() const { return world_ != nullptr; }
  World* shared_world() { return world_.get(); }  // the goal tasks' (null without one)
  // "(at tray ward-a)" in the world (World::parse_fact); throws WorldError, also without one.
  planner::GroundAtom parse_fact(const std::string& fact) const;
  // Sensing: facts observed true (`set`) or false (`clear`) in the run's world now, after the
  // steps done so far; later plans start from them.
  void observe(const RunProgress& progress, const std::vector<planner::GroundAtom>& set,
               const std::vector<planner::GroundAtom>& clear);
  // The run's world now (steps done, observations): World::facts(). Throws WorldError without
  // a world.
  std::vector<std::string> facts(const RunProgress& progress);
  double waited_seconds() const { return waited_seconds_; }  // runs blocked on plans, in total
  const PlanningLatency& latency() const { return latency_; }

 private:
  // A goal task planned ahead: its plan and the predicted world it was planned from.
  struct Ahead {
    PlannedTask planned;
    std::vector<std::string> world;  // World::facts() of the prediction before it
    WorldState after;                // the prediction with its plan applied
  };
  // What one run was given for a task.
  struct Given {
    ActionGraph graph;  // every plan's actions, in the order the simulator indexed them
    std::vector<TaskDependency> after;
    int plans = 1;
    std::string task_id;
    bool in_world = false;  // a goal task of the shared world (else its own, or none)
  };
  // A run's world: the initial one with the steps done so far (the first `applied` of
  // RunProgress::done) and the observations, kept up as the run goes.
  struct RunWorld {
    WorldState state;
    std::size_t applied = 0;
  };
  PlannedTask replan(int index, const Task& task, const RunProgress& progress, int run);
  PlannedTask release(int index, const Task& task, const RunProgress& progress, int run);
  const PlannedTask& plan_of(int request) const;
  // A goal request as a problem over `world`'s objects from the facts `init`.
  static TaskPlanRequest goal_request(TaskPlanRequest request, const World& world,
                                      const std::string& init);
  void apply_step(WorldState& state, const std::pair<int, int>& step, int run);
  // The run's world with the steps done so far (RunWorld, caught up).
  WorldState& current(const RunProgress& progress, int run);
  // The world of the run when task `index` is released: current(), then the steps in flight.
  WorldState projection(const RunProgress& progress, int run);
  // A goal request's goal, parsed in world_ once (goals_). Throws planner::InputError when it
  // does not parse.
  const planner::Formula& goal_of(int request);
  std::vector<TaskDependency> dependencies(const std::string& task_id, int index,
                                           const ActionGraph& graph,
                                           const RunProgress& progress, int run);

  std::vector<TaskPlanRequest> requests_;
  std::map<std::string, int> request_of_;  // task id -> index in requests_
  std::vector<std::shared_future<PlannedTask>> futures_;  // problem-file tasks (and all, without a world)
  std::vector<std::shared_future<Ahead>> ahead_;           // goal tasks, with a world
  PlanningLatency latency_;
  double waited_seconds_ = 0;
  std::shared_ptr<const planner::pddl::ast::Domain> domain_;  // parsed once
  std::unique_ptr<World> world_;            // the simulation's thread
  std::unique_ptr<World> chain_world_;      // the chain's (one job at a time)
  std::vector<std::unique_ptr<World>> own_worlds_;  // problem-file tasks', for world_tasks()
  std::vector<char> in_world_;  // per request: a goal task of the shared world
  std::vector<std::map<int, Given>> runs_;  // per run: task index -> what it was given
  std::vector<RunWorld> run_worlds_;        // per run
  std::map<int, planner::Formula> goals_;   // per goal request, parsed in world_ once
  int replanned_ = 0;
  std::vector<double> release_seconds_, replan_seconds_, failure_replan_seconds_;
  bool classical_ = false;  // the domain has no durative actions: tasks have worlds
  TaskPlanPool pool_;  // last: destroyed (joined) first
};

}  // namespace fleetplan::dispatcher
