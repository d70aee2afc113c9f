// A scenario: the fleet, the map, the tasks and their release times, and run settings.
// Read from YAML by io/scenario_reader.h; the reference of every field is in README.md.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dispatcher/model/road_map.h"
#include "dispatcher/model/robot.h"
#include "dispatcher/model/task.h"

namespace fleetplan::dispatcher {

struct AuctionSettings {
  // Bid increment slack of eq. 12; the paper suggests epsilon < 1/n (n = number of robots).
  // <= 0 means "use 1 / (n + 1)".
  double epsilon = 0;
};

// A change in the fleet at a given minute (the scenario's `events` section, docs/scenarios.md):
// a robot fails (out of service, its actions go back on offer), recovers (back in service where
// it stopped), joins (enters at its `position`; a robot whose first event is a join is not in
// the fleet before it) or leaves (out of service; it may join again).
enum class FleetEventKind { kFail, kRecover, kJoin, kLeave };

struct FleetEvent {
  double time = 0;
  std::string robot;  // a name of `robots`
  FleetEventKind kind = FleetEventKind::kFail;
  std::string reason;  // free text for reports; may be empty
};

// An action fails (the scenario's `events` with kind action_failed, docs/world.md): if the
// task's action of that name is executing at `time`, it stops there and its effects do not
// happen; its task is planned again from the world (a goal task) or the action is offered again.
struct ActionFailure {
  double time = 0;
  std::string task;    // a task id
  std::string action;  // an action name of its graph
  std::string reason;  // free text; may be empty
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_file;  // for messages
  Map map;
  std::vector<Robot> robots;
  std::vector<Task> tasks;         // sorted by release time by the reader
  std::vector<FleetEvent> events;  // robot faults, joins and leaves, sorted by time by the reader
  std::vector<ActionFailure> action_failures;  // sorted by time by the reader
  // Per capability: the probability that an execution of an action needing it fails (at its
  // end; drawn with `seed`). Empty: nothing fails by chance.
  std::map<std::string, double> failure_probability;
  AuctionSettings auction;
  std::uint64_t seed = 1;   // for anything random in a run (ties are broken deterministically)
  double time_limit = 1e9;  // simulated minutes after which the run stops (reported)
};

}  // namespace fleetplan::dispatcher
