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
#include "workload.h"

namespace po = boost::program_options;
using namespace fleetplan::dispatcher;
using fleetplan::dispatcher::bench::WorkloadFamily;

namespace {

constexpr double kTolerance = 1e-9;          // relative, for "no worse"
constexpr std::size_t kViolationsShown = 5;  // per run; the count is always complete
const std::string kReference = "auction";    // the policy whose win rates are reported

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// One simulated run: a seed of a family under a policy.
struct Run {
  std::uint64_t seed = 0;
  std::string policy;
  int robots = 0;
  int tasks = 0;
  int tasks_done = 0;
  double total_wait = 0;
  double mean_completion = 0;    // over done tasks (Metrics::mean_completion)
  double summed_completion = 0;  // sum over done tasks of completion - release
  double summed_bound = 0;       // sum over the same tasks of their lower bounds
  int deadline_misses = 0;
  double makespan = 0;
  double mean_response = 0;
  double emergency_response = 0;
  int actions_not_done = 0;
  double cpu_seconds = 0;
  std::vector<std::string> violations;
  std::vector<std::string> not_done;  // "task: reason" of the first actions not done
  // Mean completion / mean lower bound over the done tasks; -1 when none is done.
  double bound_ratio() const { return summed_bound > 0 ? summed_completion / summed_bound : -1; }
  // Small instances (kOptimumRobots, kOptimumTasks, no emergencies): the clairvoyant optimum of
  // the seed's scenario (bench/optimum), the same for every policy; -1 when not computed.
  // optimum_mean: robots may set off towards a task before its release (they know it is
  // coming); online_optimum_mean: only once it is released, as any dispatcher's robots.
  double optimum_mean = -1;
  double online_optimum_mean = -1;
  bool optimum_proven = false;
  // Mean completion / that optimum's, when every task was done; -1 otherwise.
  double optimum_ratio(bool online = false) const {
    const double optimum = online ? online_optimum_mean : optimum_mean;
    return optimum > 0 && tasks_done == tasks ? mean_completion / optimum : -1;
  }
};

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

// A metric the win rates compare.
struct MetricSpec {
  std::string key;
  std::string heading;
  bool higher_is_better = false;
  double (*get)(const Run&) = nullptr;
};

const std::vector<MetricSpec>& win_metrics() {
  static const std::vector<MetricSpec> metrics{
      {"tasks_done", "done", true, [](const Run& r) { return double(r.tasks_done); }},
      {"total_wait", "wait", false, [](const Run& r) { return r.total_wait; }},
      {"mean_completion", "mean compl", false, [](const Run& r) { return r.mean_completion; }},
      {"summed_completion", "sum compl", false, [](const Run& r) { return r.summed_completion; }},
      {"deadline_misses", "misses", false, [](const Run& r) { return double(r.deadline_misses); }},
      {"makespan", "makespan", false, [](const Run& r) { return r.makespan; }},
  };
  return metrics;
}

bool no_worse(double ours, double theirs, bool higher_is_better) {
  const double slack = kTolerance * std::max(std::abs(ours), std::abs(theirs));
  return higher_is_better ? ours >= theirs - slack : ours <= theirs + slack;
}

// All runs of one family: runs[seed index][policy index].
struct FamilyResult {
  WorkloadFamily family;
  std::vector<std::vector<Run>> runs;
  std::vector<std::string> infeasible;  // generator bugs: tasks no robot can do
  double wall_seconds = 0;
};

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

// Per policy, over the seeds.
struct Aggregate {
  std::string policy;
  int seeds = 0;
  long tasks_done = 0;
  long tasks_total = 0;
  int seeds_all_done = 0;
  double total_wait = 0;       // means over seeds from here on
  double mean_completion = 0;  // over the seeds with a done task, as bound_ratio
  double summed_completion = 0;
  double deadline_misses = 0;
  double makespan = 0;
  double bound_ratio = 0;  // over the seeds with a done task
  int violations = 0;      // summed
  double cpu_seconds = 0;  // summed
};

Aggregate aggregate(const FamilyResult& result, std::size_t p) {
  Aggregate a;
  int done_seeds = 0;
  for (const std::vector<Run>& runs : result.runs) {
    const Run& r = runs[p];
    a.policy = r.policy;
    ++a.seeds;
    a.tasks_done += r.tasks_done;
    a.tasks_total += r.tasks;
    a.seeds_all_done += r.tasks_done == r.tasks;
    a.total_wait += r.total_wait;
    a.summed_completion += r.summed_completion;
    a.deadline_misses += r.deadline_misses;
    a.makespan += r.makespan;
    if (r.tasks_done > 0) {
      a.mean_completion += r.mean_completion;
      a.bound_ratio += r.bound_ratio();
      ++done_seeds;
    }
    a.violations += static_cast<int>(r.violations.size());
    a.cpu_seconds += r.cpu_seconds;
  }
  if (a.seeds > 0) {
    for (double* v : {&a.total_wait, &a.summed_completion, &a.deadline_misses, &a.makespan}) {
      *v /= a.seeds;
    }
  }
  a.mean_completion = done_seeds > 0 ? a.mean_completion / done_seeds : -1;
  a.bound_ratio = done_seeds > 0 ? a.bound_ratio / done_seeds : -1;
  return a;
}

// Fraction of seeds where the reference policy is no worse than policy `other` on `metric`.
double win_rate(const FamilyResult& result, std::size_t reference, std::size_t other,
                const MetricSpec& metric) {
  if (result.runs.empty()) return -1;
  int wins = 0;
  for (const std::vector<Run>& runs : result.runs) {
    wins += no_worse(metric.get(runs[reference]), metric.get(runs[other]), metric.higher_is_better);
  }
  return static_cast<double>(wins) / static_cast<double>(result.runs.size());
}

std::string rate(double v) {
  return v < 0 ? "-" : fmt::format("{:.2f}", v);
}

int policy_index(const std::vector<std::string>& policies, const std::string& name) {
  const auto it = std::find(policies.begin(), policies.end(), name);
  return it == policies.end() ? -1 : static_cast<int>(it - policies.begin());
}

// Median and 90th percentile of a policy's mean completion / the clairvoyant optimum, over the
// seeds that have one (and where the policy did every task).
std::vector<double> optimum_ratios(const FamilyResult& result, std::size_t p, bool online) {
  std::vector<double> ratios;
  for (const std::vector<Run>& runs : result.runs) {
    if (p < runs.size() && runs[p].optimum_ratio(online) > 0) {
      ratios.push_back(runs[p].optimum_ratio(online));
    }
  }
  std::sort(ratios.begin(), ratios.end());
  return ratios;
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return -1;
  return sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5)];
}

