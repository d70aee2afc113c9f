// The clairvoyant optimum of mean completion on small instances: the least sum over tasks of
// (completion - release) that any dispatcher could reach knowing every release in advance.
// The allocation policies are judged against it (bench_optimum, README.md beside this file).
//
// Model (the simulator's rules, sim/simulator.h, without its rounds): every task's release is
// known at time 0; a robot starts at Robot::start at time 0 and moves at `speed` along the road
// map's shortest paths or the straight line (Map::distance); a fixed robot (speed 0) never moves
// and does only actions within `reach` of its start (Euclidean, as the simulator measures it);
// a robot needs every capability of an action (suitability > 0; it does not change durations);
// the actions of a binding group go to one robot; a robot does one action at a time, without
// preemption; an action starts once its task is released, its graph predecessors are done and
// its robot stands at its place; waiting is allowed, and so is travelling ahead of a release
// (the dispatcher is clairvoyant) unless OptimumOptions::travel_before_release is false.
// Emergencies, priorities and deadlines play no part.
//
// Method: exact depth-first branch and bound, in-process (no MILP solver). A node is a partial
// schedule: per robot a sequence of actions, each started as early as its sequence, its
// predecessors and its release allow (a semi-active schedule - the objective is regular, so
// some optimal schedule is semi-active). Children append one (action, robot) pair; appends are
// restricted to one canonical order (non-decreasing start, ties broken by end, rank in the task
// graph, robot), so that each semi-active schedule is built once. Children are searched by
// increasing bound. Cuts (optimum.cc argues why none loses the optimum):
// - bound: the finished tasks' cost plus, for the open ones, the larger of (a) the sum of
//   per-task bounds - each task alone, every robot choice for its unbound groups tried, its
//   actions as early as releases, predecessors, the robots' current places and ends and the
//   canonical floor (the last appended start) allow - and (b) per capability and for all work,
//   capacity bounds: the remaining durations plus the least trip into each action's place on
//   one machine as fast as all the robots that have the capability, the durations alone with
//   their release dates (SRPT), and per robot the actions already bound to it in one queue
//   (each machine's k-th completion bounds the k-th task completion), combined element-wise
//   with the sorted per-task bounds;
// - left shift: an append that leaves its robot idle long enough to do another free action
//   first (without delaying this one) is dominated by the schedule that does so;
// - symmetry: of interchangeable robots (same kind, place and end, nothing bound to them) only
//   the first takes new work;
// - memory: a state whose placed actions and bindings equal those of an expanded state that is
//   no later everywhere (robots, open actions, tasks) and cheaper or earlier-starting is cut.
// The first incumbent comes from list scheduling (three greedy rules) improved by an iterated
// local search on (order, robot per group). The time and node limits stop the search: then
// `proven` is false and `lower_bound` is the least bound of what was left.
//
// Sizes: proving 8 tasks of up to 3 actions on up to 4 robots takes a few hundredths of a
// second typically (median), under 2 s for 9 in 10, and up to about 20 s for the hardest seen
// (a single arm picking every task at one station; bench_optimum, README.md).
#pragma once

#include <vector>

#include "dispatcher/model/scenario.h"

namespace fleetplan::dispatcher::bench {

struct OptimumOptions {
  double time_limit_seconds = 10;
  long long node_limit = 200'000'000;
  // The first incumbent from list scheduling and local search; false: from the search alone
  // (the tests use it to exercise the search's pruning).
  bool heuristics = true;
  // Whether a robot may set off towards an action before the action's task is released. true
  // (the default): it may - the action starts at max(release, robot free + trip, predecessors
  // done), the clairvoyant model. false: it sets off at max(robot free, release) from its
  // previous place - the action starts at max(max(release, robot free) + trip, predecessors
  // done) - as an online dispatcher's robots do (the simulator offers an action only once its
  // task is released). A robot then moves only towards its next action, so it can stand
  // anywhere early only by working there; the optimum is never lower than with true.
  bool travel_before_release = true;
};

struct ScheduledAction {
  int task = 0;    // index into Scenario::tasks
  int action = 0;  // index into the task's graph.actions
  int robot = 0;   // index into Scenario::robots
  double start = 0;
  double end = 0;
};

struct OptimumResult {
  bool proven = false;  // search finished: `sum_completion` is optimal
  // Best found: sum over tasks of (completion - release); +infinity if a limit stopped the
  // search before any schedule was found (only possible without the heuristics).
  double sum_completion = 0;
  double mean_completion = 0;             // sum / tasks
  double lower_bound = 0;                 // proven lower bound of the sum (== sum when proven)
  long long nodes = 0;                    // partial schedules generated (and bounded)
  std::vector<ScheduledAction> schedule;  // the best schedule found, by start time
};

// Throws std::invalid_argument for what it does not model (timed orderings, present robots,
// fleet events) or when some action can be done by nobody.
OptimumResult clairvoyant_optimum(const Scenario& scenario, const OptimumOptions& options = {});

}  // namespace fleetplan::dispatcher::bench
