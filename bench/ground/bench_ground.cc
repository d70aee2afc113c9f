// bench_ground: parse and ground every instance of a suite and compare with Fast Downward.
//
//   bench_ground [--suite suite.tsv] [--baseline fd-lama.tsv] [--benchmarks DIR]
//                [--domain SUBSTRING] [--no-mutex] [--tsv OUT] [--json OUT]
//
// Prints one line per instance as it goes (our operators against Fast Downward's ground_ops,
// our parse+ground time against its translate_s) and a table per domain at the end. The
// targets: operator count within 10% of Fast Downward's, and at least 5x faster.
#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "planner/ground/grounder.h"
#include "planner/pddl/front_end.h"

namespace {

namespace po = boost::program_options;
using fleetplan::planner::GroundStatistics;

std::vector<std::vector<std::string>> read_tsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

struct Baseline {
  double ops = -1, translate_s = -1;
};

double number(const std::string& s) {
  try {
    return s.empty() || s == "-" ? -1 : std::stod(s);
  } catch (const std::exception&) {
    return -1;
  }
}

struct Row {
  std::string domain, problem, error;
  int ops = 0, facts = 0, axioms = 0;
  std::size_t mutex_groups = 0, ops_dropped_mutex = 0, invariant_candidates = 0;
  double fd_ops = -1, fd_s = -1;
  double parse_s = 0, normalize_s = 0, ground_s = 0;
  double total_s() const { return parse_s + normalize_s + ground_s; }
  double ops_ratio() const {
    return fd_ops > 0 ? ops / fd_ops : (fd_ops == 0 && ops == 0 ? 1 : -1);
  }
  double speedup() const { return fd_s > 0 && total_s() > 0 ? fd_s / total_s() : -1; }
  bool ops_ok() const { return fd_ops < 0 || std::abs(ops_ratio() - 1) <= 0.10; }
  bool speed_ok() const { return fd_s < 0 || speedup() >= 5; }
};

void dump(const fleetplan::planner::GroundTask& task) {
  auto condition = [&](const fleetplan::planner::Condition& c) {
    std::string s;
    for (auto f : c.pos) s += " " + task.facts[f].name;
    for (auto f : c.neg) s += " (not " + task.facts[f].name + ")";
    return s;
  };
  for (const auto& op : task.operators) {
    fmt::print("  {} cost {}\n    pre{}\n", op.name, op.cost, condition(op.precondition));
    for (const auto& e : op.effects) {
      fmt::print("    {}{}{}\n", e.is_add ? "+" : "-", task.facts[e.fact].name,
                 e.condition.empty() ? "" : " when" + condition(e.condition));
    }
  }
  for (const auto& ax : task.axioms) {
    fmt::print("  axiom {} :-{} @{}\n", task.facts[ax.head].name, condition(ax.body), ax.layer);
  }
  fmt::print("  init{}\n  goal{}\n", condition({task.initial_state, {}}), condition(task.goal));
}

std::string ratio_text(double r) {
  return r < 0 ? "-" : fmt::format("{:.3f}", r);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string baselines = std::string(FLEETPLAN_SOURCE_DIR) + "/bench/baselines";
  std::string suite, baseline, benchmarks, filter, tsv_out, json_out;
  po::options_description options("bench_ground options");
  options.add_options()("help,h", "this help")(
      "suite", po::value(&suite)->default_value(baselines + "/suite.tsv"), "suite file")(
      "baseline", po::value(&baseline)->default_value(baselines + "/fd-lama.tsv"),
      "Fast Downward results")(
      "benchmarks",
      po::value(&benchmarks)->default_value(std::string(FLEETPLAN_SHARED_DIR) + "/benchmarks"),
      "the IPC domains' folder the suite's paths are relative to")(
      "domain", po::value(&filter)->default_value(""), "only domains containing this")(
      "keep-irrelevant", "do not remove irrelevant operators")(
      "no-mutex", "no invariant synthesis, no mutex pruning (GroundOptions::mutex_pruning)")(
      "repeat", po::value<int>()->default_value(3),
      "runs per instance; the fastest counts (the machine is shared and noisy)")(
      "dump", "print every operator and axiom of each instance")("verbose",
                                                                 "log the grounder's statistics")(
      "tsv", po::value(&tsv_out), "write the rows as TSV")("json", po::value(&json_out),
                                                           "write the rows as JSON");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, options), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n" << options;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << options;
    return 0;
  }
  spdlog::set_level(vm.count("verbose") ? spdlog::level::debug : spdlog::level::err);

  std::map<std::string, Baseline> fd;
  for (const auto& r : read_tsv(baseline)) {
    if (r.size() < 10) continue;
    fd[r[1]] = Baseline{number(r[9]), number(r[5])};
  }

  std::vector<Row> rows;
  fmt::print("{:<26} {:<36} {:>7} {:>7} {:>6} {:>6} {:>8} {:>8} {:>7}\n", "domain", "problem",
             "ops", "fd_ops", "ratio", "facts", "ours_s", "fd_s", "speedup");
  for (const auto& r : read_tsv(suite)) {
    if (r.size() < 3 || r[0].find(filter) == std::string::npos) continue;
    Row row;
    row.domain = r[0];
    row.problem = r[2];
    if (auto it = fd.find(r[2]); it != fd.end()) {
      row.fd_ops = it->second.ops;
      row.fd_s = it->second.translate_s;
    }
    try {
      using Clock = std::chrono::steady_clock;
      const int repeat = std::max(1, vm["repeat"].as<int>());
      fleetplan::planner::GroundTask task;
      for (int run = 0; run < repeat; ++run) {
        const auto t0 = Clock::now();
        std::vector<fleetplan::planner::Diagnostic> warnings;
        const auto lifted = fleetplan::planner::pddl::load_task(
            benchmarks + "/" + r[1], benchmarks + "/" + r[2], {}, &warnings);
        const double parse_s = std::chrono::duration<double>(Clock::now() - t0).count();
        GroundStatistics stats;
        fleetplan::planner::GroundOptions ground_options;
        ground_options.remove_irrelevant = vm.count("keep-irrelevant") == 0;
        ground_options.mutex_pruning = vm.count("no-mutex") == 0;
        task = fleetplan::planner::ground(lifted, &stats, ground_options);
        row.mutex_groups = stats.mutex_groups.size();
        row.ops_dropped_mutex = stats.operators_dropped_mutex;
        row.invariant_candidates = stats.invariant_candidates;
        if (run == 0 || parse_s + stats.normalize_seconds + stats.ground_seconds < row.total_s()) {
          row.parse_s = parse_s;
          row.normalize_s = stats.normalize_seconds;
          row.ground_s = stats.ground_seconds;
        }
        // A slow instance gives a stable time at once; repeating it would only cost minutes.
        if (row.total_s() > 1.0) break;
      }
      row.ops = task.num_operators();
      row.facts = task.num_facts();
      row.axioms = static_cast<int>(task.axioms.size());
      if (vm.count("dump")) dump(task);
    } catch (const std::exception& e) {
      row.error = e.what();
      row.error = row.error.substr(0, row.error.find('\n'));
    }
    if (!row.error.empty()) {
      fmt::print("{:<26} {:<36} ERROR {}\n", row.domain, row.problem, row.error);
    } else {
      fmt::print("{:<26} {:<36} {:>7} {:>7} {:>6} {:>6} {:>8.3f} {:>8} {:>7}{}\n", row.domain,
                 row.problem, row.ops,
                 row.fd_ops < 0 ? std::string("-") : fmt::format("{}", row.fd_ops),
                 ratio_text(row.ops_ratio()), row.facts, row.total_s(),
                 row.fd_s < 0 ? std::string("-") : fmt::format("{:.3f}", row.fd_s),
                 row.speedup() < 0 ? std::string("-") : fmt::format("{:.1f}x", row.speedup()),
                 row.ops_ok() && row.speed_ok() ? "" : (!row.ops_ok() ? "  <- ops" : "  <- speed"));
    }
    std::fflush(stdout);
    rows.push_back(row);
  }

  // Per-domain summary.
  std::map<std::string, std::vector<const Row*>> by_domain;
  for (const auto& r : rows) by_domain[r.domain].push_back(&r);
  fmt::print("\n{:<26} {:>4} {:>5} {:>13} {:>8} {:>8} {:>12} {:>8}\n", "domain", "n", "err",
             "ops ratio", "ops ok", "ours_s", "min speedup", "speed ok");
  int all_ops_ok = 0, all_speed_ok = 0, all = 0, errors = 0;
  for (const auto& [domain, list] : by_domain) {
    double lo = 1e9, hi = -1, min_speed = 1e9, ours = 0;
    int ok_ops = 0, ok_speed = 0, err = 0, n = 0;
    for (const Row* r : list) {
      if (!r->error.empty()) {
        ++err;
        continue;
      }
      ++n;
      if (r->ops_ratio() >= 0) {
        lo = std::min(lo, r->ops_ratio());
        hi = std::max(hi, r->ops_ratio());
      }
      if (r->speedup() >= 0) min_speed = std::min(min_speed, r->speedup());
      ours += r->total_s();
      ok_ops += r->ops_ok();
      ok_speed += r->speed_ok();
    }
    all += static_cast<int>(list.size());
    errors += err;
    all_ops_ok += ok_ops;
    all_speed_ok += ok_speed;
    fmt::print("{:<26} {:>4} {:>5} {:>13} {:>5}/{:<2} {:>8.3f} {:>12} {:>5}/{:<2}\n", domain,
               list.size(), err, hi < 0 ? "-" : fmt::format("{:.2f}-{:.2f}", lo, hi), ok_ops,
               list.size(), ours, min_speed > 1e8 ? "-" : fmt::format("{:.1f}x", min_speed),
               ok_speed, list.size());
  }
  fmt::print("\ninstances {}: {} errors, ops within 10%: {}, >= 5x faster: {}\n", all, errors,
             all_ops_ok, all_speed_ok);

  if (!tsv_out.empty()) {
    std::ofstream out(tsv_out);
    out << "domain\tproblem\tops\tfd_ops\tops_ratio\tfacts\taxioms\tparse_s\tnormalize_s\tground_s"
           "\tfd_translate_s\tspeedup\tmutex_groups\tops_dropped_mutex\tinvariant_"
           "candidates\terror\n";
    for (const auto& r : rows) {
      out << r.domain << '\t' << r.problem << '\t' << r.ops << '\t' << r.fd_ops << '\t'
          << r.ops_ratio() << '\t' << r.facts << '\t' << r.axioms << '\t' << r.parse_s << '\t'
          << r.normalize_s << '\t' << r.ground_s << '\t' << r.fd_s << '\t' << r.speedup() << '\t'
          << r.mutex_groups << '\t' << r.ops_dropped_mutex << '\t' << r.invariant_candidates << '\t'
          << r.error << '\n';
    }
  }
  if (!json_out.empty()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rows) {
      j.push_back({{"domain", r.domain},
                   {"problem", r.problem},
                   {"ops", r.ops},
                   {"fd_ops", r.fd_ops},
                   {"ops_ratio", r.ops_ratio()},
                   {"facts", r.facts},
                   {"axioms", r.axioms},
                   {"parse_s", r.parse_s},
                   {"normalize_s", r.normalize_s},
                   {"ground_s", r.ground_s},
                   {"fd_translate_s", r.fd_s},
                   {"speedup", r.speedup()},
                   {"mutex_groups", r.mutex_groups},
                   {"ops_dropped_mutex", r.ops_dropped_mutex},
                   {"invariant_candidates", r.invariant_candidates},
                   {"error", r.error}});
    }
    std::ofstream(json_out) << j.dump(2) << "\n";
  }
  return errors == 0 ? 0 : 1;
}