void print_optimum(const FamilyResult& result, const std::vector<std::string>& policies) {
  int with = 0, proven = 0;
  for (const std::vector<Run>& runs : result.runs) {
    if (runs.empty() || runs[0].optimum_mean < 0) continue;
    ++with;
    proven += runs[0].optimum_proven;
  }
  if (with == 0) return;
  fmt::print(
      "mean completion / clairvoyant optimum ({} seeds, {} proven optimal); robots may travel\n"
      "towards a task before its release | only after it (as online robots):\n",
      with, proven);
  for (std::size_t p = 0; p < policies.size(); ++p) {
    const std::vector<double> ratios = optimum_ratios(result, p, false);
    const std::vector<double> online = optimum_ratios(result, p, true);
    fmt::print("  {:<24} median {:>6}  p90 {:>6} | median {:>6}  p90 {:>6}  ({} seeds)\n",
               policies[p], fleetplan::bench::num(quantile(ratios, 0.5), 3),
               fleetplan::bench::num(quantile(ratios, 0.9), 3),
               fleetplan::bench::num(quantile(online, 0.5), 3),
               fleetplan::bench::num(quantile(online, 0.9), 3), ratios.size());
  }
}

void print_family(const FamilyResult& result, const std::vector<std::string>& policies) {
  const WorkloadFamily& f = result.family;
  fmt::print("\n== {}: {} ({} seeds, {:.1f} s)\n", f.name, f.description, result.runs.size(),
             result.wall_seconds);
  fmt::print("{:<14} {:>17} {:>9} {:>10} {:>10} {:>7} {:>9} {:>8} {:>5} {:>7}\n", "policy",
             "tasks done", "wait", "mean compl", "sum compl", "misses", "makespan", "compl/LB",
             "viol", "cpu s");
  for (std::size_t p = 0; p < policies.size(); ++p) {
    const Aggregate a = aggregate(result, p);
    const double percent =
        a.tasks_total > 0 ? 100.0 * static_cast<double>(a.tasks_done) / a.tasks_total : 0;
    fmt::print("{:<14} {:>17} {:>9.1f} {:>10} {:>10.1f} {:>7.2f} {:>9.1f} {:>8} {:>5} {:>7.1f}\n",
               a.policy, fmt::format("{}/{} {:.1f}%", a.tasks_done, a.tasks_total, percent),
               a.total_wait, fleetplan::bench::num(a.mean_completion, 2), a.summed_completion,
               a.deadline_misses, a.makespan, fleetplan::bench::num(a.bound_ratio, 2), a.violations,
               a.cpu_seconds);
  }
  print_optimum(result, policies);
  const int reference = policy_index(policies, kReference);
  if (reference < 0 || policies.size() < 2) return;
  std::string heading = fmt::format("{:<26}", kReference + " no worse than");
  for (const MetricSpec& m : win_metrics()) heading += fmt::format(" {:>10}", m.heading);
  fmt::print("{}\n", heading);
  for (std::size_t p = 0; p < policies.size(); ++p) {
    if (static_cast<int>(p) == reference) continue;
    std::string line = fmt::format("{:<26}", policies[p]);
    for (const MetricSpec& m : win_metrics()) {
      line += fmt::format(" {:>10}", rate(win_rate(result, reference, p, m)));
    }
    fmt::print("{}\n", line);
  }
}

