// Plan at release (docs/end-to-end.md, "Time"): every PDDL task of a scenario is submitted to a
// TaskPlanPool ahead, in release order (the pool's threads bound how far planning runs ahead of
// the simulation), and the simulator's task source waits, at a task's release, for that task's
// future only - so later tasks are planned while the simulation runs the earlier ones.
//
// One ReleasePlanner plans each task once; its source() may drive several runs (one per policy)
// that share the futures. A task that could not be planned is handed to the simulator as
// "not planned" with its reason; the simulator reports it and the rest carries on.
//
// Planning latency (pddl.planning_latency): none - the actions are offered at the release, as if
// planned instantly; <minutes> - a fixed latency; measured - the instance's measured wall time,
// `scale` simulated seconds per wall second (1: real time), so slow planning shows in the
// response and completion times.
#pragma once

#include <future>
#include <map>
#include <string>
#include <vector>

#include "dispatcher/decompose/task_plan_pool.h"
#include "dispatcher/model/scenario.h"
#include "dispatcher/sim/simulator.h"

namespace fleetplan::dispatcher {

struct PlanningLatency {
  enum class Kind { kNone, kFixed, kMeasured };
  Kind kind = Kind::kNone;
  double minutes = 0;  // kFixed
  double scale = 1;    // kMeasured: simulated seconds per wall second of planning
  // Simulated minutes from the task's release until its actions are offered.
  double delay(const PlannedTask& task) const;
  std::string describe() const;  // "none", "2 min", "measured x1"
};

class ReleasePlanner {
 public:
  struct Options {
    int threads = 0;  // 0: one per core
    PlanningLatency latency;
  };

  // `requests` name tasks of `scenario` by id, in release order (PlanningScenario::requests).
  // Throws std::invalid_argument when a request names no task of the scenario.
  ReleasePlanner(const Scenario& scenario, std::vector<TaskPlanRequest> requests,
                 DecomposeMapping mapping, const Options& options);

  // For SimulationOptions::task_source: gives each requested task's planned graph (or its
  // failure) at its release, waiting for its future only; other tasks keep their graphs. The
  // source refers to this planner, which must outlive the runs; one run at a time (the
  // simulations of `run` are sequential), while the pool plans in the background.
  TaskSource source();

  // Waits for every task; in request order.
  std::vector<PlannedTask> results() const;
  // The scenario with each planned task's graph (a task not planned keeps an empty graph), for
  // the reports and the invariant check of runs made with source().
  Scenario planned_scenario(const Scenario& base) const;
  int threads() const { return pool_.threads(); }
  double waited_seconds() const { return waited_seconds_; }  // runs blocked on plans, in total
  const PlanningLatency& latency() const { return latency_; }

 private:
  std::vector<TaskPlanRequest> requests_;
  std::map<std::string, int> request_of_;  // task id -> index in requests_
  std::vector<std::shared_future<PlannedTask>> futures_;
  PlanningLatency latency_;
  double waited_seconds_ = 0;
  TaskPlanPool pool_;  // last: destroyed (joined) first
};

}  // namespace fleetplan::dispatcher
