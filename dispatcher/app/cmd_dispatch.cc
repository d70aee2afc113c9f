// fleetplan dispatch SCENARIO --policy P: simulate the scenario under one allocation policy and
// report the metrics (table or JSON), optionally a Gantt chart and the event log.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>
#include <iostream>

#include "dispatcher/app/command.h"
#include "dispatcher/io/scenario_reader.h"
#include "dispatcher/policies/policy.h"
#include "dispatcher/report/event_log.h"
#include "dispatcher/report/gantt_svg.h"
#include "dispatcher/report/json_report.h"
#include "dispatcher/report/metrics_table.h"
#include "dispatcher/sim/simulator.h"
#include "planner/errors.h"

namespace po = boost::program_options;

namespace fleetplan::app {

namespace {

void check_policy(const std::string& policy) {
  const auto names = dispatcher::policy_names();
  if (std::find(names.begin(), names.end(), policy) != names.end()) return;
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw planner::InputError(
      {}, "fleetplan dispatch: unknown policy '" + policy + "' (known: " + known + ")");
}

}  // namespace

int run_dispatch(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string scenario_file, policy = "auction", gantt_file, events_file;
  options.add_options()("scenario", po::value(&scenario_file)->required(), "scenario file (YAML)")(
      "policy,p", po::value(&policy)->default_value(policy),
      "allocation policy: auction (default), auction-paper, greedy or optimal-round")(
      "gantt", po::value(&gantt_file), "write the Gantt chart to this SVG file")(
      "events", po::value(&events_file), "write the event log to this JSON-lines file")(
      "json", "print one JSON object instead of the metrics table");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  po::variables_map vm;
  if (parse_command_line(cmd,
                         "SCENARIO [--policy auction|greedy|optimal-round] [--gantt F.svg] "
                         "[--events F.jsonl] [--json]",
                         options, positional, vm)) {
    return 0;
  }
  check_policy(policy);

  const dispatcher::Scenario scenario = dispatcher::read_scenario_file(scenario_file);
  dispatcher::SimulationOptions sim_options;
  sim_options.policy = policy;
  sim_options.log_rounds = vm.count("verbose") > 0;
  const std::vector<dispatcher::SimulationResult> runs{dispatcher::simulate(scenario, sim_options)};
  const auto violations = dispatcher::check_invariants(scenario, runs.front());
  for (const auto& v : violations) spdlog::error("invariant violated ({}): {}", policy, v);
  if (const int open = runs.front().metrics.actions_not_done; open > 0) {
    spdlog::warn("{}: {} actions not done (reasons in the report)", policy, open);
  }

  if (vm.count("json")) {
    std::cout << dispatcher::report_json(scenario, runs).dump(2) << "\n";
  } else {
    std::cout << dispatcher::format_metrics_table(scenario, runs);
  }
  if (!gantt_file.empty()) {
    dispatcher::write_gantt_svg(gantt_file, scenario, runs);
    spdlog::info("Gantt chart written to {}", gantt_file);
  }
  if (!events_file.empty()) {
    std::ofstream out(events_file);
    if (!out) throw planner::FileError({events_file, 0, 0, ""}, "cannot write " + events_file);
    dispatcher::write_event_log(out, runs.front());
    spdlog::info("{} events written to {}", runs.front().events.size(), events_file);
  }
  // A violated invariant is a bug of the simulator or a policy, not of the input.
  return violations.empty() ? 0 : static_cast<int>(planner::ExitCode::kInternalError);
}

}  // namespace fleetplan::app
