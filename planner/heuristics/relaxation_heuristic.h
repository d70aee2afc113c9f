// h^add, h^max and h^FF: one generalised Dijkstra exploration of the relaxed task.
//
// The exploration computes, for every proposition, the cost of reaching it from the state when a
// relaxed operator costs its own cost plus the sum (h^add) or the maximum (h^max) of its
// preconditions' costs, and remembers the cheapest achiever of each proposition (its
// "supporter"). h^FF extracts a relaxed plan from the supporters of the h^add exploration and
// returns its cost; its operators that are applicable in the state are preferred.
#pragma once

#include <string>
#include <vector>

#include "planner/heuristics/bucket_queue.h"
#include "planner/heuristics/heuristic.h"
#include "planner/heuristics/relaxed_task.h"

namespace fleetplan::planner {

// Costs are capped here so that sums cannot overflow.
inline constexpr int kRelaxedInfinity = std::numeric_limits<int>::max() / 2;

class RelaxationExploration {
 public:
  enum class Combine { kSum, kMax };
  RelaxationExploration(const GroundTask& task, CostType cost_type,
                        RelaxedOrder order = {});

  // Explores from `state`; returns the cost of the goal (combined like preconditions), or
  // kRelaxedInfinity if some goal proposition is unreachable. With `stop_at_goals` the
  // exploration ends as soon as the last goal proposition is popped (as Fast Downward's): the
  // goal cost and the cost and supporter of every proposition costing no more than it are the
  // same as without stopping (costs are final when popped, supporters change only on a strictly
  // lower cost), which is all h^add, h^max and h^FF read; other propositions may be left at a
  // tentative cost.
  int explore(const StateView& state, Combine combine, bool stop_at_goals = false);

  int prop_cost(PropId p) const { return props_[p].cost; }
  // The relaxed operator that reached `p` cheapest; -1: true in the state or unreached.
  int supporter(PropId p) const { return props_[p].supporter; }
  const RelaxedTask& relaxed() const { return relaxed_; }

  // Reachability from `state`, ignoring costs: is every goal proposition reachable?
  bool goal_reachable(const StateView& state);

 private:
  template <Combine kCombine>
  int explore_impl(const StateView& state, bool stop_at_goals);

  // Per proposition and per relaxed operator, side by side so that one cache line serves both
  // fields; reset from a template before every exploration (no allocation per evaluation).
  struct PropState {
    int cost;
    int supporter;
  };
  struct OpState {
    int unsatisfied;  // preconditions not reached yet
    int cost;         // h^add: the operator's cost plus its preconditions' so far; h^max: their max
  };

  RelaxedTask relaxed_;
  std::vector<PropState> props_;
  std::vector<OpState> op_state_;
  std::vector<OpState> initial_sum_state_, initial_max_state_;
  // What firing an operator reads, in arrays indexed by operator (4 bytes each) rather than
  // RelaxedOperator (28 bytes): on large tasks nearly every operator fires in every exploration,
  // and these reads are its cache misses.
  std::vector<int> op_cost_;
  std::vector<int> effect_offsets_;  // effects of op i: effects_[offsets[i], offsets[i + 1])
  std::vector<PropId> effects_;
  std::vector<char> is_goal_;  // per proposition
  int num_goal_props_ = 0;     // distinct goal propositions
  BucketQueue queue_;
  std::vector<PropId> state_props_;
};

class AdditiveHeuristic : public Heuristic {
 public:
  AdditiveHeuristic(const GroundTask& task, CostType cost_type) : exploration_(task, cost_type) {}
  int compute(const StateView& state, int state_id, std::vector<OperatorId>* preferred) override;
  std::string name() const override { return "add"; }

 private:
  RelaxationExploration exploration_;
};

class MaxHeuristic : public Heuristic {
 public:
  MaxHeuristic(const GroundTask& task, CostType cost_type) : exploration_(task, cost_type) {}
  int compute(const StateView& state, int state_id, std::vector<OperatorId>* preferred) override;
  std::string name() const override { return "max"; }

 private:
  RelaxationExploration exploration_;
};

class FFHeuristic : public Heuristic {
 public:
  FFHeuristic(const GroundTask& task, CostType cost_type,
              RelaxedOrder order = {});
  int compute(const StateView& state, int state_id, std::vector<OperatorId>* preferred) override;
  std::string name() const override { return "ff"; }
  bool offers_preferred() const override { return true; }

 private:
  RelaxationExploration exploration_;
  std::vector<char> marked_op_;    // per relaxed op: in the relaxed plan
  std::vector<char> marked_prop_;  // per proposition: already backchained
  std::vector<int> touched_ops_;
  std::vector<PropId> touched_props_;  // to unmark without clearing every proposition
  std::vector<PropId> stack_;
};

}  // namespace fleetplan::planner
