// Deordering: a sequential plan becomes a partial order, so that independent steps can run on
// different robots at once.
//
// Step i must stay before step j (i < j in the plan) when
//   - i produces a fact j reads (i adds p, j's precondition or effect condition needs p, and i is
//     the last step before j that adds p: the causal link that supports j),
//   - j would destroy a fact i reads (i needs p, j deletes p) - the threat to i's condition,
//   - i and j write the same fact in opposite directions (one adds p, the other deletes p), so
//     swapping them would change the final value,
//   - i deletes a fact j needs as false (negative condition) and the like for negative
//     conditions: i deletes p and j needs not-p reads what i wrote; i needs not-p and j adds p.
// This is the order-generalisation of Kambhampati & Kedar restricted to the plan's own causal
// structure; it keeps every ordering the plan's validity depends on (a test checks that every
// linearisation of the result is a valid plan on small tasks). Conditional effects are treated
// conservatively: their conditions count as reads, their effects as possible writes.
// The result is transitively reduced (Boost.Graph), so the edges are the ones a person would
// draw.
#pragma once

#include <utility>
#include <vector>

#include "planner/ground_task.h"

namespace fleetplan::dispatcher {

struct PartialOrder {
  int steps = 0;
  std::vector<std::pair<int, int>> edges;  // (before, after), transitively reduced, sorted
};

PartialOrder deorder(const planner::GroundTask& task,
                     const std::vector<planner::OperatorId>& plan);

}  // namespace fleetplan::dispatcher
