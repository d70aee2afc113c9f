// Offers and rounds, a part of the engine (engine.h) with its own state: the capability index
// (small ids as names first appear; per robot its c of eq. 9 per capability), the binding groups
// on offer (their representatives, in release order), the policy and its epsilon.
//
// At a release, a fault or a join it works out who can ever do a group on offer - the
// representative's ActionState::suitability, c or 0 per robot (capabilities, reach, road map) -
// and, if nobody can, why. At a round it builds the policy's RoundProblem from the run's state
// (run_state.h, read through a View): the groups on offer, the robots that take part (and, for a
// policy that plans ahead, the busy robots' prospective rows), c and d of eq. 9 or the times of
// the estimates (estimates.h); it asks the policy and returns the answer. What it finds the
// engine acts on: it makes the assignments, queues the round asked for later, and propagates
// what nobody can do.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dispatcher/policies/policy.h"
#include "dispatcher/sim/estimates.h"
#include "dispatcher/sim/renumbering.h"
#include "dispatcher/sim/run_state.h"
#include "dispatcher/sim/temporal_demands.h"

namespace fleetplan::dispatcher::sim_detail {

class Offers {
 public:
  // What it reads of the run (owned by the engine, which outlives it). It writes only the
  // suitability of the groups' representatives.
  struct View {
    const Scenario& scenario;
    const double& now;
    std::vector<ActionState>& actions;
    const std::vector<RobotRun>& robots;
    const TemporalDemands& temporal;
    Estimates& estimates;  // the times of a round, for a policy that values time
    std::function<Location(int robot)> current_location;
    std::function<bool(int action)> ready;     // its predecessors and companions are there
    std::function<bool(int robot)> may_serve;  // in service, or out with a return to come
  };
  // (action, why it can never be done), for the engine to propagate.
  using Impossible = std::vector<std::pair<int, std::string>>;

  Offers(View view, std::unique_ptr<Policy> policy, double epsilon);
  const Policy& policy() const { return *policy_; }

  // The capability index. A new capability gives every robot a 0 for it.
  int capability_id(const std::string& name);
  const std::string& capability_name(int id) const { return capability_names_[id]; }
  // Robot r (at the start, joining or joining again): its c per capability.
  void index_robot(int robot);

  // Who can ever do the group `rep` stands for (its suitability); returns why nobody can
  // (empty: somebody can).
  std::string compute(int rep);
  bool can_ever_do(int robot, int rep) const;
  // A robot joined: whether it can do each group on offer.
  void robot_joined(int robot);
  // Every group on offer checked again (a robot went out of service): the members of those
  // nobody can do any more, with the reason.
  Impossible recheck();
  // The group is off offer (assigned, or impossible): its suitability is freed - a vector per
  // robot, 8 KB an action in a fleet of 1000, that `= {}` would keep.
  void taken(int rep) { std::vector<double>().swap(view_.actions[rep].suitability); }
  // A group of a plan made again, offered to the robot that played its role only.
  void restrict_to(int rep, int robot);

  // The groups on offer. Those no longer open (assigned, impossible, replaced) leave at the
  // next round.
  void open(int rep) { open_reps_.push_back(rep); }
  void open(const std::vector<int>& reps);
  void open_once(int rep);  // unless it is on offer already
  bool any_open() const { return !open_reps_.empty(); }
  const std::vector<int>& open_reps() const { return open_reps_; }
  // Compaction (compaction.cc): the groups on offer under their new numbers.
  void renumber(const Renumbering& numbers) { numbers.actions_in(open_reps_); }
  // The snapshot of a live run (engine_snapshot.cc).
  template <class Archive>
  void serialize(Archive& archive, unsigned version);

  // A round: the policy's answer to the problem built from the run's state now. `may_defer`:
  // the policy may keep an action on offer for later (RoundProblem::may_defer).
  struct Round {
    bool held = false;  // false: nothing on offer, or nobody to take part
    RoundProblem problem;
    RoundAssignment answer;
  };
  Round run(bool may_defer);

 private:
  // d_ij of a round: from where the robot is (a fixed robot from its place; mid-trip on a road
  // map, the rest of the trip plus the way on from its end). The origin once per robot.
  struct BidOrigin {
    Location from;
    double trip_rest = 0;  // map units
    bool fixed = false;
  };
  BidOrigin bid_origin(int robot) const;
  double bid_distance(const BidOrigin& origin, int action) const;
  void add_candidates(RoundProblem& problem, std::vector<char>& waiting) const;
  void fill_values(RoundProblem& problem, const std::vector<char>& waiting) const;

  View view_;
  std::unique_ptr<Policy> policy_;
  double epsilon_ = 0;
  std::vector<std::string> capability_names_;
  std::map<std::string, int> capability_ids_;
  std::vector<std::vector<double>> robot_capabilities_;  // per robot, per capability id: c, 0
  std::vector<int> open_reps_;  // offered group representatives, in release order
};

}  // namespace fleetplan::dispatcher::sim_detail
