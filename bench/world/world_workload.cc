#include "bench/world/world_workload.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "dispatcher/pipeline/release_planner.h"
#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/sim/simulator.h"
#include "dispatcher/world/execution_check.h"

namespace fleetplan::bench {

std::string make_world_scenario(std::uint64_t seed, const std::string& domain_path,
                                const WorldWorkloadOptions& o) {
  std::mt19937_64 rng(seed);
  auto uniform_int = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  std::vector<std::string> places{"pharmacy"};
  const int wards = uniform_int(o.places_min, o.places_max);
  for (int w = 1; w <= wards; ++w) places.push_back(fmt::format("ward-{}", w));
  std::vector<std::string> items;
  const int item_count = uniform_int(o.items_min, o.items_max);
  for (int i = 1; i <= item_count; ++i) items.push_back(fmt::format("item-{}", i));

  std::string text = fmt::format(
      "name: random-world-{}\n"
      "description: random deliveries sharing items (bench/world)\n"
      "seed: {}\n"
      "pddl:\n"
      "  domain: {}\n"
      "  planner: {{search: lama-first, time_limit: 30}}\n"
      "  actions:\n"
      "    drive: {{capability: move, location: \"?to\", duration: 0.25}}\n"
      "    load: {{capability: pick, duration: 1}}\n"
      "    unload: {{capability: move, duration: 1}}\n",
      seed, seed, domain_path);
  std::string objects;
  for (const std::string& p : places) objects += p + " ";
  objects += "parked - location";
  for (const std::string& i : items) objects += " " + i;
  objects += " - item";
  std::string init;
  for (const std::string& i : items) {
    init += fmt::format("{}(item-at {} {})", init.empty() ? "" : " ", i,
                        places[uniform_int(0, static_cast<int>(places.size()) - 1)]);
  }
  text += fmt::format("  objects: \"{}\"\n  init: \"{}\"\n", objects, init);
  text += "  placeholder_init:\n    mobile: \"(robot-at {name} parked)\"\n";

  if (o.failure_probability > 0) {
    text += fmt::format("failures: {{pick: {0}, move: {0}}}\n", o.failure_probability);
  }
  text += "locations:\n";
  std::vector<std::pair<double, double>> at;
  for (const std::string& p : places) {
    at.emplace_back(uniform(0, o.side), uniform(0, o.side));
    text += fmt::format("  {}: [{:.2f}, {:.2f}]\n", p, at.back().first, at.back().second);
  }
  text += "robots:\n";
  for (std::size_t p = 0; p < places.size(); ++p) {
    if (p > 0 && uniform(0, 1) >= o.arm_probability) continue;
    text += fmt::format(
        "  - {{name: arm-{}, type: arm, capabilities: {{pick: 0.9}}, position: [{:.2f}, {:.2f}], "
        "speed: 0, reach: 0.5}}\n",
        places[p], at[p].first, at[p].second);
  }
  const int carts = uniform_int(o.carts_min, o.carts_max);
  for (int c = 1; c <= carts; ++c) {
    text += fmt::format(
        "  - {{name: cart{}, type: mobile, capabilities: {{move: 0.9}}, position: [{:.2f}, "
        "{:.2f}], speed: {:.2f}}}\n",
        c, uniform(0, o.side), uniform(0, o.side), uniform(0.8, 1.5));
  }

  const int task_count = uniform_int(o.tasks_min, o.tasks_max);
  std::vector<double> releases;
  for (int t = 0; t < task_count; ++t) releases.push_back(uniform(0, o.release_span));
  std::sort(releases.begin(), releases.end());
  text += "tasks:\n";
  for (int t = 0; t < task_count; ++t) {
    auto delivery = [&](const std::string& item) {
      return fmt::format("(delivered {} {})", item,
                         places[uniform_int(0, static_cast<int>(places.size()) - 1)]);
    };
    const std::string first = items[uniform_int(0, item_count - 1)];
    std::string goal = delivery(first);
    if (item_count > 1 && uniform(0, 1) < o.two_item_goals) {
      std::string second = first;
      while (second == first) second = items[uniform_int(0, item_count - 1)];
      goal = "(and " + goal + " " + delivery(second) + ")";
    }
    text += fmt::format("  - {{id: t{}, release: {:.2f}, goal: \"{}\"}}\n", t, releases[t], goal);
  }
  return text;
}

WorldOutcome run_world_scenario(const std::string& text, const std::string& file_name,
                                int threads) {
  return run_world_scenario(dispatcher::read_planning_scenario(text, file_name), threads);
}

void fail_every_capability(dispatcher::Scenario& scenario, double p) {
  for (const dispatcher::Robot& robot : scenario.robots) {
    for (const auto& [capability, suitability] : robot.capabilities) {
      scenario.failure_probability[capability] = p;
    }
  }
}

WorldOutcome run_world_scenario(const dispatcher::PlanningScenario& input, int threads) {
  using namespace dispatcher;
  ReleasePlanner planner(input.scenario, input.requests, input.mapping,
                         {threads, input.latency, world_of(input)});
  WorldOutcome out;
  std::vector<SimulationResult> results;
  for (const std::string& policy : policy_names()) {
    SimulationOptions options;
    options.policy = policy;
    options.task_source = planner.source();
    options.replan = planner.replanner();
    const auto t0 = std::chrono::steady_clock::now();
    results.push_back(simulate(input.scenario, options));
    WorldRun run;
    run.policy = policy;
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.runs.push_back(run);
  }
  const std::vector<WorldTask> worlds = planner.world_tasks(input.scenario);
  for (int r = 0; r < static_cast<int>(results.size()); ++r) {
    const SimulationResult& result = results[r];
    WorldRun& run = out.runs[r];
    const Scenario dispatched = planner.planned_scenario(input.scenario, r);
    run.violations = check_invariants(dispatched, result);
    const ExecutionReport check = check_execution(dispatched, worlds, result);
    run.violations.insert(run.violations.end(), check.violations.begin(), check.violations.end());
    run.steps = check.steps;
    run.failures = result.metrics.action_failures;
    run.replans = result.metrics.replans;
    run.recovered = result.metrics.tasks_recovered;
    run.goals = check.goals;
    for (const Task& task : dispatched.tasks) run.dependencies += static_cast<int>(task.after.size());
    run.tasks = static_cast<int>(result.tasks.size());
    for (const TaskOutcome& task : result.tasks) {
      if (task.done) {
        ++run.done;
        continue;
      }
      const bool explained =
          !task.reason.empty() ||
          std::any_of(result.actions.begin(), result.actions.end(), [&](const ActionOutcome& a) {
            return a.task == task.id && !a.done && !a.reason.empty();
          });
      ++(explained ? run.reported : run.unexplained);
    }
  }
  out.replanned = planner.replanned();
  out.release_seconds = planner.release_seconds();
  out.replan_seconds = planner.replan_seconds();
  out.failure_replan_seconds = planner.failure_replan_seconds();
  for (const PlannedTask& planned : planner.results()) {
    out.planning_seconds += planned.planning_seconds;
    out.task_planning_seconds.push_back(planned.planning_seconds);
  }
  return out;
}

}  // namespace fleetplan::bench
