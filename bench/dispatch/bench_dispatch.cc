// bench_dispatch: how the dispatcher scales.
//
// 1. Whole simulations on random fleets (random_fleet.h): 50/200/1000 robots x 1k/10k tasks,
//    wall time per policy, with per-round times taken from the run's RoundStatistics.
//    Target: 10,000 tasks on 200 robots simulated in under 2 s.
// 2. Single allocation rounds on eq. 9 values: the forward auction against the Hungarian
//    method, with the auction's gap to the optimum next to its n * epsilon bound.
//    Target: one auction round of 1000 robots x 1000 actions under 50 ms.
//
// The optimal-round policy solves each round in O(n^3); --optimal-max skips it on large runs.
#include <fmt/format.h>
#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include "dispatcher/policies/auction_round.h"
#include "dispatcher/policies/hungarian.h"
#include "dispatcher/policies/policy.h"
#include "dispatcher/policies/scaled_auction.h"
#include "dispatcher/policies/timed_values.h"
#include "dispatcher/sim/simulator.h"
#include "random_fleet.h"

namespace po = boost::program_options;
using namespace fleetplan::dispatcher;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CPU time of this process: on a shared machine wall time also counts other people's work.
double cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void simulations(const std::vector<int>& fleet_sizes, const std::vector<int>& task_counts,
                 const std::vector<std::string>& policies, long optimal_max) {
  fmt::print("{:>6} {:>6} {:<14} {:>8} {:>8} {:>7} {:>10} {:>9} {:>11} {:>10}\n", "robots", "tasks",
             "policy", "wall s", "cpu s", "rounds", "round ms", "done", "total wait", "makespan");
  for (int robots : fleet_sizes) {
    for (int tasks : task_counts) {
      bench::RandomFleetOptions options;
      options.robots = robots;
      options.tasks = tasks;
      const Scenario scenario = bench::random_fleet(options);
      for (const std::string& policy : policies) {
        if (policy == "optimal-round" && static_cast<long>(robots) * tasks > optimal_max) {
          fmt::print("{:>6} {:>6} {:<14} {:>8}\n", robots, tasks, policy, "skipped");
          continue;
        }
        SimulationOptions sim;
        sim.policy = policy;
        const auto start = std::chrono::steady_clock::now();
        const double cpu_start = cpu_seconds();
        const SimulationResult result = simulate(scenario, sim);
        const double cpu = cpu_seconds() - cpu_start;
        const double wall = seconds_since(start);
        double round_total = 0;
        for (const RoundStatistics& round : result.rounds) round_total += round.seconds;
        const double round_mean = result.rounds.empty() ? 0 : round_total / result.rounds.size();
        fmt::print(
            "{:>6} {:>6} {:<14} {:>8.3f} {:>8.3f} {:>7} {:>10.4f} {:>9} {:>11.1f} {:>10.1f}\n",
            robots, tasks, policy, wall, cpu, result.rounds.size(), 1e3 * round_mean,
            fmt::format("{}/{}", result.metrics.tasks_done, result.metrics.tasks_total),
            result.metrics.total_wait, result.metrics.makespan);
        std::cout.flush();
      }
    }
  }
}

// The default auction's whole round (timed_values + scaled_auction_round) on
// random_timed_round(), against the Hungarian method on the same values; rows = robots and
// deferral rows; the bound is (rows + actions) * epsilon.
void timed_rounds(const std::vector<std::pair<int, int>>& shapes, int repeats) {
  fmt::print("\ntimed values (the default auction's round: values and auction)\n");
  fmt::print("{:>6} {:>7} {:>6} {:>11} {:>11} {:>8} {:>13} {:>9} {:>9}\n", "robots", "actions",
             "rows", "auction ms", "(cpu ms)", "bids", "hungarian ms", "gap", "bound");
  const auto policy = make_auction_policy();
  for (const auto& [n, m] : shapes) {
    double best = 1e9, cpu_best = 1e9, hungarian_best = 1e9, gap = 0;
    int bids = 0, rows = 0;
    for (int k = 0; k < repeats; ++k) {
      const RoundProblem problem = bench::random_timed_round(n, m, 100 + k);
      auto start = std::chrono::steady_clock::now();
      double cpu = cpu_seconds();
      const RoundAssignment answer = policy->allocate(problem);
      cpu_best = std::min(cpu_best, cpu_seconds() - cpu);
      best = std::min(best, seconds_since(start));
      const TimedValues timed = timed_values(problem);
      const double epsilon = std::min(problem.epsilon, TimedValueOptions{}.epsilon_minutes);
      const AuctionRoundResult auction = scaled_auction_round(timed.values(), epsilon);
      start = std::chrono::steady_clock::now();
      double optimum = 0;
      optimal_round(Eigen::MatrixXd(timed.values()), &optimum);
      hungarian_best = std::min(hungarian_best, seconds_since(start));
      gap = std::max(gap, optimum - assignment_value(timed.values(), auction.robot_of_action));
      bids = std::max(bids, answer.iterations);
      rows = static_cast<int>(timed.rows);
    }
    fmt::print("{:>6} {:>7} {:>6} {:>11.2f} {:>11.2f} {:>8} {:>13.2f} {:>9.4f} {:>9.4f}\n", n, m,
               rows, 1e3 * best, 1e3 * cpu_best, bids, 1e3 * hungarian_best, gap,
               (rows + m) * std::min(1.0 / (n + 1), TimedValueOptions{}.epsilon_minutes));
    std::cout.flush();
  }
}

