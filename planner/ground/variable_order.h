// Fast Downward's order of variables and operators, for breaking ties the way it does.
//
// Greedy search ties are broken first-in first-out, so the order in which successors are
// inserted and the order in which the relaxed exploration meets facts decide which of several
// equally good states comes first - and on some domains (parcprinter, childsnack) that decides
// whether the search walks straight to the goal or into a large dead-end region. Fast Downward's
// translator fixes both orders through its finite-domain variables:
// - variables are the mutex groups its greedy cover chooses (largest first, ties to the last in
//   name order) plus one binary variable per other fact, first sorted by their facts' names, then reordered along the causal graph: strongly
//   connected components in topological order (causes before effects), and inside a component
//   greedily the variable with the least remaining incoming edge weight, goal variables last
//   (its variable_order.py, "MaxDAG");
// - operators are sorted by name, and its successor generator returns the applicable ones in
//   the lexicographic order of their preconditions as (variable, value) pairs, ties by operator
//   order. Among applicable operators the values on a shared variable agree, so the order is
//   that of their precondition variable sequences, then names.
// The order is an approximation of Fast Downward's (its SCC routine visits variables in its own
// order, and a delete-only effect gets a "none of those" value we do not model); it does not
// change what is found, only which of equal choices comes first.
#pragma once

#include <vector>

#include "planner/ground_task.h"

namespace fleetplan::planner {

struct TieBreakingOrder {
  // Per fact: the position of its variable in the causal-graph order.
  std::vector<int> fact_rank;
  // Per operator: its position in the successor generator's order (precondition variables, then
  // name).
  std::vector<int> operator_rank;
  // Per operator: its position in name order.
  std::vector<int> name_rank;
};

TieBreakingOrder fast_downward_order(const GroundTask& task);

}  // namespace fleetplan::planner
