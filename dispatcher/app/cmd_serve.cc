// fleetplan serve [--policy P] [FLEET-or-SCENARIO]: live dispatch over JSON lines - events in on
// stdin, dispatch commands out on stdout, one object per line (docs/live.md). Logs go to
// stderr; a bad input line gets an error reply on stdout and the server carries on. At the end
// of the input (or an `end` event) a summary line is written.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <string>

#include "dispatcher/app/command.h"
#include "dispatcher/live/durable_session.h"
#include "dispatcher/live/line_batches.h"
#include "dispatcher/live/protocol.h"
#include "dispatcher/policies/policy.h"
#include "planner/errors.h"

namespace po = boost::program_options;

namespace fleetplan::app {

int run_serve(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string fleet_file, policy = "auction";
  std::size_t compact_after = 256;
  std::uint64_t snapshot_after = dispatcher::DurableSession::kSnapshotAfter;
  options.add_options()("fleet", po::value(&fleet_file),
                        "fleet file or scenario (YAML): robots, named locations, tasks released "
                        "as the clock passes them; without it the fleet starts empty")(
      "policy,p", po::value(&policy)->default_value(policy),
      "allocation policy: auction (default), auction-paper, greedy or optimal-round")(
      "no-summary", "do not write the summary line at the end")(
      "state", po::value<std::string>(),
      "durable state: a journal file; every input line is made durable before its replies are "
      "written, and a server restarted with the same file resumes where it was (docs/live.md)")(
      "compact-after", po::value(&compact_after)->default_value(compact_after),
      "let finished tasks go once this many have finished since the last time (and a quarter "
      "of those listed): memory stays flat; the summary still covers the whole session; 0: "
      "never (docs/live.md, \"Compaction\")")(
      "snapshot-after", po::value(&snapshot_after)->default_value(snapshot_after),
      "with --state: write a snapshot of the session and start the journal afresh every this "
      "many lines, so the state file stays small and a restart is quick; 0: never (a session "
      "with a world is not snapshotted yet)");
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
  // Read once: with --state the journal is bound to this text (and to no file: the empty fleet).
  const std::string fleet_text =
      fleet_file.empty() ? std::string() : planner::read_text_file(fleet_file, "fleet file");
  if (!fleet_file.empty()) fleet = dispatcher::read_fleet(fleet_text, fleet_file);
  spdlog::info("serving {} robot(s) under {}; reading events from stdin",
               fleet.scenario.robots.size(), policy);
  dispatcher::LiveOptions live_options;
  live_options.policy = policy;
  live_options.compact_after = compact_after;
  // A bridge reads each reply as soon as it is written: flush after every input line.
  const auto write = [](const std::vector<std::string>& lines) {
    for (const std::string& out : lines) std::cout << out << "\n";
    std::cout.flush();
  };
  // The lines that have arrived, in batches (line_batches.h): with --state one fsync each.
  dispatcher::LineBatches input(STDIN_FILENO, dispatcher::LiveSession::kMaxLineBytes,
                                dispatcher::DurableSession::kMaxBatch,
                                dispatcher::LiveSession::kMaxLineBytes);
  std::vector<std::string> lines;
  if (vm.count("state")) {
    dispatcher::DurableSession session(std::move(fleet), live_options,
                                       vm["state"].as<std::string>(), fleet_text, snapshot_after);
    write(session.resume_lines());
    while (!session.ended() && input.next(lines)) session.handle_lines(lines, write);
    if (!vm.count("no-summary")) write({session.summary()});
    return 0;
  }
  dispatcher::LiveSession session(std::move(fleet), live_options);
  while (!session.ended() && input.next(lines)) session.handle_lines(lines, write);
  if (!vm.count("no-summary")) write({session.summary()});
  return 0;
}

}  // namespace fleetplan::app
