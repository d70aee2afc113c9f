#include "planner/temporal/temporal_files.h"

#include <chrono>

#include "planner/pddl/front_end.h"
#include "planner/temporal/temporal_task.h"

namespace fleetplan::planner::temporal {

namespace {

LiftedTemporalTask load_checked(const std::string& domain_file, const std::string& problem_file,
                                bool strict, std::vector<Diagnostic>* warnings) {
  std::vector<Diagnostic> found;
  LiftedTemporalTask lifted = load_temporal_task(domain_file, problem_file, &found);
  if (strict && !found.empty()) throw SemanticError(found.front().where, found.front().message);
  if (warnings != nullptr) warnings->insert(warnings->end(), found.begin(), found.end());
  return lifted;
}

}  // namespace

bool is_temporal_domain(const std::string& domain_file) {
  return !pddl::parse_domain(read_text_file(domain_file), domain_file).durative_actions.empty();
}

TemporalFileResult plan_temporal_files(const std::string& domain_file,
                                       const std::string& problem_file,
                                       const TemporalFileOptions& options,
                                       std::vector<Diagnostic>* warnings) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const LiftedTemporalTask lifted =
      load_checked(domain_file, problem_file, options.strict, warnings);
  const GroundTemporalTask ground = ground_temporal(lifted);
  TemporalFileResult result;
  result.facts = ground.task.num_facts();
  result.durative_actions = ground.actions.size();
  result.instant_actions = ground.instant.size();
  result.prepare_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  TemporalSearchOptions search = options.search;
  if (search.time_limit_seconds > 0) {
    search.time_limit_seconds -= result.prepare_seconds;
    if (search.time_limit_seconds <= 0) {
      throw LimitReached("time limit reached before search started");
    }
  }
  result.plan = solve_temporal(ground, search, &result.statistics);
  return result;
}

TemporalValidationReport validate_temporal_files(const std::string& domain_file,
                                                 const std::string& problem_file,
                                                 const std::string& plan_file, bool strict,
                                                 std::vector<Diagnostic>* warnings) {
  const LiftedTemporalTask lifted = load_checked(domain_file, problem_file, strict, warnings);
  return validate_temporal_plan(lifted, read_temporal_plan_file(plan_file));
}

}  // namespace fleetplan::planner::temporal
