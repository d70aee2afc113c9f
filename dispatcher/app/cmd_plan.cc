// fleetplan plan DOMAIN PROBLEM: parse, ground and search; the plan goes to stdout (or
// --plan-file) in the IPC format, progress and statistics to stderr.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <iostream>

#include "dispatcher/app/command.h"
#include "planner/errors.h"
#include "planner/ground/grounder.h"
#include "planner/pddl/front_end.h"
#include "planner/search/plan_output.h"
#include "planner/search/planner_configs.h"
#include "planner/search/search_control.h"
#include "planner/temporal/temporal_files.h"

namespace po = boost::program_options;

namespace fleetplan::app {

namespace {

// A domain with durative actions: the temporal planner (planner/temporal/), its plan in the IPC
// temporal format ("0.000: (goto_waypoint kenny wp0 wp1)  [60.000]") with the makespan.
int run_temporal_plan(const std::string& domain_file, const std::string& problem_file,
                      const std::string& plan_file, double time_limit, bool strict) {
  planner::temporal::TemporalFileOptions options;
  options.strict = strict;
  options.search.time_limit_seconds = time_limit;
  std::vector<planner::Diagnostic> warnings;
  spdlog::info("Temporal domain (durative actions): temporal planner");
  planner::temporal::TemporalFileResult result;
  try {
    result = planner::temporal::plan_temporal_files(domain_file, problem_file, options, &warnings);
  } catch (...) {
    // The front end's warnings (an object declared with two types) matter most when it fails.
    for (const auto& w : warnings) std::cerr << w.format() << "\n";
    throw;
  }
  for (const auto& w : warnings) std::cerr << w.format() << "\n";
  const std::string text = planner::temporal::format_temporal_plan(result.plan) +
                           fmt::format("; makespan = {:.3f}\n", result.plan.makespan());
  if (plan_file.empty()) {
    std::cout << text << std::flush;
  } else {
    std::ofstream out(plan_file);
    out << text;
    if (!out) {
      planner::SourceLocation where;
      where.file = plan_file;
      throw planner::FileError(where, "cannot write the plan file");
    }
    spdlog::info("Plan (makespan {:.3f}) written to {}", result.plan.makespan(), plan_file);
  }
  const auto& s = result.statistics;
  spdlog::info("Ground task: {} facts, {} durative and {} instantaneous actions; {:.3f}s",
               result.facts, result.durative_actions, result.instant_actions,
               result.prepare_seconds);
  spdlog::info("Plan: {} step(s), makespan {:.3f}; expanded {}, generated {}, search {:.3f}s",
               result.plan.steps.size(), result.plan.makespan(), s.expanded, s.generated,
               s.seconds);
  return 0;
}

}  // namespace

int run_plan(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string domain_file, problem_file, plan_file, config = "lama-first";
  double time_limit = 0;
  std::size_t memory_limit = 0;
  options.add_options()("domain", po::value(&domain_file)->required(), "domain file")(
      "problem", po::value(&problem_file)->required(), "problem file")(
      "search", po::value(&config)->default_value(config), "search configuration (listed above)")(
      "time-limit", po::value(&time_limit)->default_value(0),
      "seconds for the whole run, 0 for none; exit 4 when reached without a plan")(
      "memory-limit", po::value(&memory_limit)->default_value(0),
      "MB of resident memory for search, 0 for none; exit 4 when reached")(
      "plan-file", po::value(&plan_file), "write the plan here instead of stdout")(
      "strict", "treat every warning as an error");
  po::positional_options_description positional;
  positional.add("domain", 1).add("problem", 1);
  po::variables_map vm;
  const std::string usage =
      "DOMAIN PROBLEM [--search CONFIG] [--time-limit S] [--memory-limit MB] [--plan-file F]\n\n"
      "search configurations (--search):\n" +
      planner::config_help() +
      "\nexit codes: 0 plan found, 2 input error, 3 proved unsolvable, 4 time or memory limit";
  if (parse_command_line(cmd, usage, options, positional, vm)) return 0;
  if (!planner::is_config(config)) {
    throw planner::InputError({}, "fleetplan plan: unknown search configuration '" + config +
                                      "'; known configurations:\n" + planner::config_help());
  }
  if (planner::temporal::is_temporal_domain(domain_file)) {
    return run_temporal_plan(domain_file, problem_file, plan_file, time_limit,
                             vm.count("strict") > 0);
  }

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  planner::pddl::FrontEndOptions fe_options;
  fe_options.strict = vm.count("strict") > 0;
  std::vector<planner::Diagnostic> warnings;
  const planner::LiftedTask lifted =
      planner::pddl::load_task(domain_file, problem_file, fe_options, &warnings);
  for (const auto& w : warnings) std::cerr << w.format() << "\n";
  planner::GroundStatistics ground_stats;
  const planner::GroundTask task = planner::ground(lifted, &ground_stats);
  const double prepare_s = seconds_since(t0);
  spdlog::info("Ground task: {} facts, {} operators, {} axioms; parsed and grounded in {:.3f}s",
               task.num_facts(), task.num_operators(), task.axioms.size(), prepare_s);

  planner::PlannerOptions planner_options;
  planner_options.config = config;
  planner_options.memory_limit_mb = memory_limit;
  if (time_limit > 0) {
    planner_options.time_limit_s = time_limit - prepare_s;
    if (planner_options.time_limit_s <= 0) {
      throw planner::LimitReached("time limit reached before search started");
    }
  }
  planner_options.on_plan = [&](const std::vector<planner::OperatorId>& plan, long long cost) {
    if (plan_file.empty()) {
      std::cout << planner::format_plan(task, plan) << std::flush;
    } else {
      planner::write_plan_file(plan_file, task, plan);
      spdlog::info("Plan (cost {}) written to {}", cost, plan_file);
    }
  };
  spdlog::info("Search: {}", config);
  const planner::PlannerResult result = planner::run_planner(task, planner_options);
  const auto& s = result.statistics;
  spdlog::info("Plan length: {} step(s), plan cost: {}{}", result.plan.size(), result.cost,
               result.proved_optimal ? " (optimal)" : "");
  spdlog::info("Expanded {} state(s), evaluated {}, generated {}, reopened {}, dead ends {}",
               s.expanded, s.evaluated, s.generated, s.reopened, s.dead_ends);
  spdlog::info("Search time: {:.3f}s, total time: {:.3f}s, peak memory: {:.1f} MB", s.seconds,
               seconds_since(t0), planner::current_memory_bytes() / 1048576.0);
  return 0;
}

}  // namespace fleetplan::app