// Whether policy p left a task undone on some seed.
bool left_tasks(const FamilyResult& result, std::size_t p) {
  return std::any_of(result.runs.begin(), result.runs.end(), [&](const std::vector<Run>& runs) {
    return runs[p].tasks_done < runs[p].tasks;
  });
}

// The summary's metrics: wait, mean completion, misses.
std::vector<const MetricSpec*> summary_metrics() {
  std::vector<const MetricSpec*> out;
  for (const MetricSpec& m : win_metrics()) {
    if (m.key == "total_wait" || m.key == "mean_completion" || m.key == "deadline_misses") {
      out.push_back(&m);
    }
  }
  return out;
}

void print_summary(const std::vector<FamilyResult>& results,
                   const std::vector<std::string>& policies) {
  const int reference = policy_index(policies, kReference);
  if (reference < 0) return;
  const std::vector<std::string> others{"greedy", "auction-paper"};
  fmt::print("\n== summary: win rates of {} (no worse, fraction of seeds)\n", kReference);
  std::string heading = fmt::format("{:<17}", "");
  for (const std::string& other : others) heading += fmt::format(" | {:<26}", "vs " + other);
  fmt::print("{} | {}\n", heading, kReference);
  heading = fmt::format("{:<17}", "family");
  for (std::size_t o = 0; o < others.size(); ++o) {
    heading += " |";
    for (const MetricSpec* m : summary_metrics()) heading += fmt::format(" {:>8}", m->heading);
  }
  fmt::print("{} | all done\n", heading);
  bool footnote = false;
  for (const FamilyResult& result : results) {
    std::string line = fmt::format("{:<17}", result.family.name);
    for (const std::string& other : others) {
      const int o = policy_index(policies, other);
      line += " |";
      for (const MetricSpec* m : summary_metrics()) {
        std::string cell = o < 0 ? "-" : rate(win_rate(result, reference, o, *m));
        if (o >= 0 && m->key == "mean_completion" && left_tasks(result, o)) {
          cell += "*";
          footnote = true;
        }
        line += fmt::format(" {:>8}", cell);
      }
    }
    const Aggregate a = aggregate(result, reference);
    const std::string all_done =
        a.seeds_all_done == a.seeds
            ? "yes"
            : fmt::format("no ({}/{} seeds)", a.seeds - a.seeds_all_done, a.seeds);
    fmt::print("{} | {}\n", line, all_done);
  }
  if (footnote) {
    fmt::print(
        "* the other policy left tasks undone on some seed: its mean completion is over the tasks "
        "it did\n");
  }
}

