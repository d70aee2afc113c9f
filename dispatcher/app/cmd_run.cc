// fleetplan run SCENARIO: plan every task given as PDDL in its own plan instance (on a thread
// pool), turn each plan into the task's action graph, then dispatch - under one policy, or all
// of them side by side as `compare` does. Prints the planning time per task before the metrics.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

#include "dispatcher/app/command.h"
#include "dispatcher/decompose/plan_scenario.h"
#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/policies/policy.h"
#include "dispatcher/report/comparison.h"
#include "dispatcher/report/gantt_svg.h"
#include "dispatcher/report/json_report.h"
#include "dispatcher/report/metrics_table.h"
#include "dispatcher/sim/simulator.h"
#include "planner/errors.h"

namespace po = boost::program_options;

namespace fleetplan::app {

namespace {

using dispatcher::PlannedScenario;
using dispatcher::PlannedTask;

// "pick carry", then each binding group with its size: "drive load deliver [mobile_1: 2]".
std::string step_summary(const PlannedTask& task) {
  std::string text;
  std::map<std::string, int> groups;
  for (const auto& a : task.graph.actions) {
    text += (text.empty() ? "" : " ") + a.name;
    if (!a.binding_group.empty()) ++groups[a.binding_group];
  }
  for (const auto& [group, size] : groups) text += fmt::format(" [{}: {}]", group, size);
  return text;
}

std::string format_planning_table(const PlannedScenario& planned,
                                  const dispatcher::PlanningScenario& input) {
  dispatcher::TextTable table(
      {"task", "actions [binding group: steps]", "release", "steps", "edges", "plan s", "search s"},
      2);
  for (const PlannedTask& t : planned.tasks) {
    double release = 0;
    for (const auto& task : input.scenario.tasks) {
      if (task.id == t.task_id) release = task.release;
    }
    if (t.ok) {
      table.add_row({t.task_id, step_summary(t), fmt::format("{:.1f}", release),
                     std::to_string(t.plan.size()), std::to_string(t.graph.edges.size()),
                     fmt::format("{:.3f}", t.planning_seconds),
                     fmt::format("{:.3f}", t.search_seconds)});
    } else {
      table.add_row({t.task_id, std::string("NOT PLANNED: ") + to_string(t.failure),
                     fmt::format("{:.1f}", release), "-", "-",
                     fmt::format("{:.3f}", t.planning_seconds), "-"});
    }
  }
  std::string text = fmt::format(
      "planning: {} task(s) from PDDL ({}), {} thread(s), {:.3f} s wall, {} not planned\n",
      planned.tasks.size(), input.planner.config, planned.threads, planned.wall_seconds,
      planned.failed());
  text += table.format();
  for (const PlannedTask& t : planned.tasks) {
    if (!t.ok)
      text +=
          fmt::format("task {} not planned ({}): {}\n", t.task_id, to_string(t.failure), t.error);
  }
  return text;
}

nlohmann::ordered_json planning_json(const PlannedScenario& planned) {
  nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
  for (const PlannedTask& t : planned.tasks) {
    nlohmann::ordered_json actions = nlohmann::ordered_json::array();
    for (const auto& a : t.graph.actions) {
      actions.push_back({{"name", a.name},
                         {"capability", a.capability},
                         {"location", a.location.name},
                         {"x", a.location.point.x},
                         {"y", a.location.point.y},
                         {"duration", a.duration},
                         {"group", a.binding_group},
                         {"robot_type", a.robot_type}});
    }
    nlohmann::ordered_json edges = nlohmann::ordered_json::array();
    for (const auto& [from, to] : t.graph.edges) edges.push_back({from, to});
    nlohmann::ordered_json item = {{"id", t.task_id},
                                   {"ok", t.ok},
                                   {"planning_seconds", t.planning_seconds},
                                   {"search_seconds", t.search_seconds},
                                   {"plan", t.plan},
                                   {"actions", std::move(actions)},
                                   {"edges", std::move(edges)}};
    if (!t.ok) {
      item["failure"] = to_string(t.failure);
      item["error"] = t.error;
    }
    tasks.push_back(std::move(item));
  }
  return {{"threads", planned.threads},
          {"wall_seconds", planned.wall_seconds},
          {"failed", planned.failed()},
          {"tasks", std::move(tasks)}};
}

// The exit code when nothing is left to dispatch: that of the first task's failure.
int failure_code(const PlannedScenario& planned) {
  using planner::ExitCode;
  for (const PlannedTask& t : planned.tasks) {
    switch (t.failure) {
      case dispatcher::PlanFailure::kNone:
        continue;
      case dispatcher::PlanFailure::kInputError:
        return static_cast<int>(ExitCode::kInputError);
      case dispatcher::PlanFailure::kUnsolvable:
        return static_cast<int>(ExitCode::kUnsolvable);
      case dispatcher::PlanFailure::kLimit:
        return static_cast<int>(ExitCode::kLimitReached);
      case dispatcher::PlanFailure::kInternal:
        return static_cast<int>(ExitCode::kInternalError);
    }
  }
  return static_cast<int>(ExitCode::kInternalError);
}

}  // namespace

int run_run(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string scenario_file, gantt_file, policy;
  int threads = -1;
  options.add_options()("scenario", po::value(&scenario_file)->required(), "scenario file (YAML)")(
      "policy", po::value(&policy),
      "one allocation policy (auction, greedy, optimal-round); default: all, side by side")(
      "gantt", po::value(&gantt_file), "write the Gantt chart(s) to this SVG file")(
      "json", "print one JSON object (the report plus `planning`) instead of the tables")(
      "threads", po::value(&threads),
      "plan this many tasks at once (default: the scenario's pddl.planner.threads, else one "
      "per core)");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  po::variables_map vm;
  if (parse_command_line(cmd, "SCENARIO [--policy P] [--gantt F.svg] [--json] [--threads N]",
                         options, positional, vm)) {
    return 0;
  }
  std::vector<std::string> policies = dispatcher::policy_names();
  if (!policy.empty()) {
    if (std::find(policies.begin(), policies.end(), policy) == policies.end()) {
      throw planner::InputError({}, fmt::format("fleetplan run: unknown policy '{}' (known: {})",
                                                policy, fmt::join(policies, ", ")));
    }
    policies = {policy};
  }

  const dispatcher::PlanningScenario input = dispatcher::read_planning_scenario_file(scenario_file);
  // The search's progress lines are noise beside ten small tasks: shown with --verbose only.
  const auto level = spdlog::get_level();
  if (!vm.count("verbose")) spdlog::set_level(std::max(level, spdlog::level::warn));
  const PlannedScenario planned =
      dispatcher::plan_scenario(input.scenario, input.requests, input.mapping,
                                threads >= 0 ? threads : input.planner_threads);
  spdlog::set_level(level);
  const bool json = vm.count("json") > 0;
  if (!json && !planned.tasks.empty()) std::cout << format_planning_table(planned, input) << "\n";
  if (planned.scenario.tasks.empty()) {
    spdlog::error("no task could be planned: nothing to dispatch");
    return failure_code(planned);
  }

  std::vector<dispatcher::SimulationResult> runs;
  bool violated = false;
  for (const std::string& p : policies) {
    dispatcher::SimulationOptions sim_options;
    sim_options.policy = p;
    sim_options.log_rounds = vm.count("verbose") > 0;
    runs.push_back(dispatcher::simulate(planned.scenario, sim_options));
    for (const auto& v : dispatcher::check_invariants(planned.scenario, runs.back())) {
      spdlog::error("invariant violated ({}): {}", p, v);
      violated = true;
    }
  }
  if (json) {
    auto report = dispatcher::report_json(planned.scenario, runs);
    report["planning"] = planning_json(planned);
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << dispatcher::format_metrics_table(planned.scenario, runs);
    if (const auto change = dispatcher::wait_change_auction_vs_greedy(runs)) {
      std::cout << fmt::format("\ntotal waiting time, auction against greedy: {:+.1f}%\n", *change);
    }
  }
  if (!gantt_file.empty()) {
    dispatcher::write_gantt_svg(gantt_file, planned.scenario, runs);
    spdlog::info("Gantt chart written to {}", std::filesystem::absolute(gantt_file).string());
  }
  return violated ? static_cast<int>(planner::ExitCode::kInternalError) : 0;
}

}  // namespace fleetplan::app
