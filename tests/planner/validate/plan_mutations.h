// Deterministic mutations of valid plans, and what the validator must say about each.
//
// A mutated plan keeps the steps before the mutation point k, which were executable in the
// valid plan: the validator must not fail before k. For a removed or swapped step the failure,
// if any, is a precondition at some step f >= k or the goal, and the steps before f must really
// be executable (checked by validating that prefix alone). Renaming an action or an argument
// must fail exactly at k with the matching kind.
#pragma once

#include <string>

#include "planner/lifted_task.h"
#include "planner/validate/plan_reader.h"
#include "planner/validate/validator.h"

namespace fleetplan::planner::testing {

struct MutationStats {
  int mutations = 0;  // plans mutated by removing or swapping steps, or a same-type argument
  int detected = 0;   // of those, how many the validator rejected
};

Plan remove_step(const Plan& plan, int k);
Plan swap_steps(const Plan& plan, int k);  // k and k+1
Plan with_action(const Plan& plan, int k, const std::string& action);
Plan with_argument(const Plan& plan, int k, int arg, const std::string& object);

// Runs every mutation of `plan` (which must be valid for `task`) with gtest expectations; adds
// the removal/swap counts to *stats.
void check_mutations(const LiftedTask& task, const Plan& plan, MutationStats* stats);

}  // namespace fleetplan::planner::testing
