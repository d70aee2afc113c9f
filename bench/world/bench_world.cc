// bench_world: random multi-task world scenarios (world_workload.h) planned from their world
// and run under every policy, each run checked by the invariants and the execution check
// (docs/world.md). A line per scenario, then a table; --json writes every scenario's figures.
// With --scenario FILE (repeatable): the bundled planning scenarios instead, each run with
// --seeds seeds and every capability failing with --failure-probability - the replanning
// latency on each bundled robot domain, a line per scenario file.
//
// Decisions:
// - A violation (invariant or execution check) or a task neither done nor reported with a
//   reason is a bug: it is printed and makes the exit code 1.
// - The planning figures are wall times of the plan instances (each goal task planned ahead,
//   and again at its release when the world was not the predicted one); quoted as medians.
#include <fmt/format.h>
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "bench/common/command_line.h"
#include "bench/common/statistics.h"
#include "bench/world/world_workload.h"
#include "dispatcher/io/planning_scenario.h"

namespace po = boost::program_options;
using namespace fleetplan::bench;

namespace {

// The bundled scenarios: per file, `seeds` runs (its seed replaced) with every capability of the
// fleet failing with probability p; a line per file. Returns the violations.
int run_bundled(const std::vector<std::string>& files, int seeds, int first_seed, double p,
                const std::string& json_file) {
  using namespace fleetplan::dispatcher;
  std::cout << fmt::format("{:<28} {:>5} {:>6} {:>6} {:>8} {:>8} {:>7} {:>9} {:>9} {:>9} {:>5}\n",
                           "scenario", "runs", "tasks", "done", "failures", "replans",
                           "recov.", "median ms", "p90 ms", "max ms", "viol.");
  int violations = 0;
  nlohmann::json out = nlohmann::json::array();
  std::vector<double> all;
  for (const std::string& file : files) {
    int runs = 0, tasks = 0, done = 0, failures = 0, replans = 0, recovered = 0, bad = 0;
    std::vector<double> latency;
    for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
      PlanningScenario input = read_planning_scenario_file(file);
      input.scenario.seed = static_cast<std::uint64_t>(seed);
      if (p > 0) fail_every_capability(input.scenario, p);
      const WorldOutcome outcome = run_world_scenario(input);
      for (const WorldRun& run : outcome.runs) {
        ++runs;
        tasks += run.tasks;
        done += run.done;
        failures += run.failures;
        replans += run.replans;
        recovered += run.recovered;
        bad += static_cast<int>(run.violations.size()) + run.unexplained;
        for (const std::string& v : run.violations) {
          std::cerr << fmt::format("{} seed {} {}: {}\n", file, seed, run.policy, v);
        }
      }
      latency.insert(latency.end(), outcome.failure_replan_seconds.begin(),
                     outcome.failure_replan_seconds.end());
    }
    violations += bad;
    all.insert(all.end(), latency.begin(), latency.end());
    const std::string name = std::filesystem::path(file).filename().string();
    std::cout << fmt::format(
        "{:<28} {:>5} {:>6} {:>6} {:>8} {:>8} {:>7} {:>9.2f} {:>9.2f} {:>9.2f} {:>5}\n", name,
        runs, tasks, done, failures, replans, recovered, 1e3 * quantile(latency, 0.5),
        1e3 * quantile(latency, 0.9), 1e3 * quantile(latency, 1.0), bad);
    out.push_back({{"scenario", name}, {"runs", runs}, {"tasks", tasks}, {"done", done},
                   {"failures", failures}, {"replans", replans}, {"recovered", recovered},
                   {"replan_ms_median", 1e3 * quantile(latency, 0.5)},
                   {"replan_ms_p90", 1e3 * quantile(latency, 0.9)},
                   {"replan_ms_max", 1e3 * quantile(latency, 1.0)}, {"violations", bad}});
  }
  std::cout << fmt::format("\nafter a failure: {} plans made again, median {:.2f} ms, p90 {:.2f} ms "
                           "(the failed step to the new action graph); violations {}\n",
                           all.size(), 1e3 * quantile(all, 0.5), 1e3 * quantile(all, 0.9),
                           violations);
  if (!json_file.empty()) {
    std::ofstream(json_file) << nlohmann::json{{"bundled", out}, {"violations", violations}}.dump(1)
                             << "\n";
  }
  return violations;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 200;
  int first_seed = 1;
  std::string domain = std::string(FLEETPLAN_SOURCE_DIR) + "/domains/hospital/domain.pddl";
  std::string json_file;
  WorldWorkloadOptions workload;
  po::options_description options("bench_world options");
  options.add_options()("help,h", "this help")(
      "seeds", po::value(&seeds)->default_value(seeds), "scenarios")(
      "first-seed", po::value(&first_seed)->default_value(first_seed), "the first seed")(
      "domain", po::value(&domain)->default_value(domain), "the hospital domain file")(
      "json", po::value(&json_file), "write every scenario's figures to this file")(
      "arm-probability", po::value(&workload.arm_probability)->default_value(workload.arm_probability),
      "that a ward has an arm (without one, its items cannot be loaded)")(
      "two-item-goals", po::value(&workload.two_item_goals)->default_value(workload.two_item_goals),
      "share of tasks delivering two items (one arm placeholder loads both: where the items lie "
      "apart, no fixed arm can, and the task is reported)")(
      "failure-probability",
      po::value(&workload.failure_probability)->default_value(workload.failure_probability),
      "that an execution fails (pick and move): its goal task is planned again")(
      "quiet", "no line per scenario")(
      "scenario", po::value<std::vector<std::string>>()->composing(),
      "a bundled planning scenario (repeatable): run it --seeds times instead of the random "
      "ones, every capability failing with --failure-probability");
  po::variables_map vm;
  if (const int code = parse_command_line(argc, argv, options, "bench_world", vm); code >= 0) {
    return code;
  }
  spdlog::set_level(spdlog::level::warn);  // the searches' progress lines
  if (vm.count("scenario")) {
    spdlog::set_level(spdlog::level::err);  // "not planned" of tasks that can no longer be done
    return run_bundled(vm["scenario"].as<std::vector<std::string>>(), seeds, first_seed,
                       workload.failure_probability, json_file) > 0
               ? 1
               : 0;
  }
  const std::filesystem::path domain_path = std::filesystem::absolute(domain);
  const std::string scenario_file = (domain_path.parent_path() / "random-world.yaml").string();