nlohmann::json family_json(const FamilyResult& result, const std::vector<std::string>& policies) {
  using nlohmann::json;
  const WorkloadFamily& f = result.family;
  json family{{"name", f.name},
              {"description", f.description},
              {"robots", {f.robots_min, f.robots_max}},
              {"tasks_per_robot", {f.tasks_per_robot.min, f.tasks_per_robot.max}},
              {"load", f.load},
              {"emergency_fraction", f.emergency_fraction},
              {"deadline", f.deadline ? json{f.deadline->min, f.deadline->max} : json()},
              {"side", f.side},
              {"road_map", f.road_map},
              {"wall_seconds", result.wall_seconds},
              {"infeasible", result.infeasible}};
  json runs = json::array();
  for (const std::vector<Run>& seed_runs : result.runs) {
    for (const Run& r : seed_runs) {
      runs.push_back({{"seed", r.seed},
                      {"policy", r.policy},
                      {"robots", r.robots},
                      {"tasks", r.tasks},
                      {"tasks_done", r.tasks_done},
                      {"total_wait", r.total_wait},
                      {"mean_completion", r.mean_completion},
                      {"summed_completion", r.summed_completion},
                      {"summed_lower_bound", r.summed_bound},
                      {"completion_over_bound", r.bound_ratio()},
                      {"deadline_misses", r.deadline_misses},
                      {"makespan", r.makespan},
                      {"mean_response", r.mean_response},
                      {"emergency_response", r.emergency_response},
                      {"actions_not_done", r.actions_not_done},
                      {"not_done_first", r.not_done},
                      {"cpu_seconds", r.cpu_seconds},
                      {"optimum_mean_completion", r.optimum_mean},
                      {"no_travel_before_release_optimum_mean_completion", r.online_optimum_mean},
                      {"optimum_proven", r.optimum_proven},
                      {"completion_over_optimum", r.optimum_ratio()},
                      {"completion_over_no_travel_before_release_optimum", r.optimum_ratio(true)},
                      {"violations", r.violations}});
    }
  }
  family["runs"] = std::move(runs);
  json table = json::array();
  for (std::size_t p = 0; p < policies.size(); ++p) {
    const Aggregate a = aggregate(result, p);
    table.push_back({{"policy", a.policy},
                     {"seeds", a.seeds},
                     {"tasks_done", a.tasks_done},
                     {"tasks_total", a.tasks_total},
                     {"seeds_all_done", a.seeds_all_done},
                     {"total_wait", a.total_wait},
                     {"mean_completion", a.mean_completion},
                     {"summed_completion", a.summed_completion},
                     {"deadline_misses", a.deadline_misses},
                     {"makespan", a.makespan},
                     {"completion_over_bound", a.bound_ratio},
                     {"violations", a.violations},
                     {"cpu_seconds", a.cpu_seconds}});
  }
  family["table"] = std::move(table);
  const int reference = policy_index(policies, kReference);
  json wins = json::object();
  for (std::size_t p = 0; reference >= 0 && p < policies.size(); ++p) {
    if (static_cast<int>(p) == reference) continue;
    json against = json::object();
    for (const MetricSpec& m : win_metrics()) {
      against[m.key] = win_rate(result, reference, p, m);
    }
    wins[policies[p]] = std::move(against);
  }
  family["win_rates_of_" + kReference] = std::move(wins);
  return family;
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
    print_family(results.back(), policies);
    std::cout.flush();
    for (const std::vector<Run>& runs : results.back().runs) {
      for (const Run& run : runs) failed |= !run.violations.empty();
    }
    failed |= !results.back().infeasible.empty();
  }
  print_summary(results, policies);

  if (!json_file.empty()) {
    nlohmann::json out{{"seeds", seeds}, {"first_seed", first_seed}, {"policies", policies}};
    nlohmann::json list = nlohmann::json::array();
    for (const FamilyResult& result : results) list.push_back(family_json(result, policies));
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
