// The values of the default `auction` policy: what assigning an action to a robot now saves,
// in minutes of task completion (docs/allocation.md has the reasoning and the measurements).
//
// Every task j has a cost of finishing at time C:
//   f_j(C) = w_j * ((C - now) + lateness_weight * max(0, C - deadline_j))
//            + w_j * miss_penalty * [C > deadline_j]
//   w_j    = (emergency ? emergency_weight : 1) * (1 + age_j / aging_minutes)
// where age_j is the time since the task's release. A robot i that takes action j now starts it
// at S_ij = max(arrival_ij, ready_j), finishes its binding group at S_ij + span_ij and, if the
// rest of the task runs without delay, the task at C_ij = S_ij + span_ij + tail_j. The value of
// the pair is what that completion saves against putting the action off until the round's
// horizon T (later than every completion on offer, of the pairs kept; see below):
//   v_ij = f_j(T) - f_j(C_ij) - wait_weight * max(0, ready_j - arrival_ij) - displaced_ij
// displaced_ij = g(C_h + delay_ij) - g(C_h) is the same cost for the task of the held work a
// win puts off (a waiting robot's next action, an action an emergency preempts). T is chosen so
// that every allowed pair kept (each action keeps its best candidates_per_action, below; the
// others are worth nothing) is worth more than 0: an action some robot can do is always worth
// taking, whatever the map's units, the distances or price_base (never starves: of two actions
// competing for one robot, the older one's weight keeps growing, so it wins in the end).
//
// Two kinds of extra rows let the auction put an action off on purpose:
// - prospective robots (Candidate::prospective): a busy robot's next free moment. If it wins,
//   the action stays on offer - it is expected to be done sooner by that robot once free than by
//   anyone free now;
// - a deferral row per action that is not ready: the option of deciding again at the moment a
//   robot free now would have to leave to arrive when the action is ready (wake_j = ready_j -
//   travel_ij, if that is more than wake_minutes away), with nobody waiting meanwhile: C =
//   ready_j + span_ij + tail_j, the earliest such completion over those robots (each with its
//   own travel and span). It is worth what going now would waste in waiting; if it wins, the
//   policy asks for a round at that robot's wake_j (RoundAssignment::wake_at).
// Rows are the candidates first, then the deferral rows (TimedValues::deferred_action).
// Not allowed: -infinity (the bidder rules of the paper: InNormal robots only on emergency
// actions, InEmergency ones on nothing, no pair with suitability 0).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dispatcher/policies/policy.h"

namespace fleetplan::dispatcher {

struct TimedValueOptions {
  // The parts of the value, each of which can be switched off (the ablation in docs/).
  bool plan_ahead = true;     // prospective rows of busy robots win actions for later
  bool defer_unready = true;  // deferral rows for actions that are not ready
  bool waiting_cost = true;   // a robot that would arrive before the action is ready pays
  bool deadlines = true;      // lateness and the miss penalty in f_j
  bool aging = true;          // w_j grows with the task's age
  bool displacement = true;   // the delay a win causes to held work counts
  bool completion = true;     // off: C_ij is the start S_ij (only when the robot can begin)

  double emergency_weight = 8;  // a minute of an emergency task against one of a normal task
  double wait_weight = 0.5;     // a robot-minute spent waiting, in task-minutes
  double lateness_weight = 2;   // extra cost per minute past the deadline
  double miss_penalty = 20;     // minutes of cost for finishing past the deadline at all
  double aging_minutes = 60;    // a task's weight doubles this long after its release
  double wake_minutes = 0.05;   // no deferral for a decision due sooner than this
  // Each action is valued by its best this many candidates only (0: all of them).
  double candidates_per_action = 16;
  // The simulator leaves out of a round the rows this cut would drop for sure
  // (sim/row_selection.h): the same answer at a fraction of the cost in a large fleet. Off:
  // every row is valued (for the test that the answers are the same).
  bool select_rows = true;
  // The auction's epsilon in task-minutes, at most (a scenario's `auction.epsilon` is for eq. 9's
  // price units; a round is solved to within (rows + actions) * epsilon).
  double epsilon_minutes = 0.001;
};

struct TimedValues {
  // (candidates + deferral rows) x actions: the top-left corner of `storage`, which a policy
  // keeps from round to round (a 1000 x 1000 round's matrix costs more to allocate afresh than
  // to fill).
  Eigen::Ref<const Eigen::MatrixXd> values() const { return storage.topLeftCorner(rows, cols); }
  Eigen::MatrixXd storage;
  int rows = 0;
  int cols = 0;
  std::vector<int> deferred_action;  // per deferral row (after the candidates): its action
  std::vector<double> wake;          // per deferral row: when to decide again
  double horizon = 0;                // T
};

TimedValues timed_values(const RoundProblem& problem, const TimedValueOptions& options = {});
// The same into `out`, reusing its storage when it is large enough.
void timed_values(const RoundProblem& problem, const TimedValueOptions& options, TimedValues& out);

// The cost f_j(C) above for one task at the round's time (exposed for tests and reports).
double completion_cost(const TaskTiming& task, double completion, double now,
                       const TimedValueOptions& options);
double task_weight(const TaskTiming& task, double now, const TimedValueOptions& options);

std::unique_ptr<Policy> make_auction_policy(const TimedValueOptions& options);
// The policy solves a round with the plain forward auction (auction_round.h) unless that takes
// more than this many bids per row and action; then with epsilon-scaling (scaled_auction.h).
constexpr long long kPlainAuctionBidsPerEntry = 8;

// The parts of TimedValueOptions by name ("plan_ahead", ..., "completion") and the weights
// ("emergency_weight", ...): sets one from text ("true"/"false"/"on"/"off", or a number).
// Throws std::invalid_argument naming the known keys for an unknown one or a bad value.
void set_timed_value_option(TimedValueOptions& options, const std::string& key,
                            const std::string& value);
// The ablation: the default options with one part switched off, named "-<part>".
std::vector<std::pair<std::string, TimedValueOptions>> timed_value_ablation();

}  // namespace fleetplan::dispatcher
