// The planner's public API for embedding: a PDDL domain and problem in, a plan out.
//
//   #include "planner/api/solve.h"
//   fleetplan::planner::Solution s = fleetplan::planner::solve_files("domain.pddl", "p01.pddl");
//   for (const std::string& step : s.steps) std::cout << step << "\n";   // "(move a b)"
//
// One call runs the whole pipeline (parse -> check -> ground -> search) in its own instance:
// no global state, so several tasks may be solved on several threads at once. Errors are the
// typed exceptions of planner/errors.h: InputError (and its subclasses, with a file:line:col
// diagnostic) for bad PDDL, Unsolvable when the task is proved to have no plan, LimitReached
// when the time limit runs out first. Link with fleetplan::planner (docs/embedding.md).
//
// Header-only on purpose: it only strings the stages' entry functions together, and so needs
// no library of its own. Finer control (ground task, heuristics, anytime callbacks) is in the
// stage headers it includes.
#pragma once

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include "planner/errors.h"
#include "planner/ground/grounder.h"
#include "planner/pddl/front_end.h"
#include "planner/search/plan_output.h"
#include "planner/search/planner_configs.h"

namespace fleetplan::planner {

struct SolveOptions {
  std::string config = "lama-first";  // see config_names(); astar-lmcut for optimal plans
  double time_limit_s = 0;            // whole call, 0 for none
  bool strict = false;                // every PDDL warning is an error
};

struct Solution {
  std::vector<std::string> steps;  // one ground action per step, "(move a b)"
  std::string plan_text;           // the IPC plan file format, with the cost comment
  long long cost = 0;
  bool proved_optimal = false;
  SearchStatistics statistics;
  std::vector<Diagnostic> warnings;  // e.g. a requirement used but not declared
  int facts = 0, operators = 0;      // size of the ground task
  double seconds = 0;                // the whole call
};

namespace api_detail {

inline Solution solve_lifted(const LiftedTask& lifted, std::vector<Diagnostic> warnings,
                             const SolveOptions& options,
                             std::chrono::steady_clock::time_point started) {
  if (!is_config(options.config)) {
    throw InputError({}, "unknown search configuration '" + options.config + "'");
  }
  const GroundTask task = ground(lifted);
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  PlannerOptions planner_options;
  planner_options.config = options.config;
  if (options.time_limit_s > 0) {
    planner_options.time_limit_s = options.time_limit_s - elapsed();
    if (planner_options.time_limit_s <= 0) throw LimitReached("time limit reached before search");
  }
  const PlannerResult result = run_planner(task, planner_options);
  Solution solution;
  for (OperatorId op : result.plan) solution.steps.push_back(task.operators[op].name);
  solution.plan_text = format_plan(task, result.plan);
  solution.cost = result.cost;
  solution.proved_optimal = result.proved_optimal;
  solution.statistics = result.statistics;
  solution.warnings = std::move(warnings);
  solution.facts = task.num_facts();
  solution.operators = task.num_operators();
  solution.seconds = elapsed();
  return solution;
}

}  // namespace api_detail

// The domain and problem as text; the names appear in error messages.
inline Solution solve_text(std::string_view domain_text, std::string_view problem_text,
                           const SolveOptions& options = {},
                           const std::string& domain_name = "domain.pddl",
                           const std::string& problem_name = "problem.pddl") {
  const auto started = std::chrono::steady_clock::now();
  pddl::FrontEndOptions front_end;
  front_end.strict = options.strict;
  std::vector<Diagnostic> warnings;
  const LiftedTask lifted =
      pddl::build_task(domain_text, domain_name, problem_text, problem_name, front_end, &warnings);
  return api_detail::solve_lifted(lifted, std::move(warnings), options, started);
}

inline Solution solve_files(const std::string& domain_file, const std::string& problem_file,
                            const SolveOptions& options = {}) {
  const auto started = std::chrono::steady_clock::now();
  pddl::FrontEndOptions front_end;
  front_end.strict = options.strict;
  std::vector<Diagnostic> warnings;
  const LiftedTask lifted = pddl::load_task(domain_file, problem_file, front_end, &warnings);
  return api_detail::solve_lifted(lifted, std::move(warnings), options, started);
}

}  // namespace fleetplan::planner
