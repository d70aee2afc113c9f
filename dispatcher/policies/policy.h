// Allocation policies: who gets which action in one allocation round.
//
// The simulator (sim/) decides WHEN a round runs (every task release and action completion,
// docs/method.md) and WHAT is on offer (released actions nobody holds; a binding group is offered
// as its first action, see sim/simulator.h). It hands the policy a RoundProblem: the offered
// actions, the robots that may take part, the two matrices eq. 9 needs (suitability c_ij and
// distance d_ij), and the times a time-aware policy needs (when each robot could be at each
// action, how long the action keeps it, when the action's predecessors are expected to be done,
// what the task's deadline is). The policy answers with an assignment. Policies are stateless
// between rounds; a new policy is one file plus one line in make_policy().
//
// Policies: `auction` (the default, auction.cc: a forward auction on values in minutes of task
// completion, docs/allocation.md), `auction-paper` (the paper's eq. 9 auction), `greedy` (the
// paper's baseline) and `optimal-round` (eq. 9 rounds solved exactly).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "dispatcher/model/robot.h"
#include "dispatcher/model/task.h"

namespace fleetplan::dispatcher {

// What finishing a task later costs: its release, deadline and priority. A policy that values
// time weighs an action by the task it belongs to, and a robot's held work by the task of that.
struct TaskTiming {
  double release = 0;
  double deadline = kNoDeadline;  // absolute minutes; kNoDeadline when none
  bool emergency = false;
};

struct OfferedAction {
  int id = -1;  // the simulator's action id (opaque to policies)
  bool emergency = false;
  double price_base = 0;  // price_base_j of eq. 9
  double priority = 1;    // Priority_j of eq. 9: 1 normal, 2 emergency
  TaskTiming task;
  // Expected time its predecessors are all done (the round's time when it is ready): done ones
  // by their end, running ones by their start plus duration, the rest by their robots' agendas.
  double ready = 0;
  // Minutes of work in its task after its binding group: the longest chain of durations of the
  // actions that depend on the group (travel not counted).
  double tail = 0;
};

struct Candidate {
  int robot = -1;  // index into Scenario::robots
  Availability availability = Availability::kAvailable;
  bool holds_any = false;  // holds at least one action (greedy: the robot is locked)
  // A busy robot's next free moment, for policies that plan ahead (Policy::plans_ahead): it
  // cannot take an action now; winning one only keeps that action on offer for it (the round
  // leaves it unassigned), because it is expected to be the better robot once free. Its
  // arrival times count from the expected end of its agenda, at the last action's location.
  bool prospective = false;
  double free_at = 0;  // when it could leave for a new action (the round's time, if free now)
  // The held work a win would put off (a waiting robot's next action, or the action an
  // emergency preempts): that action's task and its expected completion; see RoundProblem::delay.
  bool displaces = false;
  TaskTiming displaced_task;
  double displaced_completion = 0;
};

struct RoundProblem {
  double time = 0;
  std::vector<OfferedAction> actions;  // in release order
  std::vector<Candidate> robots;
  // robots x actions. c_ij in (0, 1], or 0 when robot i cannot ever do j (capability missing,
  // out of a fixed robot's reach, not connected on the road map) or may not do it now: it holds
  // an action j must never share a robot with (temporal plans, sim/separation.h). A policy
  // keeps those rules by never assigning a pair with c_ij = 0.
  Eigen::MatrixXd suitability;
  // robots x actions: d_ij from the robot's current position to the action's location - filled
  // only for a policy that does not value time (Policy::values_time: it reads `arrival`).
  Eigen::MatrixXd distance;
  double epsilon = 0;  // eq. 12's epsilon, already resolved (> 0)
  // false: nothing may be put off in this round (no event follows it: a quiet fleet's last
  // round), so a policy that plans ahead assigns what it can now.
  bool may_defer = true;
  // robots x actions, minutes (absolute times), where suitability > 0 - filled only for a
  // policy that values time (Policy::values_time), empty otherwise:
  // arrival: when robot i could stand at j's location, ready to start (its free_at, then travel
  //   at its own speed; a fixed robot does not travel);
  // span: from the start of j until i has done j's whole binding group (durations, and travel
  //   between the group's locations at i's speed);
  // delay: minutes by which winning j puts off the held work of Candidate::displaced_task.
  Eigen::MatrixXd arrival;
  Eigen::MatrixXd span;
  Eigen::MatrixXd delay;
  // Empty: every row is to be valued for every action. Else, for a policy that values each
  // action by its best few rows (Policy::candidates_per_action), per action the rows that can be
  // among them, in increasing order: the times are filled for those pairs only, and the others
  // are worth nothing to it (sim/row_selection.h).
  std::vector<std::vector<int>> rows_of_action;
};

struct RoundAssignment {
  std::vector<int> robot_of_action;  // per offered action: index into RoundProblem::robots or -1
  int bidders = 0;                   // robots that were allowed to bid on something
  int iterations = 0;                // bids (auction) or augmentations (optimal-round)
  double total_value = 0;            // sum of v_ij over the assignments made
  // A policy that put actions off until a later moment (the default auction's deferral) asks for
  // a round then: the simulator runs one at this time if nothing else happens before.
  double wake_at = std::numeric_limits<double>::infinity();
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  virtual RoundAssignment allocate(const RoundProblem& problem) = 0;
  // Whether a robot takes part in rounds at all (the simulator builds matrix rows only for
  // these). Default: the paper's bidder rules - Available robots, and InNormal ones when an
  // emergency action is on offer.
  virtual bool considers(const Candidate& robot, bool emergency_offered) const;
  // Whether the simulator adds a prospective row (Candidate::prospective) for every busy robot.
  virtual bool plans_ahead() const { return false; }
  // Whether the policy reads the times of the round (arrival, span, delay, ready, tail, the
  // candidates' free_at and displaced work); the simulator works them out only then.
  virtual bool values_time() const { return false; }
  // > 0: the policy values each action by its best this many rows only, and a row's value, when
  // it has no held work (Candidate::displaces false), falls strictly as its start or its
  // completion come later and as it waits longer. The simulator then values each action for
  // the rows that can be among its best only (RoundProblem::rows_of_action, sim/row_selection.h):
  // the answer is the same, and a round of a large fleet costs a fraction. 0: every row.
  virtual int candidates_per_action() const { return 0; }
};

// Values of eq. 9, v_ij = c_ij * price_base_j * Priority_j - d_ij, under the bidder rules:
// Available robots bid on everything, InNormal only on emergency actions, InEmergency on
// nothing, and nobody on an action it cannot do (c_ij = 0). Not allowed: -infinity.
// In a round after which nothing would happen (may_defer false: a quiet fleet's last round),
// all allowed values are shifted so the lowest is 1 - so that an action nobody values
// positively is still done in the end, by the robot eq. 9 values most.
Eigen::MatrixXd bid_values(const RoundProblem& problem);

// Sum of v_ij over an assignment (for RoundAssignment::total_value).
double assignment_value(const Eigen::Ref<const Eigen::MatrixXd>& values,
                        const std::vector<int>& robot_of_action);

std::unique_ptr<Policy> make_auction_policy();        // auction.cc, the default
std::unique_ptr<Policy> make_paper_auction_policy();  // auction_paper.cc
std::unique_ptr<Policy> make_greedy_policy();
std::unique_ptr<Policy> make_optimal_round_policy();

// Throws std::invalid_argument naming the known policies for an unknown name.
std::unique_ptr<Policy> make_policy(const std::string& name);
// {"auction", "auction-paper", "greedy", "optimal-round"}; the first is the default.
std::vector<std::string> policy_names();

}  // namespace fleetplan::dispatcher
