// fleetplan run SCENARIO: plan each task given as PDDL in its own plan instance when the
// simulation releases it (pipeline/release_planner.h: every task is submitted to a thread pool
// ahead, in release order, and the simulation waits at a release for that task's plan only),
// turn each plan into the task's action graph, and dispatch - under one policy, or all of them
// side by side as `compare` does, every policy reusing the same plans. Prints the planning time
// per task before the metrics.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include <chrono>
#include "dispatcher/app/command.h"

#include "dispatcher/pipeline/release_planner.h"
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

using dispatcher::PlannedTask;

// The plans of a run, once every simulation is done.
struct Planning {
  std::vector<PlannedTask> tasks;  // in release order
  int threads = 1;
  double wall_seconds = 0;    // from the first submission to the last plan
  double waited_seconds = 0;  // the simulations blocked on plans, in total
  dispatcher::PlanningLatency latency;
  int failed() const {
    return static_cast<int>(
        std::count_if(tasks.begin(), tasks.end(), [](const PlannedTask& t) { return !t.ok; }));
  }
};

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

// "execution check (docs/world.md): auction 12 steps, 4 goals OK; greedy ..."
std::string format_execution_checks(const std::vector<dispatcher::SimulationResult>& runs,
                                    const std::vector<dispatcher::ExecutionReport>& checks) {
  std::vector<std::string> parts;
  for (std::size_t r = 0; r < checks.size() && r < runs.size(); ++r) {
    parts.push_back(fmt::format("{} {} steps, {} goals {}", runs[r].policy, checks[r].steps,
                                checks[r].goals,
                                checks[r].ok() ? "OK"
                                               : fmt::format("{} VIOLATIONS",
                                                             checks[r].violations.size())));
  }
  return fmt::format("execution check (every step possible in the world it changed): {}\n",
                     fmt::join(parts, "; "));
}

std::string format_planning_table(const Planning& planned,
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
      "planning: {} task(s) from PDDL ({}), {} thread(s), {:.3f} s wall, {} not planned; planned "
      "at release (simulation waited {:.3f} s), planning latency {}\n",
      planned.tasks.size(), input.planner.config, planned.threads, planned.wall_seconds,
      planned.failed(), planned.waited_seconds, planned.latency.describe());
  text += table.format();
  for (const PlannedTask& t : planned.tasks) {
    if (!t.ok)
      text +=
          fmt::format("task {} not planned ({}): {}\n", t.task_id, to_string(t.failure), t.error);
  }
  return text;
}

nlohmann::ordered_json planning_json(const Planning& planned) {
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
                                   {"offer_delay", t.ok ? planned.latency.delay(t) : 0.0},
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
          {"waited_seconds", planned.waited_seconds},
          {"latency", planned.latency.describe()},
          {"failed", planned.failed()},
          {"tasks", std::move(tasks)}};
}

// The exit code when nothing is left to dispatch: that of the first task's failure.
int failure_code(const Planning& planned) {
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

// --planning-latency: none, measured (with the scenario's scale) or minutes.
dispatcher::PlanningLatency parse_latency(const std::string& text,
                                          dispatcher::PlanningLatency scenario) {
  using Kind = dispatcher::PlanningLatency::Kind;
  if (text == "none") {
    scenario.kind = Kind::kNone;
    return scenario;
  }
  if (text == "measured") {
    scenario.kind = Kind::kMeasured;
    return scenario;
  }
  std::size_t used = 0;
  double minutes = -1;
  try {
    minutes = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(minutes >= 0) || !std::isfinite(minutes)) {
    throw planner::InputError(
        {}, "fleetplan run: --planning-latency must be none, measured or minutes >= 0, got '" +
                text + "'");
  }
  scenario.kind = Kind::kFixed;
  scenario.minutes = minutes;
  return scenario;
}

}  // namespace

