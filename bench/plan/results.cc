#include "bench/plan/results.h"

#include "bench/common/bench_util.h"
#include "bench/common/coverage_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace fleetplan::bench {
namespace {

long long to_int(const std::string& s) {
  return static_cast<long long>(to_double(s));
}

std::string num(long long v) {
  return v < 0 ? "-" : std::to_string(v);
}

}  // namespace

std::vector<SuiteEntry> read_suite(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read suite file " + path);
  std::vector<SuiteEntry> suite;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto f = split_tabs(line);
    if (f.size() >= 3) suite.push_back({f[0], f[1], f[2]});
  }
  return suite;
}

std::vector<ResultRow> read_results(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read results file " + path);
  std::vector<ResultRow> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto f = split_tabs(line);
    if (f.size() < 13) continue;
    rows.push_back({f[0], f[1], f[2], f[3], to_double(f[4]), to_double(f[5]), to_double(f[6]),
                    to_int(f[7]), to_int(f[8]), to_int(f[9]), to_int(f[10]), to_int(f[11]),
                    to_int(f[12])});
  }
  return rows;
}

void write_header(std::ostream& out) {
  out << "domain\tproblem\tplanner\tstatus\twall_s\ttranslate_s\tsearch_s\tlength\tcost\t"
         "ground_ops\tground_facts\tground_axioms\texpanded\n";
}

void write_row(std::ostream& out, const ResultRow& r) {
  out << r.domain << '\t' << r.problem << '\t' << r.planner << '\t' << r.status << '\t'
      << num(r.wall_s, 2) << '\t' << num(r.translate_s, 3) << '\t' << num(r.search_s, 6) << '\t'
      << num(r.length) << '\t' << num(r.cost) << '\t' << num(r.ground_ops) << '\t'
      << num(r.ground_facts) << '\t' << num(r.ground_axioms) << '\t' << num(r.expanded) << '\n';
}

void print_comparison(std::ostream& out, const std::vector<ResultRow>& ours,
                      const std::vector<ResultRow>& baseline) {
  const BaselineIndex<ResultRow> base(baseline);
  print_coverage_table<ResultRow>(
      out, ours, base, "base", "baseline",
      {{"time ratio", [](const ResultRow& r,
                         const ResultRow& b) { return b.wall_s > 0 ? r.wall_s / b.wall_s : -1; }},
       {"cost ratio",
        [](const ResultRow& r, const ResultRow& b) {
          return b.cost > 0 ? static_cast<double>(r.cost) / static_cast<double>(b.cost) : -1;
        }}},
      28);
  double fast_ours = 0, fast_theirs = 0;
  int fast_count = 0, fast_solved = 0;
  for (const ResultRow& r : ours) {
    const ResultRow* b = base.find(r);
    if (b == nullptr || b->status != "solved" || b->wall_s >= 1.0) continue;
    const bool we = r.status == "solved";
    ++fast_count;
    fast_theirs += b->wall_s;
    fast_ours += we ? r.wall_s : 0;
    fast_solved += we;
  }
  out << fmt::format(
      "\nInstances the baseline solved in under 1 s: {} (we solved {}); total wall "
      "time ours {:.2f} s, baseline {:.2f} s\n",
      fast_count, fast_solved, fast_ours, fast_theirs);
  out << "(time and cost ratios: medians of ours / baseline over instances both solved)\n";
}

}  // namespace fleetplan::bench
