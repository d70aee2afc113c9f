// Entry points of the temporal planner from files, for the command line and the bench.
//
// `fleetplan plan` and `fleetplan validate` take any PDDL domain: a domain that declares a
// durative action goes the temporal route (this folder), every other one the classical route.
// The choice is made on the parsed domain, not by catching the classical front end's
// UnsupportedFeature, so that a real unsupported construct in a classical domain is still
// reported as such.
#pragma once

#include <string>
#include <vector>

#include "planner/errors.h"
#include "planner/temporal/temporal_plan.h"
#include "planner/temporal/temporal_search.h"
#include "planner/temporal/temporal_validator.h"

namespace fleetplan::planner::temporal {

// Whether the domain file declares a `:durative-action`. Throws FileError / SyntaxError as the
// front end does.
bool is_temporal_domain(const std::string& domain_file);

struct TemporalFileOptions {
  bool strict = false;  // every front-end warning is an error (SemanticError)
  TemporalSearchOptions search;
};

struct TemporalFileResult {
  TemporalPlan plan;
  TemporalSearchStatistics statistics;
  std::size_t facts = 0, durative_actions = 0, instant_actions = 0;
  double prepare_seconds = 0;  // parse and ground
};

// Parse, ground and solve. Warnings are appended to *warnings unless options.strict, then the
// first one throws SemanticError. Throws Unsolvable / LimitReached as solve_temporal.
TemporalFileResult plan_temporal_files(const std::string& domain_file,
                                       const std::string& problem_file,
                                       const TemporalFileOptions& options,
                                       std::vector<Diagnostic>* warnings);

// Parse and validate the plan file on the lifted task (no grounding).
TemporalValidationReport validate_temporal_files(const std::string& domain_file,
                                                 const std::string& problem_file,
                                                 const std::string& plan_file, bool strict,
                                                 std::vector<Diagnostic>* warnings);

}  // namespace fleetplan::planner::temporal
