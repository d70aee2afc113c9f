// Checks one (domain, problem, plan) triple from files with the real PDDL front end: the plan
// is valid, its cost is the one its `; cost =` line states, and its mutations are rejected as
// plan_mutations.h describes.
#pragma once

#include <string>
#include <vector>

#include "tests/planner/validate/plan_mutations.h"

namespace fleetplan::planner::testing {

void check_plan_file(const std::string& domain_file, const std::string& problem_file,
                     const std::string& plan_file, MutationStats* stats);

// A row of bench/baselines/suite.tsv whose plan exists (under ../shared); paths are absolute.
struct SuiteInstance {
  std::string domain;
  std::string domain_file;
  std::string problem_file;
  std::string plan_file;
};

// Empty when the shared folder is absent.
std::vector<SuiteInstance> suite_with_plans(const std::string& shared_dir);

}  // namespace fleetplan::planner::testing
