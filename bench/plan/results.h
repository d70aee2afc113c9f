// Result rows of the planning benchmark, in the columns of the Fast Downward baselines
// (bench/baselines/fd-lama.tsv), and the comparison of a run with a baseline.
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace fleetplan::bench {

struct SuiteEntry {
  std::string domain, domain_file, problem_file;  // files relative to the benchmarks folder
};

// Reads a suite file (header line, then domain, domain file, problem file; tab-separated).
std::vector<SuiteEntry> read_suite(const std::string& path);

struct ResultRow {
  std::string domain, problem, planner;
  std::string status;  // solved / unsolved / timeout / error / invalid
  double wall_s = -1, translate_s = -1, search_s = -1;
  long long length = -1, cost = -1;
  long long ground_ops = -1, ground_facts = -1, ground_axioms = -1, expanded = -1;
};

std::vector<ResultRow> read_results(const std::string& path);  // a baseline TSV
void write_header(std::ostream& out);
void write_row(std::ostream& out, const ResultRow& row);

// Per domain: coverage of both, median ratios ours/baseline of wall time and of cost over the
// instances both solved; then totals, and the wall time on the instances the baseline solved
// in under one second.
void print_comparison(std::ostream& out, const std::vector<ResultRow>& ours,
                      const std::vector<ResultRow>& baseline);

}  // namespace fleetplan::bench
