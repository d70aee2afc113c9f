// Removal of operators that can never apply, by h^2 reachability (Haslum & Geffner's pairs).
//
// Relaxed reachability looks at single facts; some operators need two facts that are never
// true together ((holding b1) and (clear b1) in Blocksworld). Fast Downward removes many of them
// through its mutex invariants; computing which fact pairs are reachable, delete effects
// included, finds these and more. The fixpoint costs about (operators x facts) bit operations
// per round, so it only runs on tasks below a work limit, and only on tasks without
// conditional effects and axioms (for which the simple rule below is not sound as stated).
#pragma once

#include <cstddef>

#include "planner/ground_task.h"

namespace fleetplan::planner {

struct H2Options {
  // Skip when operators x facts exceeds this.
  double max_work = 2e7;
};

struct H2Statistics {
  bool ran = false;
  std::size_t operators_removed = 0;
};

H2Statistics remove_h2_unreachable(GroundTask& task, const H2Options& options = {});

}  // namespace fleetplan::planner