int run_run(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string scenario_file, gantt_file, policy, latency;
  int threads = -1;
  options.add_options()("scenario", po::value(&scenario_file)->required(), "scenario file (YAML)")(
      "policy", po::value(&policy),
      "one allocation policy (auction, auction-paper, greedy, optimal-round); default: all, side "
      "by side")("gantt", po::value(&gantt_file), "write the Gantt chart(s) to this SVG file")(
      "json", "print one JSON object (the report plus `planning`) instead of the tables")(
      "planning-latency", po::value(&latency),
      "when planned actions are offered: none, measured or minutes after the release (default: "
      "the scenario's pddl.planning_latency, else none)")(
      "threads", po::value(&threads),
      "plan this many tasks at once (default: the scenario's pddl.planner.threads, else one "
      "per core)");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  po::variables_map vm;
  if (parse_command_line(cmd,
                         "SCENARIO [--policy P] [--gantt F.svg] [--json] [--threads N] "
                         "[--planning-latency none|measured|MIN]",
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

  dispatcher::PlanningScenario input = dispatcher::read_planning_scenario_file(scenario_file);
  if (!latency.empty()) input.latency = parse_latency(latency, input.latency);
  // The search's progress lines are noise beside ten small tasks: shown with --verbose only.
  const auto level = spdlog::get_level();
  if (!vm.count("verbose")) spdlog::set_level(std::max(level, spdlog::level::warn));
  const auto t0 = std::chrono::steady_clock::now();
  dispatcher::ReleasePlanner planner(
      input.scenario, input.requests, input.mapping,
      {threads >= 0 ? threads : input.planner_threads, input.latency, world_of(input)});
  // Every policy runs on the same plans: each task is planned once, when first released.
  std::vector<dispatcher::SimulationResult> runs;
  for (const std::string& p : policies) {
    dispatcher::SimulationOptions sim_options;
    sim_options.policy = p;
    sim_options.log_rounds = vm.count("verbose") > 0;
    sim_options.task_source = planner.source();
    sim_options.replan = planner.replanner();
    runs.push_back(dispatcher::simulate(input.scenario, sim_options));
  }
  Planning planned;
  planned.tasks = planner.results();
  planned.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  planned.threads = planner.threads();
  planned.waited_seconds = planner.waited_seconds();
  planned.latency = planner.latency();
  spdlog::set_level(level);
  // The scenario as dispatched, with the planned graphs: for the invariants and the reports.
  const dispatcher::Scenario scenario = planner.planned_scenario(input.scenario);

  const bool json = vm.count("json") > 0;
  if (!json && !planned.tasks.empty()) std::cout << format_planning_table(planned, input) << "\n";
  if (planned.failed() > 0 && planned.failed() == static_cast<int>(scenario.tasks.size())) {
    spdlog::error("no task could be planned: nothing to dispatch");
    return failure_code(planned);
  }
  bool violated = false;
  // The execution check (docs/world.md): each run's steps replayed on the world they changed.
  std::vector<dispatcher::WorldTask> worlds;
  if (planner.has_world()) worlds = planner.world_tasks(input.scenario);
  std::vector<dispatcher::ExecutionReport> checks;
  std::vector<nlohmann::json> orderings;  // per run: its orderings across tasks
  for (int r = 0; r < static_cast<int>(runs.size()); ++r) {
    const dispatcher::SimulationResult& run = runs[r];
    const dispatcher::Scenario dispatched = planner.planned_scenario(input.scenario, r);
    orderings.push_back(nlohmann::json::array());
    for (const dispatcher::Task& task : dispatched.tasks) {
      for (const dispatcher::TaskDependency& d : task.after) {
        const bool completion = d.action == dispatcher::TaskDependency::kTaskCompletion;
        orderings.back().push_back({{"before_task", d.before_task},
                                    {"before_action", d.before_action},
                                    {"task", task.id},
                                    {"action", completion ? std::string("(completion)")
                                                          : task.graph.actions[d.action].name}});
      }
    }
    for (const auto& v : dispatcher::check_invariants(dispatched, run)) {
      spdlog::error("invariant violated ({}): {}", run.policy, v);
      violated = true;
    }
    if (worlds.empty()) continue;
    checks.push_back(dispatcher::check_execution(dispatched, worlds, run));
    for (const auto& v : checks.back().violations) {
      spdlog::error("execution check failed ({}): {}", run.policy, v);
      violated = true;
    }
  }
  if (json) {
    auto report = dispatcher::report_json(scenario, runs);
    // A task not planned is in every run's outcomes, with its reason.
    for (std::size_t r = 0; r < runs.size(); ++r) {
      for (std::size_t t = 0; t < runs[r].tasks.size(); ++t) {
        if (!runs[r].tasks[t].reason.empty())
          report["policies"][r]["tasks"][t]["reason"] = runs[r].tasks[t].reason;
      }
    }
    report["planning"] = planning_json(planned);
    report["planning"]["replanned_at_release"] = planner.replanned();
    for (std::size_t r = 0; r < checks.size(); ++r) {
      report["policies"][r]["execution_check"] = {{"steps", checks[r].steps},
                                                  {"goals", checks[r].goals},
                                                  {"violations", checks[r].violations}};
      report["policies"][r]["orderings_across_tasks"] = orderings[r];
    }
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << dispatcher::format_metrics_table(scenario, runs);
    if (const std::string changes = dispatcher::format_wait_changes(runs); !changes.empty()) {
      std::cout << "\n" << changes;
    }
    if (!checks.empty()) std::cout << format_execution_checks(runs, checks);
  }
  if (!gantt_file.empty()) {
    dispatcher::write_gantt_svg(gantt_file, scenario, runs);
    spdlog::info("Gantt chart written to {}", std::filesystem::absolute(gantt_file).string());
  }
  return violated ? static_cast<int>(planner::ExitCode::kInternalError) : 0;
}

}  // namespace fleetplan::app
