// The `events` section: robot faults, joins and leaves at given times (docs/scenarios.md).
//
//   events:
//     - {time: "09:05", robot: turtlebot1, kind: fail, reason: "lidar fault"}
//     - {time: "09:20", robot: turtlebot1, kind: recover}
//     - {time: 12, robot: ur5_2, kind: join}      # not in the fleet before minute 12
//
// The reader replays each robot's events in time order (ties: file order) and refuses a list
// that does not fit: a fail of a robot already out of service, a recover of one that did not
// fail, a join of one in the fleet (a join is a robot's first event, or follows a leave).
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "dispatcher/io/reader_parts.h"
#include "dispatcher/io/scenario_time.h"

namespace fleetplan::dispatcher {

namespace {

enum class Standing { kInService, kFailed, kAbsent };

FleetEventKind read_kind(const YamlField& field) {
  const std::string kind = field.text();
  if (kind == "fail") return FleetEventKind::kFail;
  if (kind == "recover") return FleetEventKind::kRecover;
  if (kind == "join") return FleetEventKind::kJoin;
  if (kind == "leave") return FleetEventKind::kLeave;
  field.fail("kind must be fail, recover, join, leave or action_failed, got '" + kind + "'");
}

const char* standing_text(Standing standing) {
  switch (standing) {
    case Standing::kInService:
      return "in service";
    case Standing::kFailed:
      return "failed";
    case Standing::kAbsent:
      return "not in the fleet";
  }
  return "?";
}

}  // namespace

std::vector<FleetEvent> read_fleet_events(const YamlField& field, const std::vector<Robot>& robots,
                                          double start_clock, std::vector<ActionFailure>* failures) {
  std::set<std::string> names;
  for (const Robot& robot : robots) names.insert(robot.name);
  std::vector<FleetEvent> events;
  std::vector<YamlField> fields;  // per event, for messages
  for (const YamlField& item : field.items()) {
    if (!item.is_map()) item.fail("expected {time, robot, kind[, reason]}");
    if (failures != nullptr && item.find("kind") && item.require("kind").text() == "action_failed") {
      item.expect_keys({"time", "task", "action", "kind", "reason"});
      ActionFailure failure;
      failure.time = read_time(item.require("time"), start_clock);
      failure.task = item.require("task").text();
      failure.action = item.require("action").text();
      if (auto reason = item.find("reason")) failure.reason = reason->text();
      failures->push_back(std::move(failure));
      continue;
    }
    item.expect_keys({"time", "robot", "kind", "reason"});
    FleetEvent event;
    event.time = read_time(item.require("time"), start_clock);
    const YamlField robot = item.require("robot");
    event.robot = robot.text();
    if (!names.count(event.robot)) {
      std::string known;
      for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
      robot.fail("unknown robot '" + event.robot + "' (robots: " + known + ")");
    }
    event.kind = read_kind(item.require("kind"));
    if (auto reason = item.find("reason")) event.reason = reason->text();
    events.push_back(std::move(event));
    fields.push_back(item);
  }

  std::vector<int> order(events.size());
  for (int i = 0; i < static_cast<int>(order.size()); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return events[a].time < events[b].time; });
  // Replay: a robot whose first event is a join starts outside the fleet.
  std::map<std::string, Standing> standing;
  for (int i : order) {
    const FleetEvent& event = events[i];
    const bool first = !standing.count(event.robot);
    Standing& now = standing[event.robot];
    if (first) now = event.kind == FleetEventKind::kJoin ? Standing::kAbsent : Standing::kInService;
    auto refuse = [&](const char* what) {
      fields[i].require("kind").fail(fmt::format("{} {} at minute {}: it is {} then ({})",
                                                 fields[i].require("kind").text(), event.robot,
                                                 event.time, standing_text(now), what));
    };
    switch (event.kind) {
      case FleetEventKind::kFail:
        if (now != Standing::kInService) refuse("only a robot in service can fail");
        now = Standing::kFailed;
        break;
      case FleetEventKind::kRecover:
        if (now != Standing::kFailed) refuse("only a failed robot can recover");
        now = Standing::kInService;
        break;
      case FleetEventKind::kJoin:
        if (now != Standing::kAbsent) {
          refuse("a join is the robot's first event, or comes after a leave");
        }
        now = Standing::kInService;
        break;
      case FleetEventKind::kLeave:
        if (now == Standing::kAbsent) refuse("it has left already");
        now = Standing::kAbsent;
        break;
    }
  }
  std::vector<FleetEvent> sorted;
  for (int i : order) sorted.push_back(events[i]);
  if (failures != nullptr) {
    std::stable_sort(failures->begin(), failures->end(),
                     [](const ActionFailure& a, const ActionFailure& b) { return a.time < b.time; });
  }
  return sorted;
}

}  // namespace fleetplan::dispatcher
