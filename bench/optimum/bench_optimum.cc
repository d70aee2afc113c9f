// bench_optimum: the allocation policies against the clairvoyant optimum (README.md here).
//
// For each fleet size x task count and each seed: one small_instance(), its clairvoyant optimum
// (optimum.h) and a simulation under every policy of policy_names(). Per size: how many
// optima were proven, the search's nodes (median, maximum) and CPU seconds (median, 90th
// percentile, maximum), and per policy the mean over the proven instances of its mean
// completion divided by the optimum's (1.000 = optimal).
//
// Decisions:
// - Time is the process CPU time of the search: the machine is shared, wall time says less.
// - A policy that leaves a task undone on an instance is counted in `undone`, not in its ratio.
// - --no-travel-before-release: the optimum under OptimumOptions::travel_before_release false
//   (still a lower bound of every policy: the simulator's robots never set off before a release).
#include <fmt/format.h>
#include <boost/program_options.hpp>

#include <algorithm>
#include <ctime>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/common/command_line.h"
#include "bench/optimum/optimum.h"
#include "bench/optimum/small_instances.h"
#include "dispatcher/policies/policy.h"
#include "dispatcher/sim/simulator.h"

namespace po = boost::program_options;
using namespace fleetplan::dispatcher;
using namespace fleetplan::dispatcher::bench;

namespace {

double cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::vector<int> parse_list(const std::string& text) {
  std::vector<int> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(std::stoi(item));
  return values;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// The value with 90 % of the values at or below it (nearest rank).
double p90(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t rank = (9 * v.size() + 9) / 10;  // ceil(0.9 n)
  return v[rank - 1];
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("bench_optimum options");
  options.add_options()("help", "this help")(
      "robots", po::value<std::string>()->default_value("2,3,4"), "fleet sizes, comma-separated")(
      "tasks", po::value<std::string>()->default_value("4,6,8"), "task counts, comma-separated")(
      "seeds", po::value<int>()->default_value(20), "instances per size (seeds 1..n)")(
      "road-map", "on the road map (a 4 x 4 grid) instead of the plane")(
      "time-limit", po::value<double>()->default_value(60), "seconds per optimum")(
      "no-travel-before-release",
      "robots set off towards an action only once its task is released (as the simulator's)")(
      "no-policies", "skip the simulations");
  po::variables_map vm;
  if (const int code =
          fleetplan::bench::parse_command_line(argc, argv, options, "bench_optimum", vm);
      code >= 0) {
    return code;
  }
  std::vector<int> fleets;
  std::vector<int> counts;
  try {
    fleets = parse_list(vm["robots"].as<std::string>());
    counts = parse_list(vm["tasks"].as<std::string>());
  } catch (const std::logic_error&) {  // std::stoi: not a number, out of range
    std::cerr << "bench_optimum: --robots and --tasks take comma-separated integers\n";
    return 2;
  }
  const int seeds = vm["seeds"].as<int>();
  if (seeds < 1 || fleets.empty() || counts.empty()) {
    std::cerr << "bench_optimum: --seeds must be >= 1 and --robots, --tasks non-empty\n";
    return 2;
  }
  const bool policies = !vm.count("no-policies");
  OptimumOptions limits;
  limits.time_limit_seconds = vm["time-limit"].as<double>();
  limits.travel_before_release = vm.count("no-travel-before-release") == 0;
  const std::vector<std::string> names = policy_names();

  std::string header =
      fmt::format("{:>6} {:>5} {:>6} {:>12} {:>12} {:>8} {:>8} {:>8}", "robots", "tasks", "proven",
                  "nodes-median", "nodes-max", "s-median", "s-p90", "s-max");
  if (policies) {
    for (const std::string& name : names) header += fmt::format(" {:>13}", name);
    header += fmt::format(" {:>6}", "undone");
  }
  std::cout << header << "\n";
  for (int robots : fleets) {
    for (int tasks : counts) {
      std::vector<double> nodes;
      std::vector<double> seconds;
      int proven = 0;
      int undone = 0;
      std::map<std::string, std::vector<double>> ratios;
      for (int seed = 1; seed <= seeds; ++seed) {
        SmallInstanceOptions instance;
        instance.robots = robots;
        instance.tasks = tasks;
        instance.road_map = vm.count("road-map") > 0;
        instance.seed = static_cast<std::uint64_t>(seed);
        const Scenario scenario = small_instance(instance);
        const double before = cpu_seconds();
        const OptimumResult optimum = clairvoyant_optimum(scenario, limits);
        seconds.push_back(cpu_seconds() - before);
        nodes.push_back(static_cast<double>(optimum.nodes));
        if (!optimum.proven) continue;
        ++proven;
        if (!policies) continue;
        for (const std::string& name : names) {
          SimulationOptions run;
          run.policy = name;
          const SimulationResult result = simulate(scenario, run);
          double sum = 0;
          bool all = true;
          for (const TaskOutcome& task : result.tasks) {
            all = all && task.done;
            sum += task.completion - task.release;
          }
          if (!all) {
            ++undone;
            continue;
          }
          ratios[name].push_back(optimum.sum_completion > 0 ? sum / optimum.sum_completion : 1);
        }
      }
      std::string line = fmt::format(
          "{:>6} {:>5} {:>3}/{:<2} {:>12.0f} {:>12.0f} {:>8.3f} {:>8.3f} {:>8.3f}", robots, tasks,
          proven, seeds, median(nodes), *std::max_element(nodes.begin(), nodes.end()),
          median(seconds), p90(seconds), *std::max_element(seconds.begin(), seconds.end()));
      if (policies) {
        for (const std::string& name : names) {
          const std::vector<double>& r = ratios[name];
          double mean = 0;
          for (double v : r) mean += v;
          line += r.empty() ? fmt::format(" {:>13}", "-")
                            : fmt::format(" {:>13.3f}", mean / static_cast<double>(r.size()));
        }
        line += fmt::format(" {:>6}", undone);
      }
      std::cout << line << std::endl;
    }
  }
  return 0;
}
