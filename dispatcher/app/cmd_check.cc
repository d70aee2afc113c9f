// fleetplan check DOMAIN PROBLEM: the differential check of the grounded task against the
// lifted semantics (planner/check/semantic_check.h), on the complete grounding, the planner's
// own grounding, or both. A temporal domain is checked on its snap-action compilation.
#include <nlohmann/json.hpp>

#include <iostream>

#include "dispatcher/app/command.h"
#include "planner/check/semantic_check.h"
#include "planner/ground/grounder.h"

namespace po = boost::program_options;

namespace fleetplan::app {

namespace {

nlohmann::json to_json(const planner::check::SemanticCheckReport& r) {
  nlohmann::json j = {{"states", r.states},
                      {"transitions", r.transitions},
                      {"differences", r.differences},
                      {"lifted_noops", r.lifted_noops},
                      {"lifted_unmatched", r.lifted_unmatched},
                      {"timed_out", r.timed_out},
                      {"seconds", r.seconds}};
  j["reported"] = nlohmann::json::array();
  for (const auto& d : r.reported) {
    j["reported"].push_back({{"kind", planner::check::to_string(d.kind)},
                             {"action", d.action},
                             {"details", d.details},
                             {"path", d.path},
                             {"state", d.state}});
  }
  return j;
}

}  // namespace

int run_check(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string domain_file, problem_file, grounding = "both";
  planner::check::SemanticCheckOptions check;
  options.add_options()("domain", po::value(&domain_file)->required(), "domain file")(
      "problem", po::value(&problem_file)->required(), "problem file")(
      "grounding", po::value(&grounding)->default_value(grounding),
      "complete (no relevance pruning: every lifted action must have its operator), planner "
      "(the grounding search uses), or both")(
      "bfs", po::value(&check.bfs_states)->default_value(check.bfs_states),
      "states of the breadth-first prefix")(
      "walks", po::value(&check.random_walks)->default_value(check.random_walks),
      "random walks from the initial state")(
      "length", po::value(&check.walk_length)->default_value(check.walk_length),
      "steps per random walk")("seed", po::value(&check.seed)->default_value(check.seed),
                               "seed of the random walks")(
      "time-limit", po::value(&check.time_limit_s)->default_value(0),
      "seconds per grounding (0: none); exploration stops there")(
      "json", "print the reports as JSON")("strict", "treat every warning as an error");
  po::positional_options_description positional;
  positional.add("domain", 1).add("problem", 1);
  po::variables_map vm;
  if (parse_command_line(cmd,
                         "DOMAIN PROBLEM [--grounding complete|planner|both] [--bfs N] "
                         "[--walks N] [--length L] [--seed S] [--time-limit S] [--json]",
                         options, positional, vm)) {
    return 0;
  }
  if (grounding != "complete" && grounding != "planner" && grounding != "both") {
    throw planner::InputError({},
                              "fleetplan check: --grounding must be complete, planner or "
                              "both, not '" +
                                  grounding + "'");
  }
  if (check.bfs_states < 0 || check.random_walks < 0 || check.walk_length < 0) {
    throw planner::InputError({}, "fleetplan check: --bfs, --walks and --length must be >= 0");
  }

  std::vector<planner::Diagnostic> warnings;
  bool temporal = false;
  const planner::LiftedTask lifted = planner::check::load_checked_task(
      domain_file, problem_file, vm.count("strict") > 0, &warnings, &temporal);
  for (const auto& w : warnings) std::cerr << w.format() << "\n";

  nlohmann::json out = {
      {"domain", lifted.domain_name}, {"problem", lifted.problem_name}, {"temporal", temporal}};
  bool ok = true;
  for (const std::string mode : {"complete", "planner"}) {
    if (grounding != "both" && grounding != mode) continue;
    planner::GroundOptions ground_options;
    ground_options.remove_irrelevant = mode == "planner";
    planner::GroundStatistics stats;
    const planner::GroundTask task = planner::ground(lifted, &stats, ground_options);
    check.complete = mode == "complete";
    const planner::check::SemanticCheckReport report =
        planner::check::check_semantics(lifted, task, check);
    ok = ok && report.ok();
    if (vm.count("json")) {
      out[mode] = to_json(report);
      out[mode]["operators"] = task.num_operators();
      out[mode]["facts"] = task.num_facts();
      out[mode]["axioms"] = task.axioms.size();
    } else {
      std::cout << mode << " grounding (" << task.num_facts() << " facts, " << task.num_operators()
                << " operators, " << task.axioms.size() << " axioms): " << report.format();
    }
  }
  if (vm.count("json")) std::cout << out.dump(2) << "\n";
  if (!vm.count("json")) std::cout << (ok ? "NO DIFFERENCES" : "DIFFERENCES FOUND") << "\n";
  return ok ? 0 : static_cast<int>(planner::ExitCode::kInvalidPlan);
}

}  // namespace fleetplan::app
