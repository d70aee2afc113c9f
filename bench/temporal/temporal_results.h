// Result rows of the temporal benchmark, in the columns of OPTIC's reference file
// (bench/baselines/optic.tsv), the instance list taken from it, and the
// per-domain comparison with it.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace fleetplan::bench {

struct TemporalRow {
  std::string domain, problem, planner;
  std::string status;  // solved / unsolved / timeout / error / invalid
  double wall_s = -1;
  long long n_actions = -1;
  double makespan = -1;
  std::string val_verdict = "-";  // valid / invalid / - (not checked)
  double cpu_s = -1;              // an extra last column; optic.tsv has none
};

// Reads a TSV in optic.tsv's columns (header line first). Throws std::runtime_error.
std::vector<TemporalRow> read_temporal_results(const std::string& path);
void write_temporal_header(std::ostream& out);
void write_temporal_row(std::ostream& out, const TemporalRow& row);
// All rows as a JSON array of objects (the TSV's columns; null for an absent figure).
std::string rows_to_json(const std::vector<TemporalRow>& rows);

// The domain and problem files of an optic.tsv row under the benchmarks-temporal folder:
// ipc2011/<domain>/instances/<problem>.pddl with domain.pddl or domains/domain-<n>.pddl;
// rosplan-<x> rows in rosplan/<x>/, the domain being the one file there named domain*.pddl.
struct InstanceFiles {
  std::string domain, problem;
};
InstanceFiles instance_files(const std::string& benchmarks, const std::string& domain,
                             const std::string& problem);

// Per domain: instances, coverage of ours and of the reference, the median makespan ratio and
// the median wall-time ratio (ours / reference) over the instances both solved; then the total,
// and the ROSPlan files' slowest wall time.
void print_temporal_comparison(std::ostream& out, const std::vector<TemporalRow>& ours,
                               const std::vector<TemporalRow>& reference);

}  // namespace fleetplan::bench
