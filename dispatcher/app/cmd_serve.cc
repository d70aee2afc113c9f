// fleetplan serve [--policy P] [FLEET-or-SCENARIO]: live dispatch over JSON lines - events in on
// stdin, dispatch commands out on stdout, one object per line (docs/live.md). Logs go to
// stderr; a bad input line gets an error reply on stdout and the server carries on. At the end
// of the input (or an `end` event) a summary line is written.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>
#include <string>

#include "dispatcher/app/command.h"
#include "dispatcher/live/protocol.h"
#include "dispatcher/policies/policy.h"
#include "planner/errors.h"

namespace po = boost::program_options;

namespace fleetplan::app {

int run_serve(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string fleet_file, policy = "auction";
  options.add_options()("fleet", po::value(&fleet_file),
                        "fleet file or scenario (YAML): robots, named locations, tasks released "
                        "as the clock passes them; without it the fleet starts empty")(
      "policy,p", po::value(&policy)->default_value(policy),
      "allocation policy: auction (default), auction-paper, greedy or optimal-round")(
      "no-summary", "do not write the summary line at the end");
  po::positional_options_description positional;
  positional.add("fleet", 1);
  po::variables_map vm;
  if (parse_command_line(cmd,
                         "[FLEET-or-SCENARIO] [--policy auction|greedy|optimal-round]\n\n"
                         "Reads events as JSON lines on stdin, writes dispatch commands as JSON "
                         "lines on stdout\n(protocol: docs/live.md).",
                         options, positional, vm)) {
    return 0;
  }
  const auto names = dispatcher::policy_names();
  if (std::find(names.begin(), names.end(), policy) == names.end()) {
    throw planner::InputError({}, "fleetplan serve: unknown policy '" + policy + "'");
  }
  dispatcher::Fleet fleet;
  if (!fleet_file.empty()) fleet = dispatcher::read_fleet_file(fleet_file);
  spdlog::info("serving {} robot(s) under {}; reading events from stdin",
               fleet.scenario.robots.size(), policy);
  dispatcher::LiveOptions live_options;
  live_options.policy = policy;
  dispatcher::LiveSession session(std::move(fleet), live_options);

  // A bridge reads each reply as soon as it is written: flush after every input line.
  std::string line;
  while (!session.ended() && dispatcher::read_event_line(std::cin, line)) {
    for (const std::string& out : session.handle_line(line)) std::cout << out << "\n";
    std::cout.flush();
  }
  if (!vm.count("no-summary")) std::cout << session.summary() << "\n" << std::flush;
  return 0;
}

}  // namespace fleetplan::app
