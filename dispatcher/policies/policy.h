// Allocation policies: who gets which action in one allocation round.
//
// The simulator (sim/) decides WHEN a round runs (every task release and action completion,
// METHOD.md) and WHAT is on offer (released actions nobody holds; a binding group is offered
// as its first action, see sim/simulator.h). It hands the policy a RoundProblem: the offered
// actions, the robots that may take part, and the two matrices eq. 9 needs (suitability c_ij
// and distance d_ij). The policy answers with an assignment. Policies are stateless between
// rounds; a new policy is one file plus one line in make_policy().
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "dispatcher/model/robot.h"

namespace fleetplan::dispatcher {

struct OfferedAction {
  int id = -1;  // the simulator's action id (opaque to policies)
  bool emergency = false;
  double price_base = 0;  // price_base_j of eq. 9
  double priority = 1;    // Priority_j of eq. 9: 1 normal, 2 emergency
};

struct Candidate {
  int robot = -1;  // index into Scenario::robots
  Availability availability = Availability::kAvailable;
  bool holds_any = false;  // holds at least one action (greedy: the robot is locked)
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
  // robots x actions: d_ij from the robot's current position to the action's location.
  Eigen::MatrixXd distance;
  double epsilon = 0;  // eq. 12's epsilon, already resolved (> 0)
};

struct RoundAssignment {
  std::vector<int> robot_of_action;  // per offered action: index into RoundProblem::robots or -1
  int bidders = 0;                   // robots that were allowed to bid on something
  int iterations = 0;                // bids (auction) or augmentations (optimal-round)
  double total_value = 0;            // sum of v_ij over the assignments made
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
};

// Values of eq. 9, v_ij = c_ij * price_base_j * Priority_j - d_ij, under the bidder rules:
// Available robots bid on everything, InNormal only on emergency actions, InEmergency on
// nothing, and nobody on an action it cannot do (c_ij = 0). Not allowed: -infinity.
Eigen::MatrixXd bid_values(const RoundProblem& problem);

// Sum of v_ij over an assignment (for RoundAssignment::total_value).
double assignment_value(const Eigen::MatrixXd& values, const std::vector<int>& robot_of_action);

std::unique_ptr<Policy> make_auction_policy();
std::unique_ptr<Policy> make_greedy_policy();
std::unique_ptr<Policy> make_optimal_round_policy();

// Throws std::invalid_argument naming the known policies for an unknown name.
std::unique_ptr<Policy> make_policy(const std::string& name);
std::vector<std::string> policy_names();  // {"auction", "greedy", "optimal-round"}

}  // namespace fleetplan::dispatcher
