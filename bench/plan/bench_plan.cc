// bench_plan: runs `fleetplan plan` on every instance of a suite (one child process per
// instance, with the time and memory limits), writes the columns of the Fast Downward baseline
// files and compares with one of them. See bench/plan/README.md.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <thread>

#include "bench/common/bench_util.h"
#include "bench/common/command_line.h"
#include "bench/plan/results.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;
using fleetplan::bench::ResultRow;

namespace {

using fleetplan::bench::read_file;
using fleetplan::bench::run_child;

// Fills sizes, times and expansions from the child's log.
void parse_log(const std::string& log, ResultRow& row) {
  std::smatch m;
  static const std::regex ground(
      R"(Ground task: (\d+) facts, (\d+) operators, (\d+) axioms; parsed and grounded in ([\d.]+)s)");
  static const std::regex expanded(R"((?:Expanded |: )(\d+) (?:state\(s\), evaluated|expanded))");
  static const std::regex search(R"(Search time: ([\d.]+)s)");
  if (std::regex_search(log, m, ground)) {
    row.ground_facts = std::stoll(m[1]);
    row.ground_ops = std::stoll(m[2]);
    row.ground_axioms = std::stoll(m[3]);
    row.translate_s = std::stod(m[4]);
  }
  for (auto it = std::sregex_iterator(log.begin(), log.end(), expanded);
       it != std::sregex_iterator(); ++it) {
    row.expanded = std::stoll((*it)[1]);  // the last one is the final count
  }
  if (std::regex_search(log, m, search)) row.search_s = std::stod(m[1]);
}

void parse_plan(const std::string& plan, ResultRow& row) {
  std::istringstream in(plan);
  std::string line;
  row.length = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '(') ++row.length;
    std::smatch m;
    static const std::regex cost(R"(; cost = (\d+))");
    if (std::regex_search(line, m, cost)) row.cost = std::stoll(m[1]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string suite_file, benchmarks, config = "lama-first", baseline_file, output_file,
                                      fleetplan_binary, work_dir;
  double time_limit = 60;
  int memory_limit = 8192, per_domain = 0;
  std::vector<std::string> only_domains;
  po::options_description options("bench_plan options");
  const std::string baselines = std::string(FLEETPLAN_SOURCE_DIR) + "/bench/baselines";
  suite_file = baselines + "/suite.tsv";
  benchmarks = std::string(FLEETPLAN_SHARED_DIR) + "/benchmarks";
  options.add_options()("help,h", "show this help")(
      "suite", po::value(&suite_file)->default_value(suite_file),
      "suite file (the columns of bench/baselines/suite.tsv)")(
      "benchmarks", po::value(&benchmarks)->default_value(benchmarks),
      "the IPC domains' folder the suite's paths are relative to")(
      "config", po::value(&config)->default_value(config), "fleetplan search configuration")(
      "time-limit", po::value(&time_limit)->default_value(time_limit), "seconds per instance")(
      "memory-limit", po::value(&memory_limit)->default_value(memory_limit), "MB per instance")(
      "baseline", po::value(&baseline_file),
      "baseline TSV to compare with (e.g. bench/baselines/fd-lama.tsv)")(
      "output", po::value(&output_file), "write our rows as TSV here")(
      "per-domain", po::value(&per_domain)->default_value(0),
      "only the first N instances of each domain (0: all)")(
      "domain", po::value(&only_domains)->composing(), "only this domain (repeatable)")(
      "validate", "check each plan with `fleetplan validate` (status 'invalid' if rejected)")(
      "fleetplan", po::value(&fleetplan_binary), "the fleetplan executable (default: beside us)")(
      "work-dir", po::value(&work_dir), "folder for plans and logs (default: a temporary one)")(
      "compare-only", po::value<std::string>(),
      "run nothing: compare the rows of this TSV (an earlier --output) with --baseline");
  po::variables_map vm;
  const int parsed = fleetplan::bench::parse_command_line(argc, argv, options, "bench_plan", vm);
  if (parsed >= 0) return parsed;
  if (vm.count("compare-only")) {
    if (baseline_file.empty()) {
      std::cerr << "bench_plan: --compare-only needs --baseline\n";
      return 2;
    }
    fleetplan::bench::print_comparison(
        std::cout, fleetplan::bench::read_results(vm["compare-only"].as<std::string>()),
        fleetplan::bench::read_results(baseline_file));
    return 0;
  }
  if (!fs::is_directory(benchmarks)) {
    std::cerr << "bench_plan: no benchmarks folder '" << benchmarks
              << "' (give a copy of the IPC domains with --benchmarks DIR)\n";
    return 2;
  }
  if (fleetplan_binary.empty()) {
    fleetplan_binary = (fs::read_symlink("/proc/self/exe").parent_path() / "fleetplan").string();
  }
  if (work_dir.empty())
    work_dir = (fs::temp_directory_path() / fmt::format("bench_plan.{}", getpid())).string();
  fs::create_directories(work_dir);

  std::vector<ResultRow> baseline;
  if (!baseline_file.empty()) baseline = fleetplan::bench::read_results(baseline_file);
  std::map<std::pair<std::string, std::string>, ResultRow> base_index;
  for (const ResultRow& r : baseline) base_index[{r.domain, r.problem}] = r;

  std::ofstream out;
  if (!output_file.empty()) {
    out.open(output_file);
    fleetplan::bench::write_header(out);
  }
  std::map<std::string, int> taken;
  const std::set<std::string> domain_filter(only_domains.begin(), only_domains.end());
  std::vector<ResultRow> rows;
  std::cout << fmt::format("{:<26} {:<36} {:>8} {:>7} {:>7} {:>6} {:>6} {:>6}\n", "domain",
                           "problem", "status", "wall_s", "base_s", "cost", "base", "valid");
  for (const auto& e : fleetplan::bench::read_suite(suite_file)) {
    if (!domain_filter.empty() && !domain_filter.count(e.domain)) continue;
    if (per_domain > 0 && taken[e.domain]++ >= per_domain) continue;
    ResultRow row;
    row.domain = e.domain;
    row.problem = e.problem_file;
    row.planner = "fleetplan-" + config;
    const std::string stem = fmt::format("{}/{}", work_dir, rows.size());
    const std::string plan_file = stem + ".plan", log_file = stem + ".log";
    fs::remove(plan_file);
    const std::string domain = benchmarks + "/" + e.domain_file;
    const std::string problem = benchmarks + "/" + e.problem_file;
    const auto start = std::chrono::steady_clock::now();
    const int code = run_child({fleetplan_binary, "plan", domain, problem, "--search", config,
                                "--time-limit", fmt::format("{}", time_limit), "--memory-limit",
                                std::to_string(memory_limit), "--plan-file", plan_file},
                               log_file, time_limit + 10);
    row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    row.status = code == 0                 ? "solved"
                 : code == 3               ? "unsolved"
                 : code == 4 || code == -1 ? "timeout"
                                           : "error";
    parse_log(read_file(log_file), row);
    std::string valid = "-";
    if (code == 0) {
      parse_plan(read_file(plan_file), row);
      if (vm.count("validate")) {
        const int v = run_child({fleetplan_binary, "validate", domain, problem, plan_file},
                                stem + ".validate.log", 60);
        valid = v == 0 ? "yes" : "NO";
        if (v != 0) row.status = "invalid";
      }
    }
    const auto b = base_index.find({row.domain, row.problem});
    const bool has_base = b != base_index.end() && b->second.status == "solved";
    std::cout << fmt::format("{:<26} {:<36} {:>8} {:>7.2f} {:>7} {:>6} {:>6} {:>6}\n", row.domain,
                             fs::path(row.problem).filename().string(), row.status, row.wall_s,
                             has_base ? fmt::format("{:.2f}", b->second.wall_s) : "-",
                             row.cost >= 0 ? std::to_string(row.cost) : "-",
                             has_base ? std::to_string(b->second.cost) : "-", valid)
              << std::flush;
    if (out) {
      fleetplan::bench::write_row(out, row);
      out.flush();
    }
    rows.push_back(row);
  }
  if (!baseline.empty()) fleetplan::bench::print_comparison(std::cout, rows, baseline);
  return 0;
}
