// The heuristic interface: an estimate of the cost to the goal from one state.
//
// As in Fast Downward, compute() returns a value or kDeadEnd and may mark preferred operators
// (operators that the heuristic's own solution of a relaxed problem starts with). Path-dependent
// heuristics (landmark count) also learn about every transition search makes, keyed by the
// search's state id; the others ignore those calls.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "planner/ground_task.h"
#include "planner/heuristics/state_view.h"

namespace fleetplan::planner {

inline constexpr int kDeadEnd = std::numeric_limits<int>::max();

// How operator costs are seen by a heuristic or by search (Fast Downward's adapt_costs):
// kNormal the task's costs, kOne every operator costs 1, kPlusOne cost+1 (so that zero-cost
// operators are not free), except on unit-cost tasks where it stays 1.
enum class CostType { kNormal, kOne, kPlusOne };

inline int adjusted_cost(const GroundTask& task, const GroundOperator& op, CostType type) {
  switch (type) {
    case CostType::kOne:
      return 1;
    case CostType::kPlusOne:
      return task.has_action_costs ? op.cost + 1 : 1;
    case CostType::kNormal:
      break;
  }
  return op.cost;
}

class Heuristic {
 public:
  virtual ~Heuristic() = default;

  // Estimate for `state`; kDeadEnd if the heuristic proves the goal unreachable from it.
  // When `preferred` is not null, appends preferred operators (possibly with duplicates).
  // `state_id` is the search's id of the state (used only by path-dependent heuristics).
  virtual int compute(const StateView& state, int state_id, std::vector<OperatorId>* preferred) = 0;

  virtual std::string name() const = 0;

  // True if compute() can mark preferred operators.
  virtual bool offers_preferred() const { return false; }

  // Path-dependent heuristics: the initial state got id `state_id`; then one call per generated
  // transition parent --op--> child (child may have been seen before).
  virtual void notify_initial_state(const StateView& /*state*/, int /*state_id*/) {}
  virtual void notify_transition(int /*parent_id*/, OperatorId /*op*/, const StateView& /*child*/,
                                 int /*child_id*/) {}
};

}  // namespace fleetplan::planner
