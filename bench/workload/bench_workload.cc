// bench_workload: the allocation policies on random dynamic workloads (README.md here).
//
// For each family of workload.h and each seed: one scenario, simulated under each policy
// (taken by name from policy_names(), so a new policy joins without a change here), the
// invariants checked on every run, and each task's completion compared with its lower bound
// (lower_bound.h). Per family: a table of the policies' metrics, averaged over the seeds, and
// the win rates of `auction` against every other policy; at the end a summary per family of
// auction against greedy and auction-paper.
//
// Decisions:
// - Seeds run on --jobs threads (simulate() shares nothing between runs); a seed's policies run
//   one after another on its thread, on one scenario. The tables do not depend on --jobs.
// - "No worse" allows a relative tolerance of 1e-9, so that equal figures computed in another
//   order still tie.
// - An invariant violation is printed, counted in the table and makes the exit code 1: it is a
//   simulator bug, not a figure. So is a generated task no robot can do (a generator bug).
// - Time is the thread CPU time of simulate(); the machine is shared, wall time says less.
#include <fmt/format.h>
#include <unistd.h>
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/common/bench_util.h"
#include "bench/common/command_line.h"
#include "bench/optimum/optimum.h"
#include "dispatcher/policies/policy.h"
#include "dispatcher/report/event_log.h"
#include "dispatcher/report/gantt_svg.h"
#include "dispatcher/sim/simulator.h"
#include "lower_bound.h"
#include "runs.h"
#include "tables.h"
#include "workload.h"

namespace po = boost::program_options;
using namespace fleetplan::dispatcher;
using fleetplan::dispatcher::bench::FamilyResult;
using fleetplan::dispatcher::bench::Run;
using fleetplan::dispatcher::bench::WorkloadFamily;

