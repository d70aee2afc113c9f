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

#include "planner/heuristics/heuristic.h"
#include "planner/heuristics/relaxed_task.h"

namespace fleetplan::planner {

// Costs are capped here so that sums cannot overflow.
inline constexpr int kRelaxedInfinity = std::numeric_limits<int>::max() / 2;

class RelaxationExploration {
 public:
  enum class Combine { kSum, kMax };
  RelaxationExploration(const GroundTask& task, CostType cost_type);

  // Explores from `state`; returns the cost of the goal (combined like preconditions), or
  // kRelaxedInfinity if some goal proposition is unreachable.
  int explore(const StateView& state, Combine combine);

  int prop_cost(PropId p) const { return prop_cost_[p]; }
  int supporter(PropId p) const { return supporter_[p]; }  // -1: true in the state or unreached
  const RelaxedTask& relaxed() const { return relaxed_; }

  // Reachability from `state`, ignoring costs: is every goal proposition reachable?
  bool goal_reachable(const StateView& state);

 private:
  RelaxedTask relaxed_;
  std::vector<int> prop_cost_;
  std::vector<int> supporter_;
  std::vector<int> unsatisfied_;  // per relaxed op: preconditions not reached yet
  std::vector<int> op_cost_;      // per relaxed op: combined precondition cost so far
  // Priority queue of (cost, proposition): one bucket per cost below kBucketLimit (the
  // common case with unit or small costs), a binary heap above.
  static constexpr int kBucketLimit = 1 << 16;
  void push(int cost, PropId p);
  bool pop(int& cost, PropId& p);
  std::vector<std::vector<PropId>> buckets_;
  int bucket_ = 0;        // lowest bucket that may be non-empty
  std::size_t queued_ = 0;  // entries in the buckets
  std::vector<std::pair<int, PropId>> heap_;

  std::vector<int> initial_unsatisfied_;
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
  FFHeuristic(const GroundTask& task, CostType cost_type);
  int compute(const StateView& state, int state_id, std::vector<OperatorId>* preferred) override;
  std::string name() const override { return "ff"; }
  bool offers_preferred() const override { return true; }

 private:
  RelaxationExploration exploration_;
  std::vector<char> marked_op_;    // per relaxed op: in the relaxed plan
  std::vector<char> marked_prop_;  // per proposition: already backchained
  std::vector<int> touched_ops_;
  std::vector<PropId> stack_;
};

}  // namespace fleetplan::planner
