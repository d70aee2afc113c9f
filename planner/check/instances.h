// Where the benchmark instances of a folder are: the domain/problem pairs `fleetplan check`
// runs on (bench/semantics, tests/planner/check).
//
// Layouts recognised:
// - the IPC collection's: FOLDER/DOMAIN/ holds the problems and their domain file,
//   `domain.pddl`, or per problem `pNN-domain.pddl`, `domain_PROBLEM.pddl`,
//   `domain-PROBLEM.pddl`, or the folder's one file named *domain* (ROSPlan's);
// - IPC 2011 temporal: FOLDER/DOMAIN/instances/instance-N.pddl with DOMAIN/domain.pddl or
//   DOMAIN/domains/domain-N.pddl;
// - this repository's: FOLDER/domains/D/domain.pddl with FOLDER/problems/D/*.pddl, and
//   problems in other folders below problems/ (problems/e2e/...) with the domain of domains/
//   that their `(:domain NAME)` names.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace fleetplan::planner::check {

struct BenchmarkInstance {
  std::string folder;   // as given
  std::string domain;   // the domain folder's name (this repository: the domain's folder)
  std::string problem;  // the problem file's stem
  std::filesystem::path domain_file, problem_file;
};

// The `per_domain` smallest problem files (by size) of each domain of `folder` whose folder
// name contains `filter`, sorted by domain; problems without a domain file are left out.
std::vector<BenchmarkInstance> find_instances(const std::string& folder, int per_domain,
                                              const std::string& filter = "");

}  // namespace fleetplan::planner::check
