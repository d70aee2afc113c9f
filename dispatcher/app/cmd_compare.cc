// fleetplan compare SCENARIO: run every allocation policy on the same scenario, print them side
// by side (with the auction's waiting-time change against greedy) and write one SVG with a
// Gantt chart per policy, stacked.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include "dispatcher/app/command.h"
#include "dispatcher/io/scenario_reader.h"
#include "dispatcher/policies/policy.h"
#include "dispatcher/report/comparison.h"
#include "dispatcher/report/gantt_svg.h"
#include "dispatcher/report/json_report.h"
#include "dispatcher/report/metrics_table.h"
#include "dispatcher/sim/simulator.h"
#include "planner/errors.h"

namespace po = boost::program_options;

namespace fleetplan::app {

int run_compare(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string scenario_file, gantt_file;
  options.add_options()("scenario", po::value(&scenario_file)->required(), "scenario file (YAML)")(
      "gantt", po::value(&gantt_file),
      "write the stacked Gantt charts to this SVG file (default: <scenario name>-compare.svg "
      "in the current directory)")("no-gantt", "write no SVG")(
      "json", "print one JSON object instead of the tables");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  po::variables_map vm;
  if (parse_command_line(cmd, "SCENARIO [--json] [--gantt F.svg | --no-gantt]", options, positional,
                         vm)) {
    return 0;
  }

  const dispatcher::Scenario scenario = dispatcher::read_scenario_file(scenario_file);
  std::vector<dispatcher::SimulationResult> runs;
  bool violated = false;
  for (const std::string& policy : dispatcher::policy_names()) {
    dispatcher::SimulationOptions sim_options;
    sim_options.policy = policy;
    sim_options.log_rounds = vm.count("verbose") > 0;
    runs.push_back(dispatcher::simulate(scenario, sim_options));
    for (const auto& v : dispatcher::check_invariants(scenario, runs.back())) {
      spdlog::error("invariant violated ({}): {}", policy, v);
      violated = true;
    }
    if (const int open = runs.back().metrics.actions_not_done; open > 0) {
      spdlog::warn("{}: {} actions not done (reasons in the report)", policy, open);
    }
  }

  if (vm.count("json")) {
    std::cout << dispatcher::report_json(scenario, runs).dump(2) << "\n";
  } else {
    std::cout << dispatcher::format_metrics_table(scenario, runs);
    if (const std::string changes = dispatcher::format_wait_changes(runs); !changes.empty()) {
      std::cout << "\n" << changes;
    }
  }
  if (!vm.count("no-gantt")) {
    if (gantt_file.empty()) gantt_file = scenario.name + "-compare.svg";
    dispatcher::write_gantt_svg(gantt_file, scenario, runs);
    spdlog::info("Gantt charts written to {}", std::filesystem::absolute(gantt_file).string());
  }
  // A violated invariant is a bug of the simulator or a policy, not of the input.
  return violated ? static_cast<int>(planner::ExitCode::kInternalError) : 0;
}

}  // namespace fleetplan::app