  const auto t0 = std::chrono::steady_clock::now();
  int tasks = 0, done = 0, reported = 0, unexplained = 0, steps = 0, goals = 0, orderings = 0;
  int replanned = 0, violations = 0, runs = 0;
  std::vector<double> planning, releases, replans, after_failures;
  int failures = 0, failure_replans = 0, recovered = 0;
  nlohmann::json out = nlohmann::json::array();
  for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
    const std::string text =
        make_world_scenario(static_cast<std::uint64_t>(seed), domain_path.filename().string(),
                            workload);
    const WorldOutcome outcome = run_world_scenario(text, scenario_file);
    int seed_violations = 0, seed_steps = 0, seed_orderings = 0;
    nlohmann::json policies = nlohmann::json::array();
    for (const WorldRun& run : outcome.runs) {
      ++runs;
      tasks += run.tasks;
      done += run.done;
      reported += run.reported;
      unexplained += run.unexplained;
      steps += run.steps;
      goals += run.goals;
      orderings += run.dependencies;
      seed_steps += run.steps;
      seed_orderings += run.dependencies;
      seed_violations += static_cast<int>(run.violations.size()) + run.unexplained;
      for (const std::string& v : run.violations) {
        std::cerr << fmt::format("seed {} {}: {}\n", seed, run.policy, v);
      }
      policies.push_back({{"policy", run.policy}, {"tasks", run.tasks}, {"done", run.done},
                          {"reported", run.reported}, {"unexplained", run.unexplained},
                          {"steps", run.steps}, {"goals", run.goals},
                          {"orderings", run.dependencies}, {"violations", run.violations}});
    }
    violations += seed_violations;
    replanned += outcome.replanned;
    planning.insert(planning.end(), outcome.task_planning_seconds.begin(),
                    outcome.task_planning_seconds.end());
    releases.insert(releases.end(), outcome.release_seconds.begin(), outcome.release_seconds.end());
    replans.insert(replans.end(), outcome.replan_seconds.begin(), outcome.replan_seconds.end());
    after_failures.insert(after_failures.end(), outcome.failure_replan_seconds.begin(),
                          outcome.failure_replan_seconds.end());
    for (const WorldRun& run : outcome.runs) {
      failures += run.failures;
      failure_replans += run.replans;
      recovered += run.recovered;
    }
    out.push_back({{"seed", seed}, {"replanned", outcome.replanned},
                   {"planning_seconds", outcome.planning_seconds}, {"policies", policies}});
    if (!vm.count("quiet")) {
      std::cout << fmt::format(
          "seed {:3}: {:2} tasks, {:3} steps replayed, {:2} orderings across tasks, {} planned "
          "again, {} violations\n",
          seed, outcome.runs.empty() ? 0 : outcome.runs[0].tasks, seed_steps, seed_orderings,
          outcome.replanned, seed_violations);
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << fmt::format(
      "\n== bench_world: {} scenarios x {} policies = {} runs, {:.1f} s wall\n"
      "tasks            {:6}  done {} ({:.1f}%), reported with a reason {}, unexplained {}\n"
      "steps replayed   {:6}  goals checked {}\n"
      "orderings        {:6}  across tasks (Task::after), over all runs\n"
      "planned again    {:6}  goal tasks, at their release (the world was not the predicted one)\n"
      "plan instances   {:6}  median {:.2f} ms, p90 {:.2f} ms, max {:.2f} ms (planned ahead)\n"
      "at a release     {:6}  median {:.2f} ms, p90 {:.2f} ms (prediction held: projection "
      "compared, orderings found)\n"
      "planned again    {:6}  median {:.2f} ms, p90 {:.2f} ms, max {:.2f} ms (projection, plan "
      "instance, orderings)\n"
      "failures         {:6}  actions failed; {} tasks planned again after them, {} tasks "
      "recovered\n"
      "after a failure  {:6}  median {:.2f} ms, p90 {:.2f} ms, max {:.2f} ms (the failed step to "
      "the new graph)\n"
      "violations       {:6}\n",
      seeds, runs / std::max(1, seeds), runs, wall, tasks, done,
      100.0 * done / std::max(1, tasks), reported, unexplained, steps, goals, orderings, replanned,
      planning.size(), 1e3 * quantile(planning, 0.5), 1e3 * quantile(planning, 0.9),
      1e3 * quantile(planning, 1.0), releases.size(), 1e3 * quantile(releases, 0.5),
      1e3 * quantile(releases, 0.9), replans.size(), 1e3 * quantile(replans, 0.5),
      1e3 * quantile(replans, 0.9), 1e3 * quantile(replans, 1.0), failures, failure_replans,
      recovered, after_failures.size(), 1e3 * quantile(after_failures, 0.5),
      1e3 * quantile(after_failures, 0.9), 1e3 * quantile(after_failures, 1.0), violations);
  if (!json_file.empty()) {
    std::ofstream file(json_file);
    file << nlohmann::json{{"scenarios", out},
                           {"violations", violations},
                           {"wall_seconds", wall}}
                .dump(1)
         << "\n";
  }
  return violations > 0 ? 1 : 0;
}