void rounds(const std::vector<std::pair<int, int>>& shapes, int repeats, double side) {
  fmt::print("\n{} values (map side {})\n", side > 0 ? "dense" : "sparse",
             side > 0 ? fmt::format("{}", side) : std::string("20 sqrt(n)"));
  fmt::print("{:>6} {:>7} {:>11} {:>11} {:>8} {:>13} {:>13} {:>9} {:>10}\n", "robots", "actions",
             "auction ms", "(cpu ms)", "bids", "hungarian ms", "(cpu ms)", "gap", "n*epsilon");
  for (const auto& [n, m] : shapes) {
    const double epsilon = 1.0 / (n + 1);
    double auction_best = 1e9, hungarian_best = 1e9, auction_cpu = 1e9, hungarian_cpu = 1e9;
    double gap = 0;
    int bids = 0;
    for (int k = 0; k < repeats; ++k) {
      const Eigen::MatrixXd values = bench::random_round_values(n, m, 100 + k, side);
      auto start = std::chrono::steady_clock::now();
      double cpu = cpu_seconds();
      const AuctionRoundResult auction = auction_round(values, epsilon);
      auction_cpu = std::min(auction_cpu, cpu_seconds() - cpu);
      auction_best = std::min(auction_best, seconds_since(start));
      start = std::chrono::steady_clock::now();
      cpu = cpu_seconds();
      double optimum = 0;
      optimal_round(values, &optimum);
      hungarian_cpu = std::min(hungarian_cpu, cpu_seconds() - cpu);
      hungarian_best = std::min(hungarian_best, seconds_since(start));
      gap = std::max(gap, optimum - assignment_value(values, auction.robot_of_action));
      bids = std::max(bids, auction.bids);
    }
    fmt::print("{:>6} {:>7} {:>11.2f} {:>11.2f} {:>8} {:>13.2f} {:>13.2f} {:>9.4f} {:>10.4f}\n", n,
               m, 1e3 * auction_best, 1e3 * auction_cpu, bids, 1e3 * hungarian_best,
               1e3 * hungarian_cpu, gap, n * epsilon);
    std::cout.flush();
  }
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description description("bench_dispatch options");
  std::vector<int> fleet_sizes{50, 200, 1000};
  std::vector<int> task_counts{1000, 10000};
  std::vector<std::string> policies = policy_names();
  long optimal_max = 1L << 40;
  int repeats = 3;
  description.add_options()("help,h", "this help")("robots", po::value(&fleet_sizes)->multitoken(),
                                                   "fleet sizes (default 50 200 1000)")(
      "tasks", po::value(&task_counts)->multitoken(), "task counts (default 1000 10000)")(
      "policy", po::value(&policies)->multitoken(), "policies (default: all)")(
      "optimal-max", po::value(&optimal_max),
      "skip optimal-round when robots * tasks exceeds this (default: never)")(
      "repeats", po::value(&repeats), "repeats per round shape; the best time is shown")(
      "no-sim", "only the round benchmark")("no-rounds", "only the simulations");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, description), vm);
    po::notify(vm);
  } catch (const po::error& error) {
    std::cerr << error.what() << "\n" << description;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << description;
    return 0;
  }
  if (!vm.count("no-sim")) simulations(fleet_sizes, task_counts, policies, optimal_max);
  if (!vm.count("no-rounds")) {
    const std::vector<std::pair<int, int>> shapes{
        {50, 50}, {200, 200}, {200, 1000}, {1000, 200}, {1000, 1000}};
    rounds(shapes, repeats, 0);
    rounds(shapes, repeats, 50);
    timed_rounds(shapes, repeats);
  }
  return 0;
}
