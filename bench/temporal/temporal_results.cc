#include "bench/temporal/temporal_results.h"

#include "bench/common/bench_util.h"
#include "bench/common/coverage_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace fleetplan::bench {

namespace fs = std::filesystem;

std::vector<TemporalRow> read_temporal_results(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read results file " + path);
  std::vector<TemporalRow> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto f = split_tabs(line);
    if (f.size() < 8) continue;
    rows.push_back({f[0], f[1], f[2], f[3], to_double(f[4]),
                    static_cast<long long>(to_double(f[5])), to_double(f[6]), f[7],
                    f.size() > 8 ? to_double(f[8]) : -1});
  }
  return rows;
}

void write_temporal_header(std::ostream& out) {
  out << "domain\tproblem\tplanner\tstatus\twall_s\tn_actions\tmakespan\tval_verdict\tcpu_s\n";
}

void write_temporal_row(std::ostream& out, const TemporalRow& r) {
  out << r.domain << '\t' << r.problem << '\t' << r.planner << '\t' << r.status << '\t'
      << num(r.wall_s, 2) << '\t' << (r.n_actions < 0 ? "-" : std::to_string(r.n_actions)) << '\t'
      << num(r.makespan, 3) << '\t' << r.val_verdict << '\t' << num(r.cpu_s, 2) << '\n';
}

std::string rows_to_json(const std::vector<TemporalRow>& rows) {
  nlohmann::json array = nlohmann::json::array();
  const auto figure = [](double v) { return v < 0 ? nlohmann::json() : nlohmann::json(v); };
  for (const TemporalRow& r : rows) {
    array.push_back(
        {{"domain", r.domain},
         {"problem", r.problem},
         {"planner", r.planner},
         {"status", r.status},
         {"wall_s", figure(r.wall_s)},
         {"n_actions", r.n_actions < 0 ? nlohmann::json() : nlohmann::json(r.n_actions)},
         {"makespan", figure(r.makespan)},
         {"val_verdict", r.val_verdict},
         {"cpu_s", figure(r.cpu_s)}});
  }
  return array.dump(2);
}

InstanceFiles instance_files(const std::string& benchmarks, const std::string& domain,
                             const std::string& problem) {
  const std::string rosplan = "rosplan-";
  if (domain.rfind(rosplan, 0) == 0) {
    const fs::path dir = fs::path(benchmarks) / "rosplan" / domain.substr(rosplan.size());
    std::string domain_file;
    if (fs::is_directory(dir)) {
      for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("domain", 0) == 0 && entry.path().extension() == ".pddl") {
          domain_file = entry.path().string();
        }
      }
    }
    return {domain_file, (dir / (problem + ".pddl")).string()};
  }
  const fs::path dir = fs::path(benchmarks) / "ipc2011" / domain;
  const fs::path single = dir / "domain.pddl";
  // instance-<n> goes with domains/domain-<n>.pddl where each instance has its own domain.
  const std::string n = problem.substr(problem.find_last_of('-') + 1);
  const fs::path own = dir / "domains" / ("domain-" + n + ".pddl");
  return {fs::exists(single) ? single.string() : own.string(),
          (dir / "instances" / (problem + ".pddl")).string()};
}

void print_temporal_comparison(std::ostream& out, const std::vector<TemporalRow>& ours,
                               const std::vector<TemporalRow>& reference) {
  const BaselineIndex<TemporalRow> ref(reference);
  print_coverage_table<TemporalRow>(out, ours, ref, "optic", "optic",
                                    {{"makespan ratio",
                                      [](const TemporalRow& r, const TemporalRow& b) {
                                        return b.makespan > 0 ? r.makespan / b.makespan : -1;
                                      }},
                                     {"time ratio",
                                      [](const TemporalRow& r, const TemporalRow& b) {
                                        return b.wall_s > 0 ? r.wall_s / b.wall_s : -1;
                                      }}},
                                    44);
  double rosplan_slowest = 0, rosplan_slowest_cpu = 0;
  int rosplan_solvable = 0, rosplan_under_1s = 0, rosplan_cpu_under_1s = 0;
  for (const TemporalRow& r : ours) {
    const TemporalRow* b = ref.find(r);
    const bool we = r.status == "solved", they = b != nullptr && b->status == "solved";
    if (r.domain.rfind("rosplan-", 0) != 0 || !(they || we)) continue;
    ++rosplan_solvable;
    rosplan_slowest = std::max(rosplan_slowest, r.wall_s);
    rosplan_slowest_cpu = std::max(rosplan_slowest_cpu, r.cpu_s);
    rosplan_under_1s += we && r.wall_s < 1.0;
    rosplan_cpu_under_1s += we && r.cpu_s >= 0 && r.cpu_s < 1.0;
  }
  if (rosplan_solvable > 0) {
    out << fmt::format(
        "\nROSPlan files solved by either: {}; ours under 1 s wall: {}, under 1 s CPU: {}; "
        "slowest ours {:.2f} s wall, {:.2f} s CPU\n",
        rosplan_solvable, rosplan_under_1s, rosplan_cpu_under_1s, rosplan_slowest,
        rosplan_slowest_cpu);
  }
  out << "(ratios: medians of ours / optic over the instances both solved; wall times are "
         "whole runs of `fleetplan plan`, OPTIC's from optic.tsv's machine)\n";
}

}  // namespace fleetplan::bench
