// bench_semantics: the differential check (`fleetplan check`, planner/check/semantic_check.h)
// over every domain of one or more benchmark folders, a few problems each. See README.md.
//
//   bench_semantics --benchmarks DIR [--benchmarks DIR ...] [--problems N] [--domain SUBSTRING]
//                   [--bfs N] [--walks N] [--length L] [--time-limit S] [--tsv OUT] [--json OUT]
//
// The folders' layouts are planner/check/instances.h's. The N smallest problems of each domain
// (by file size) are checked, one child process per instance, on the complete and on the
// planner's grounding. One line per instance as it goes, a table per domain at the end; exit 1
// when any difference was found.
#include <fmt/format.h>

#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/common/bench_util.h"
#include "bench/common/command_line.h"
#include "planner/check/instances.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

using Instance = fleetplan::planner::check::BenchmarkInstance;

struct Row {
  Instance instance;
  std::string status = "ok";  // ok, differences, timeout, error
  long long states = 0, transitions = 0, differences = 0;
  long long operators = 0, facts = 0, axioms = 0;  // of the complete grounding
  bool truncated = false;                          // the check stopped at its time limit
  double seconds = 0;
  std::string first_difference;
};

void read_result(const std::string& json_file, Row& row) {
  const nlohmann::json j = nlohmann::json::parse(fleetplan::bench::read_file(json_file));
  for (const char* mode : {"complete", "planner"}) {
    if (!j.contains(mode)) continue;
    const auto& r = j[mode];
    row.states += r["states"].get<long long>();
    row.transitions += r["transitions"].get<long long>();
    row.differences += r["differences"].get<long long>();
    row.truncated = row.truncated || r["timed_out"].get<bool>();
    if (std::string(mode) == "complete") {
      row.operators = r["operators"].get<long long>();
      row.facts = r["facts"].get<long long>();
      row.axioms = r["axioms"].get<long long>();
    }
    if (row.first_difference.empty() && !r["reported"].empty()) {
      const auto& d = r["reported"][0];
      row.first_difference = std::string(mode) + ": " + d["kind"].get<std::string>() + " " +
                             d["action"].get<std::string>();
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> folders;
  std::string fleetplan = FLEETPLAN_BINARY, filter, tsv_file, json_file;
  int per_domain = 3, bfs = 300, walks = 10, length = 40;
  double time_limit = 20;
  po::options_description options("bench_semantics options");
  options.add_options()("help,h", "show this help")(
      "benchmarks", po::value(&folders)->composing(),
      "a folder of domain folders (repeat for several); default ../shared/benchmarks")(
      "problems", po::value(&per_domain)->default_value(per_domain),
      "problems per domain (the smallest files)")("domain", po::value(&filter),
                                                  "only domains whose folder name contains this")(
      "bfs", po::value(&bfs)->default_value(bfs), "states of the breadth-first prefix")(
      "walks", po::value(&walks)->default_value(walks), "random walks")(
      "length", po::value(&length)->default_value(length), "steps per walk")(
      "time-limit", po::value(&time_limit)->default_value(time_limit),
      "seconds of exploration per grounding (the child is killed at 3x this plus 60 s)")(
      "fleetplan", po::value(&fleetplan)->default_value(fleetplan), "the fleetplan executable")(
      "tsv", po::value(&tsv_file), "write the rows as TSV")("json", po::value(&json_file),
                                                            "write the rows as JSON");
  po::variables_map vm;
  const int parsed =
      fleetplan::bench::parse_command_line(argc, argv, options, "bench_semantics", vm);
  if (parsed >= 0) return parsed;
  if (folders.empty()) folders.push_back(FLEETPLAN_SHARED_DIR "/benchmarks");

  std::vector<Instance> instances;
  for (const std::string& folder : folders) {
    if (!fs::is_directory(folder)) {
      std::cerr << "bench_semantics: no such folder: " << folder << "\n";
      return 2;
    }
    for (Instance& i : fleetplan::planner::check::find_instances(folder, per_domain, filter))
      instances.push_back(std::move(i));
  }
  std::cout << fmt::format("{} instances in {} folder(s)\n", instances.size(), folders.size());

  const fs::path scratch = fs::temp_directory_path() / fmt::format("bench_semantics.{}", getpid());
  fs::create_directories(scratch);
  std::vector<Row> rows;
  for (const Instance& instance : instances) {
    Row row;
    row.instance = instance;
    const std::string out = (scratch / "out.json").string(), log = (scratch / "log.txt").string();
    const auto start = std::chrono::steady_clock::now();
    const int code = fleetplan::bench::run_child(
        {fleetplan, "check", instance.domain_file.string(), instance.problem_file.string(),
         "--json", "-q", "--bfs", std::to_string(bfs), "--walks", std::to_string(walks), "--length",
         std::to_string(length), "--time-limit", std::to_string(time_limit)},
        log, 3 * time_limit + 60, nullptr, out);
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (code == -1) {
      row.status = "timeout";
    } else if (code != 0 && code != 1) {
      row.status = "error";
      std::string text = fleetplan::bench::read_file(log);
      row.first_difference = text.substr(0, text.find('\n'));
    } else {
      try {
        read_result(out, row);
        row.status = row.differences > 0 ? "differences" : "ok";
      } catch (const std::exception& e) {
        row.status = "error";
        row.first_difference = e.what();
      }
    }
    std::cout << fmt::format(
                     "{:<34} {:<28} {:<11} {:>6} states {:>8} transitions {:>4} diff "
                     "{:>6.1f}s{} {}\n",
                     instance.domain, instance.problem, row.status, row.states, row.transitions,
                     row.differences, row.seconds, row.truncated ? " (time limit)" : "",
                     row.first_difference)
              << std::flush;
    rows.push_back(std::move(row));
  }
  fs::remove_all(scratch);

  // The table per domain.
  struct Sum {
    int problems = 0, ok = 0, truncated = 0;
    long long states = 0, transitions = 0, differences = 0;
    std::vector<std::string> other;
  };
  std::map<std::string, Sum> by_domain;
  Sum total;
  for (const Row& r : rows) {
    for (Sum* s : {&by_domain[r.instance.domain], &total}) {
      s->problems += 1;
      s->ok += r.status == "ok" || r.status == "differences";
      s->truncated += r.truncated;
      s->states += r.states;
      s->transitions += r.transitions;
      s->differences += r.differences;
      if (r.status == "timeout" || r.status == "error") s->other.push_back(r.status);
    }
  }
  std::cout << fmt::format("\n| {:<36} | {:>8} | {:>7} | {:>11} | {:>11} | {:>5} |\n", "domain",
                           "problems", "states", "transitions", "differences", "other");
  std::cout << "|" << std::string(38, '-') << "|" << std::string(10, '-') << "|"
            << std::string(9, '-') << "|" << std::string(13, '-') << "|" << std::string(13, '-')
            << "|" << std::string(7, '-') << "|\n";
  const auto line = [](const std::string& name, const Sum& s) {
    std::cout << fmt::format("| {:<36} | {:>8} | {:>7} | {:>11} | {:>11} | {:>5} |\n", name,
                             s.problems, s.states, s.transitions, s.differences, s.other.size());
  };
  for (const auto& [name, s] : by_domain) line(name, s);
  line("total", total);
  std::cout << fmt::format(
      "\n{} instances checked ({} stopped at the time limit, {} timed out or failed), {} "
      "states, {} transitions, {} differences\n",
      total.ok, total.truncated, total.other.size(), total.states, total.transitions,
      total.differences);

  if (!tsv_file.empty()) {
    std::ofstream out(tsv_file);
    out << "folder\tdomain\tproblem\tstatus\tstates\ttransitions\tdifferences\toperators\tfacts\t"
           "axioms\ttruncated\tseconds\tfirst_difference\n";
    for (const Row& r : rows) {
      out << fmt::format("{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{:.2f}\t{}\n",
                         r.instance.folder, r.instance.domain, r.instance.problem, r.status,
                         r.states, r.transitions, r.differences, r.operators, r.facts, r.axioms,
                         r.truncated ? "yes" : "no", r.seconds, r.first_difference);
    }
  }
  if (!json_file.empty()) {
    nlohmann::json j = nlohmann::json::array();
    for (const Row& r : rows) {
      j.push_back({{"folder", r.instance.folder},
                   {"domain", r.instance.domain},
                   {"problem", r.instance.problem},
                   {"status", r.status},
                   {"states", r.states},
                   {"transitions", r.transitions},
                   {"differences", r.differences},
                   {"operators", r.operators},
                   {"facts", r.facts},
                   {"axioms", r.axioms},
                   {"truncated", r.truncated},
                   {"seconds", r.seconds},
                   {"first_difference", r.first_difference}});
    }
    std::ofstream(json_file) << j.dump(2) << "\n";
  }
  return total.differences > 0 ? 1 : 0;
}