namespace {

constexpr std::size_t kViolationsShown = 5;  // per run; the count is always complete

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Instances this small get the clairvoyant optimum (bench/optimum/optimum.h), searched for at
// most kOptimumSeconds each.
constexpr int kOptimumRobots = 4;
constexpr int kOptimumTasks = 8;
constexpr double kOptimumSeconds = 10;

bool optimum_applies(const Scenario& scenario) {
  return static_cast<int>(scenario.robots.size()) <= kOptimumRobots &&
         static_cast<int>(scenario.tasks.size()) <= kOptimumTasks && scenario.events.empty() &&
         std::none_of(scenario.tasks.begin(), scenario.tasks.end(),
                      [](const Task& t) { return t.is_emergency(); });
}

// What each policy column runs: a policy of policy_names(), or `auction` with other options
// (--auction KEY=VALUE; --ablation adds "auction/-PART" for each part of its value switched off).
using PolicySpecs = std::map<std::string, SimulationOptions>;

Run simulate_one(const Scenario& scenario, const std::vector<double>& bounds,
                 const std::string& policy, const SimulationOptions& options,
                 std::vector<SimulationResult>* kept) {
  Run run;
  run.seed = scenario.seed;
  run.policy = policy;
  run.robots = static_cast<int>(scenario.robots.size());
  run.tasks = static_cast<int>(scenario.tasks.size());
  const double cpu = thread_cpu_seconds();
  SimulationResult result;
  try {
    result = simulate(scenario, options);
  } catch (const std::exception& error) {  // a simulator bug: reported like a violation
    run.violations.push_back(fmt::format("simulate() threw: {}", error.what()));
    return run;
  }
  run.cpu_seconds = thread_cpu_seconds() - cpu;
  run.violations = check_invariants(scenario, result);
  const Metrics& m = result.metrics;
  run.tasks_done = m.tasks_done;
  run.total_wait = m.total_wait;
  run.mean_completion = m.mean_completion;
  run.deadline_misses = m.deadline_misses;
  run.makespan = m.makespan;
  run.mean_response = m.mean_response;
  run.emergency_response = m.emergency_response;
  run.actions_not_done = m.actions_not_done;
  std::map<std::string, std::size_t> index;
  for (std::size_t t = 0; t < scenario.tasks.size(); ++t) index[scenario.tasks[t].id] = t;
  for (const TaskOutcome& task : result.tasks) {
    if (!task.done) continue;
    run.summed_completion += task.completion - task.release;
    run.summed_bound += bounds[index.at(task.id)];
  }
  for (const ActionOutcome& action : result.actions) {
    if (action.done || run.not_done.size() >= kViolationsShown) continue;
    run.not_done.push_back(fmt::format("{}/{}: {}", action.task, action.action, action.reason));
  }
  if (kept != nullptr) {
    result.policy = policy;  // the column's label (an ablation's "auction/-part")
    kept->push_back(std::move(result));
  }
  return run;
}

// --report DIR: a seed's Gantt chart (every policy, one time scale) and event logs, to see why
// one policy did better than another on it.
void write_seed_report(const std::string& directory, const Scenario& scenario,
                       const std::vector<SimulationResult>& results) {
  const std::string stem = fmt::format("{}/{}", directory, scenario.name);
  std::ofstream svg(stem + ".svg");
  svg << render_gantt_svg(scenario, results);
  std::ofstream log(stem + ".jsonl");
  for (const SimulationResult& result : results) write_event_log(log, result);
  if (!svg || !log) fmt::print(stderr, "bench_workload: cannot write {}.svg/.jsonl\n", stem);
}

// Runs every seed of the family under every policy on `jobs` threads.
FamilyResult run_family(const WorkloadFamily& family, std::uint64_t first_seed, int seeds,
                        const std::vector<std::string>& policies, const PolicySpecs& specs,
                        int jobs, bool progress, const std::string& report) {
  FamilyResult out;
  out.family = family;
  out.runs.resize(seeds);
  std::vector<std::vector<std::string>> infeasible_by_seed(seeds);
  std::atomic<int> next{0};
  std::atomic<int> finished{0};
  std::mutex mutex;
  const bool tty = isatty(fileno(stderr)) != 0;
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (int s = next++; s < seeds; s = next++) {
      const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(s);
      const Scenario scenario = bench::make_workload(family, seed);
      std::vector<std::string> infeasible;
      for (const Task& task : scenario.tasks) {
        if (std::string why = bench::infeasibility(scenario, task); !why.empty()) {
          infeasible.push_back(fmt::format("seed {}: {}", seed, why));
        }
      }
      const std::vector<double> bounds = bench::completion_lower_bounds(scenario);
      std::vector<Run> runs;
      std::vector<SimulationResult> kept;
      for (const std::string& policy : policies) {
        runs.push_back(simulate_one(scenario, bounds, policy, specs.at(policy),
                                    report.empty() ? nullptr : &kept));
      }
      if (!report.empty()) write_seed_report(report, scenario, kept);
      if (optimum_applies(scenario)) {
        bench::OptimumOptions limits;
        limits.time_limit_seconds = kOptimumSeconds;
        const bench::OptimumResult optimum = bench::clairvoyant_optimum(scenario, limits);
        limits.travel_before_release = false;
        const bench::OptimumResult online = bench::clairvoyant_optimum(scenario, limits);
        for (Run& run : runs) {
          run.optimum_mean = optimum.mean_completion;
          run.online_optimum_mean = online.mean_completion;
          run.optimum_proven = optimum.proven && online.proven;
        }
      }
      const std::lock_guard<std::mutex> lock(mutex);
      for (const Run& run : runs) {
        for (std::size_t k = 0; k < run.violations.size() && k < kViolationsShown; ++k) {
          fmt::print(stderr, "{}VIOLATION {} seed {} {}: {}\n", tty ? "\n" : "", family.name,
                     run.seed, run.policy, run.violations[k]);
        }
        if (run.violations.size() > kViolationsShown) {
          fmt::print(stderr, "  ... {} violations in all\n", run.violations.size());
        }
      }
      out.runs[s] = std::move(runs);
      infeasible_by_seed[s] = std::move(infeasible);
      const int done = ++finished;
      if (progress && tty) {
        fmt::print(stderr, "\r{}: {}/{} seeds", family.name, done, seeds);
        std::fflush(stderr);
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, std::min(jobs, seeds)); ++j) threads.emplace_back(worker);
  for (std::thread& thread : threads) thread.join();
  for (std::vector<std::string>& why : infeasible_by_seed) {
    out.infeasible.insert(out.infeasible.end(), why.begin(), why.end());
  }
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress) {
    int robots_min = 1 << 30, robots_max = 0, tasks_min = 1 << 30, tasks_max = 0;
    std::vector<double> cpu(policies.size(), 0);
    for (const std::vector<Run>& runs : out.runs) {
      for (std::size_t p = 0; p < runs.size(); ++p) {
        cpu[p] += runs[p].cpu_seconds;
        robots_min = std::min(robots_min, runs[p].robots);
        robots_max = std::max(robots_max, runs[p].robots);
        tasks_min = std::min(tasks_min, runs[p].tasks);
        tasks_max = std::max(tasks_max, runs[p].tasks);
      }
    }
    std::vector<std::string> times;
    for (std::size_t p = 0; p < policies.size(); ++p) {
      times.push_back(fmt::format("{} {:.1f}", policies[p], cpu[p]));
    }
    fmt::print(stderr, "{}{}: {} seeds, {}-{} robots, {}-{} tasks, {:.1f} s wall; cpu s: {}\n",
               tty ? "\r" : "", family.name, seeds, robots_min, robots_max, tasks_min, tasks_max,
               out.wall_seconds, fmt::join(times, ", "));
  }
  for (const std::string& why : out.infeasible) fmt::print(stderr, "INFEASIBLE {}\n", why);
  return out;
}

