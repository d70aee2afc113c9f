// bench_temporal: runs `fleetplan plan` on the temporal suite (the instances optic.tsv lists:
// the first three of each IPC 2011 temporal satisficing domain and the ROSPlan files), one
// child process per instance with a time limit, a line per instance as it goes, then the
// per-domain table against OPTIC. See bench/temporal/README.md.
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <thread>

#include "bench/common/bench_util.h"
#include "bench/common/command_line.h"
#include "bench/temporal/temporal_results.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;
using fleetplan::bench::TemporalRow;

namespace {

using fleetplan::bench::read_file;
using fleetplan::bench::run_child;

// Steps and makespan of a plan file written by `fleetplan plan` on a temporal domain.
void parse_plan(const std::string& plan, TemporalRow& row) {
  static const std::regex step(R"(^\s*[0-9.]+\s*:\s*\()");
  static const std::regex makespan(R"(; makespan = ([0-9.]+))");
  std::istringstream in(plan);
  std::string line;
  row.n_actions = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, step)) ++row.n_actions;
    if (std::regex_search(line, m, makespan)) row.makespan = std::stod(m[1]);
  }
}

// The first line of the log that says why a run failed ("error: ...", "unsolvable", ...).
std::string failure_reason(const std::string& log) {
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("error") != std::string::npos || line.find("nsolvable") != std::string::npos ||
        line.find("limit") != std::string::npos) {
      return line.substr(0, 100);
    }
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  std::string benchmarks = std::string(FLEETPLAN_SHARED_DIR) + "/benchmarks-temporal";
  std::string reference_file, output_file, json_file, fleetplan_binary, work_dir;
  double time_limit = 60;
  std::vector<std::string> only_domains;
  po::options_description options("bench_temporal options");
  options.add_options()("help,h", "show this help")(
      "benchmarks", po::value(&benchmarks)->default_value(benchmarks),
      "the benchmarks-temporal folder")(
      "reference", po::value(&reference_file),
      "reference TSV: the instance list and the figures compared with (default: "
      "bench/baselines/optic.tsv)")("time-limit", po::value(&time_limit)->default_value(time_limit),
                               "seconds per instance")(
      "output", po::value(&output_file), "write our rows as TSV here (optic.tsv's columns)")(
      "json", po::value(&json_file), "write our rows as JSON here")(
      "domain", po::value(&only_domains)->composing(),
      "only this domain, e.g. rosplan-iros or parking-temporal-satisficing (repeatable)")(
      "validate", "check each plan with `fleetplan validate` (status 'invalid' if rejected)")(
      "fleetplan", po::value(&fleetplan_binary), "the fleetplan executable (default: beside us)")(
      "work-dir", po::value(&work_dir), "folder for plans and logs (default: a temporary one)")(
      "compare-only", po::value<std::string>(),
      "run nothing: compare the rows of this TSV (an earlier --output) with --reference");
  po::variables_map vm;
  const int parsed = fleetplan::bench::parse_command_line(argc, argv, options, "bench_temporal", vm);
  if (parsed >= 0) return parsed;
  if (reference_file.empty()) {
    reference_file = std::string(FLEETPLAN_SOURCE_DIR) + "/bench/baselines/optic.tsv";
  }
  std::vector<TemporalRow> reference;
  try {
    reference = fleetplan::bench::read_temporal_results(reference_file);
  } catch (const std::exception& e) {
    std::cerr << "bench_temporal: " << e.what() << "\n";
    return 2;
  }
  if (vm.count("compare-only")) {
    fleetplan::bench::print_temporal_comparison(
        std::cout, fleetplan::bench::read_temporal_results(vm["compare-only"].as<std::string>()),
        reference);
    return 0;
  }
  if (fleetplan_binary.empty()) {
    fleetplan_binary = (fs::read_symlink("/proc/self/exe").parent_path() / "fleetplan").string();
  }
  if (work_dir.empty())
    work_dir = (fs::temp_directory_path() / fmt::format("bench_temporal.{}", getpid())).string();
  fs::create_directories(work_dir);

  std::ofstream out;
  if (!output_file.empty()) {
    out.open(output_file);
    fleetplan::bench::write_temporal_header(out);
  }
  const std::set<std::string> domain_filter(only_domains.begin(), only_domains.end());
  std::vector<TemporalRow> rows;
  std::cout << fmt::format("{:<44} {:<28} {:>8} {:>7} {:>6} {:>7} {:>10} {:>10} {:>6}  {}\n",
                           "domain", "problem", "status", "wall_s", "cpu_s", "optic_s", "makespan",
                           "optic", "valid", "note");
  for (const TemporalRow& ref : reference) {
    if (!domain_filter.empty() && !domain_filter.count(ref.domain)) continue;
    TemporalRow row;
    row.domain = ref.domain;
    row.problem = ref.problem;
    row.planner = "fleetplan";
    const auto files = fleetplan::bench::instance_files(benchmarks, ref.domain, ref.problem);
    const std::string stem = fmt::format("{}/{}", work_dir, rows.size());
    const std::string plan_file = stem + ".plan", log_file = stem + ".log";
    fs::remove(plan_file);
    const auto start = std::chrono::steady_clock::now();
    const int code =
        run_child({fleetplan_binary, "plan", files.domain, files.problem, "--time-limit",
                   fmt::format("{}", time_limit), "--plan-file", plan_file},
                  log_file, time_limit + 5, &row.cpu_s);
    row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    row.status = code == 0                 ? "solved"
                 : code == 3               ? "unsolved"
                 : code == 4 || code == -1 ? "timeout"
                                           : "error";
    const std::string note = code == 0 ? "" : failure_reason(read_file(log_file));
    if (code == 0) {
      parse_plan(read_file(plan_file), row);
      if (vm.count("validate")) {
        const int v =
            run_child({fleetplan_binary, "validate", files.domain, files.problem, plan_file},
                      stem + ".validate.log", 60);
        row.val_verdict = v == 0 ? "valid" : "invalid";
        if (v != 0) row.status = "invalid";
      }
    }
    const bool ref_solved = ref.status == "solved";
    std::cout << fmt::format(
                     "{:<44} {:<28} {:>8} {:>7.2f} {:>6.2f} {:>7.2f} {:>10} {:>10} {:>6}  {}\n",
                     row.domain, row.problem, row.status, row.wall_s, row.cpu_s, ref.wall_s,
                     row.makespan >= 0 ? fmt::format("{:.3f}", row.makespan) : "-",
                     ref_solved ? fmt::format("{:.3f}", ref.makespan) : "-", row.val_verdict, note)
              << std::flush;
    if (out) {
      fleetplan::bench::write_temporal_row(out, row);
      out.flush();
    }
    rows.push_back(row);
  }
  if (!json_file.empty()) std::ofstream(json_file) << fleetplan::bench::rows_to_json(rows) << "\n";
  fleetplan::bench::print_temporal_comparison(std::cout, rows, reference);
  return 0;
}
