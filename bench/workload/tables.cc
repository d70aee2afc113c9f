#include "tables.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>

#include "bench/common/bench_util.h"

namespace fleetplan::dispatcher::bench {
namespace {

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

}  // namespace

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

namespace {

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

}  // namespace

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

}  // namespace fleetplan::dispatcher::bench
