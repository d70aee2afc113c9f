#include "dispatcher/live/protocol.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <optional>
#include <regex>

#include "dispatcher/decompose/task_planner.h"
#include "dispatcher/io/scenario_error.h"

namespace fleetplan::dispatcher {

namespace {

using Json = nlohmann::ordered_json;

// Replies echo input (a parse error quotes the bad bytes, names come from files): bytes that
// are not UTF-8 become U+FFFD instead of making dump() throw and end the session.
std::string dump_line(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// A YamlField message reads "<path>: <what>"; a missing key is "<path>: missing field 'k'".
// The protocol reports the path on its own, with the missing key appended.
std::pair<std::string, std::string> split_field(const std::string& message) {
  static const std::regex path_re(R"(^([A-Za-z0-9_.\[\]]+): (.*)$)");
  static const std::regex missing_re(R"(missing field '([^']*)')");
  std::string field, text = message;
  std::smatch m;
  if (std::regex_match(message, m, path_re)) {
    field = m[1];
    text = m[2];
  }
  if (std::regex_search(text, m, missing_re)) field += (field.empty() ? "" : ".") + m[1].str();
  return {field, text};
}

std::string optional_text(const YamlField& root, const char* key) {
  const auto field = root.find(key);
  return field ? field->text() : std::string();
}

// Tasks given as a PDDL problem or goal: planned in their own instance (decompose/), at once.
TaskPlannerHook pddl_task_planner(std::shared_ptr<const PlanningScenario> planning) {
  return [planning](const YamlField& field, const PlaceBook& places) {
    PddlTaskFields fields;
    Task task = read_task(field, places, 0, &fields);
    if (!fields.present()) return task;
    const PlannedTask planned =
        plan_task(read_pddl_task(task, fields, *planning), planning->mapping);
    if (!planned.ok) {
      throw LiveError("task", fmt::format("task {} cannot be planned ({}): {}", task.id,
                                          to_string(planned.failure), planned.error));
    }
    spdlog::info("task {}: {} steps planned in {:.3f}s", task.id, planned.plan.size(),
                 planned.planning_seconds);
    task.graph = planned.graph;
    return task;
  };
}

}  // namespace

Json command_json(const Command& c) {
  Json j;
  j["time"] = c.time;
  j["command"] = to_string(c.kind);
  if (!c.robot.empty()) j["robot"] = c.robot;
  j["task"] = c.task;
  if (!c.action.empty()) j["action"] = c.action;
  switch (c.kind) {
    case CommandKind::kAssign:
    case CommandKind::kGoto:
    case CommandKind::kStart:
      j["capability"] = c.capability;
      j["at"] = {c.at.point.x, c.at.point.y};
      if (!c.at.name.empty()) j["place"] = c.at.name;
      if (c.kind == CommandKind::kAssign) j["duration"] = c.duration;
      if (c.kind == CommandKind::kStart) j["duration"] = c.remaining;
      j["emergency"] = c.emergency;
      break;
    case CommandKind::kPreempt:
    case CommandKind::kResume:
      j["remaining"] = c.remaining;
      break;
    case CommandKind::kCancel:
    case CommandKind::kUnassignable:
    case CommandKind::kDeadlineMissed:
      j["reason"] = c.reason;
      break;
    case CommandKind::kTaskDone:
      break;
  }
  return j;
}

LiveSession::LiveSession(Fleet fleet, const LiveOptions& options)
    : map_(fleet.scenario.map),
      places_(std::move(fleet.places)),
      dispatcher_(fleet.scenario, options) {
  if (fleet.planning) plan_task_ = pddl_task_planner(fleet.planning);
}

std::string LiveSession::error_reply(const std::string& field, const std::string& message,
                                     int column) const {
  Json j;
  j["time"] = dispatcher_.now();
  j["command"] = "error";
  j["line"] = line_number_;
  if (column > 0) j["column"] = column;
  j["field"] = field;
  j["message"] = message;
  return dump_line(j);
}

std::vector<std::string> LiveSession::handle_line(std::string_view line) {
  ++line_number_;
  std::vector<std::string> out;
  const auto first = line.find_first_not_of(" \t\r");
  if (first == std::string_view::npos || line[first] == '#') return out;
  if (ended_) {
    out.push_back(error_reply("event", "the session has ended", 0));
    return out;
  }
  // Strict JSON first (yaml-cpp, which reads the fields, would accept more than JSON).
  try {
    const auto parsed = nlohmann::json::parse(line);
    if (!parsed.is_object()) {
      out.push_back(error_reply("", "expected a JSON object per line", 1));
      return out;
    }
  } catch (const nlohmann::json::parse_error& e) {
    out.push_back(error_reply("", std::string("not JSON: ") + e.what(), static_cast<int>(e.byte)));
    return out;
  }
  try {
    const YamlField root = parse_yaml(line, fmt::format("stdin:{}", line_number_));
    apply(root, &out);
  } catch (const LiveError& e) {
    out.clear();
    out.push_back(error_reply(e.field(),
                              e.message().substr(e.field().empty() ? 0 : e.field().size() + 2), 0));
  } catch (const planner::InputError& e) {
    out.clear();
    const auto [field, text] = split_field(e.message());
    out.push_back(error_reply(field, text, e.where().column));
  }
  // Whatever the inputs so far made happen goes out, also after an error in a later field.
  for (const Command& c : dispatcher_.take_commands()) out.push_back(dump_line(command_json(c)));
  return out;
}

void LiveSession::apply(const YamlField& root, std::vector<std::string>* out) {
  (void)out;
  const std::string event = root.require("event").text();
  std::optional<double> time;
  if (auto t = root.find("time")) time = t->number();
  const auto advance = [&] {
    if (time) dispatcher_.advance_to(*time);
  };
  const PlaceBook places{&map_, places_};
  if (event == "tick") {
    root.expect_keys({"event", "time"});
    root.require("time");
    advance();
  } else if (event == "task") {
    root.expect_keys({"event", "time", "task"});
    const YamlField field = root.require("task");
    Task task;
    if (field.is_map() && !field.find("actions") && plan_task_) {
      task = plan_task_(field, places);
    } else {
      task = read_task(field, places, 0);
    }
    advance();
    dispatcher_.release_task(std::move(task));
  } else if (event == "arrived") {
    root.expect_keys({"event", "time", "robot", "task", "action"});
    const std::string robot = root.require("robot").text();
    advance();
    dispatcher_.arrived(robot);
  } else if (event == "finished") {
    root.expect_keys({"event", "time", "robot", "task", "action"});
    const std::string robot = root.require("robot").text();
    advance();
    dispatcher_.finished(robot, optional_text(root, "task"), optional_text(root, "action"));
  } else if (event == "failed") {
    root.expect_keys({"event", "time", "robot", "task", "action", "reason"});
    const std::string robot = root.require("robot").text();
    advance();
    dispatcher_.failed(robot, optional_text(root, "reason"), optional_text(root, "task"),
                       optional_text(root, "action"));
  } else if (event == "robot_joined") {
    root.expect_keys({"event", "time", "robot"});
    Robot robot = read_robot(root.require("robot"), places);
    advance();
    dispatcher_.robot_joined(std::move(robot));
  } else if (event == "robot_left") {
    root.expect_keys({"event", "time", "robot", "reason"});
    const std::string robot = root.require("robot").text();
    const std::string reason = optional_text(root, "reason");
    advance();
    dispatcher_.robot_left(robot, reason.empty() ? "robot left" : reason);
  } else if (event == "position") {
    root.expect_keys({"event", "time", "robot", "position"});
    const std::string robot = root.require("robot").text();
    const Location at = read_place(root.require("position"), places);
    advance();
    dispatcher_.position(robot, at.point);
  } else if (event == "end") {
    root.expect_keys({"event", "time"});
    advance();
    ended_ = true;
  } else {
    root.require("event").fail(
        "unknown event '" + event +
        "' (tick, task, arrived, finished, failed, robot_joined, robot_left, position, end)");
  }
}

std::string LiveSession::summary() {
  const SimulationResult result = dispatcher_.finish();
  const Metrics& m = result.metrics;
  Json j;
  j["time"] = dispatcher_.now();
  j["command"] = "summary";
  j["policy"] = result.policy;
  j["tasks_done"] = m.tasks_done;
  j["tasks_total"] = m.tasks_total;
  j["total_wait"] = m.total_wait;
  j["total_travel"] = m.total_travel;
  j["total_busy"] = m.total_busy;
  Json robots = Json::array();
  for (const RobotMetrics& r : m.robots) {
    robots.push_back({{"robot", r.robot},
                      {"wait", r.wait},
                      {"travel", r.travel},
                      {"busy", r.busy},
                      {"actions_done", r.actions_done}});
  }
  j["robots"] = std::move(robots);
  ended_ = true;
  return dump_line(j);
}

}  // namespace fleetplan::dispatcher