std::vector<std::string> split_commas(const std::vector<std::string>& values) {
  std::vector<std::string> out;
  for (const std::string& value : values) {
    std::stringstream in(value);
    std::string item;
    while (std::getline(in, item, ',')) {
      if (!item.empty()) out.push_back(item);
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description description("bench_workload options");
  std::vector<std::string> family_names, policies;
  int seeds = 50;
  std::uint64_t first_seed = 1;
  int jobs = 2;
  std::string json_file;
  auto option = description.add_options();
  option("help,h", "this help");
  option("families", po::value(&family_names)->multitoken(),
         "families, comma-separated (default: all; see README.md)");
  option("seeds", po::value(&seeds), "seeds per family (default 50)");
  option("first-seed", po::value(&first_seed), "the first seed (default 1)");
  option("policies", po::value(&policies)->multitoken(),
         "policies, comma-separated (default: all of policy_names())");
  option("jobs", po::value(&jobs), "threads over seeds (default 2)");
  std::vector<std::string> auction_settings;
  option("auction", po::value(&auction_settings)->composing(),
         "KEY=VALUE: a part (on/off) or weight of the auction's value (repeatable)");
  option("ablation", "also run the auction with each part of its value switched off");
  option("json", po::value(&json_file), "write every run's metrics and the tables to this file");
  std::string report;
  option("report", po::value(&report),
         "write each seed's Gantt chart (FAMILY-SEED.svg) and event log (.jsonl) into this folder");
  option("quiet", "no progress lines");
  po::variables_map vm;
  if (const int code =
          fleetplan::bench::parse_command_line(argc, argv, description, "bench_workload", vm);
      code >= 0) {
    return code;
  }
  const bool progress = vm.count("quiet") == 0;
  if (seeds < 1 || jobs < 1) {
    std::cerr << "bench_workload: --seeds and --jobs must be >= 1\n";
    return 2;
  }
  std::vector<WorkloadFamily> families;
  PolicySpecs specs;
  policies = split_commas(policies);
  try {
    if (family_names.empty()) {
      families = bench::workload_families();
    } else {
      for (const std::string& name : split_commas(family_names)) {
        families.push_back(bench::find_workload_family(name));
      }
    }
    if (policies.empty()) policies = policy_names();
    TimedValueOptions auction;
    for (const std::string& setting : auction_settings) {
      const auto equals = setting.find('=');
      if (equals == std::string::npos) {
        throw std::invalid_argument("--auction " + setting + ": expected KEY=VALUE");
      }
      set_timed_value_option(auction, setting.substr(0, equals), setting.substr(equals + 1));
    }
    for (const std::string& policy : policies) {
      make_policy(policy);  // throws for unknown ones
      specs[policy].policy = policy;
      specs[policy].auction = auction;
    }
    if (vm.count("ablation")) {
      for (const auto& [part, options] : timed_value_ablation()) {
        const std::string label = "auction/" + part;
        policies.push_back(label);
        specs[label].policy = "auction";
        specs[label].auction = options;
      }
    }
  } catch (const std::invalid_argument& error) {
    std::cerr << "bench_workload: " << error.what() << "\n";
    return 2;
  }

  if (!report.empty()) std::filesystem::create_directories(report);
  std::vector<FamilyResult> results;
  bool failed = false;
  for (const WorkloadFamily& family : families) {
    results.push_back(
        run_family(family, first_seed, seeds, policies, specs, jobs, progress, report));
    bench::print_family(results.back(), policies);
    std::cout.flush();
    for (const std::vector<Run>& runs : results.back().runs) {
      for (const Run& run : runs) failed |= !run.violations.empty();
    }
    failed |= !results.back().infeasible.empty();
  }
  bench::print_summary(results, policies);

  if (!json_file.empty()) {
    nlohmann::json out{{"seeds", seeds}, {"first_seed", first_seed}, {"policies", policies}};
    nlohmann::json list = nlohmann::json::array();
    for (const FamilyResult& result : results) list.push_back(bench::family_json(result, policies));
    out["families"] = std::move(list);
    std::ofstream file(json_file);
    file << out.dump(1) << "\n";
    if (!file) {
      std::cerr << "bench_workload: cannot write " << json_file << "\n";
      return 2;
    }
  }
  if (failed) std::cerr << "bench_workload: invariant violations or infeasible tasks (above)\n";
  return failed ? 1 : 0;
}
