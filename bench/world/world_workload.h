// Random multi-task world scenarios (docs/world.md): deliveries in the hospital domain
// (domains/hospital) whose tasks share items, overlap in time and depend on one another's
// effects - an item carried to a ward by one task is fetched from there by a later one. Wards
// may lack an arm, so that some loads cannot be done, and a task delivering two items has one
// arm placeholder load both (no fixed arm can where they lie apart): such tasks are reported
// with the reason, and the goal tasks after them are planned again from the world as it really
// is. With an arm everywhere and one item per task, every step can be done. With a failure
// probability, executions fail at random (drawn with the scenario's seed) and the goal tasks
// are planned again from the world.
//
// The scenario is PDDL-planning YAML (docs/scenarios.md, `pddl`) that names its domain relative
// to `scenario_dir` (the folder it is read as if it were in): the bench and the tests read it
// with read_planning_scenario(text, scenario_dir + "/random-world.yaml").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fleetplan::dispatcher {
struct PlanningScenario;
struct Scenario;
}

namespace fleetplan::bench {

struct WorldWorkloadOptions {
  int places_min = 3, places_max = 6;  // wards besides the pharmacy
  int items_min = 2, items_max = 4;
  int carts_min = 2, carts_max = 4;
  int tasks_min = 4, tasks_max = 10;
  double arm_probability = 0.85;  // that a place has an arm (the pharmacy always has one)
  double two_item_goals = 0.25;   // share of tasks that deliver two items
  double release_span = 30;       // releases drawn in [0, this) minutes
  double side = 20;               // the map is side x side
  double failure_probability = 0;  // of every execution (pick and move): it fails at its end
};

// `domain_path`: the hospital domain relative to the scenario's folder.
std::string make_world_scenario(std::uint64_t seed, const std::string& domain_path,
                                const WorldWorkloadOptions& options = {});

// One scenario planned from its world (ReleasePlanner) and run under every policy, each run
// checked: the invariants and the execution check.
struct WorldRun {
  std::string policy;
  int tasks = 0;
  int done = 0;
  int reported = 0;    // not done, with a reason (a task or one of its actions)
  int unexplained = 0;  // neither: a bug
  int steps = 0;       // replayed by the execution check
  int goals = 0;
  int dependencies = 0;  // orderings on earlier tasks' steps (Task::after)
  int failures = 0;      // action failures
  int replans = 0;       // tasks planned again after them
  int recovered = 0;     // tasks done although an action of theirs failed
  std::vector<std::string> violations;  // invariants and execution check
  double seconds = 0;  // wall time of the run (waiting for plans included)
};
struct WorldOutcome {
  std::vector<WorldRun> runs;
  int replanned = 0;          // goal tasks planned again at their release (all runs)
  double planning_seconds = 0;  // the plans ahead, summed over the goal tasks
  std::vector<double> task_planning_seconds;  // per task planned ahead
  std::vector<double> release_seconds;  // ReleasePlanner::release_seconds(), every run
  std::vector<double> replan_seconds;   // ReleasePlanner::replan_seconds(), every run
  std::vector<double> failure_replan_seconds;  // ReleasePlanner::failure_replan_seconds()
};
WorldOutcome run_world_scenario(const std::string& text, const std::string& file_name,
                                int threads = 1);
// The same for a scenario read already (a bundled one, its seed and failures set by the caller).
WorldOutcome run_world_scenario(const dispatcher::PlanningScenario& input, int threads = 1);
// Every capability of the scenario's fleet fails with probability `p` (Scenario::failure_probability).
void fail_every_capability(dispatcher::Scenario& scenario, double p);

}  // namespace fleetplan::bench
