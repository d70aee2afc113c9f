#include "dispatcher/live/protocol.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <iterator>
#include <optional>
#include <regex>
#include <set>
#include <vector>

#include "dispatcher/pipeline/release_planner.h"
#include "dispatcher/io/scenario_error.h"

namespace fleetplan::dispatcher {

namespace {

using Json = nlohmann::ordered_json;

struct TooDeep {};  // thrown by the parser's callback past kMaxDepth
struct DuplicateKey {  // thrown by the parser's callback: JSON would keep only one of them
  std::string key;
};

// The line's one parse is nlohmann's (strict JSON, within the limits); its fields are read
// through YamlField (the scenario reader's checks and messages), on this tree made from it.
// Numbers keep nlohmann's text of them (the shortest that reads back the same double).
YAML::Node yaml_of(const Json& j) {
  switch (j.type()) {
    case Json::value_t::object: {
      YAML::Node node(YAML::NodeType::Map);
      for (const auto& [key, value] : j.items()) node[key] = yaml_of(value);
      return node;
    }
    case Json::value_t::array: {
      YAML::Node node(YAML::NodeType::Sequence);
      for (const Json& item : j) node.push_back(yaml_of(item));
      return node;
    }
    case Json::value_t::string:
      return YAML::Node(j.get<std::string>());
    case Json::value_t::null:
      return YAML::Node(YAML::NodeType::Null);
    default:  // numbers, booleans
      return YAML::Node(j.dump());
  }
}

// The column of `field` ("task.actions[0].duration") in the line, for an error reply: the tree
// made from the JSON has no positions, so the line is read again - for errors only. A field
// that is missing: the column of the deepest part there is (the map it is missing from).
int column_of(std::string_view line, const std::string& field) {
  const auto column = [](const YAML::Node& n) {
    return n.Mark().is_null() ? 0 : n.Mark().column + 1;
  };
  try {
    YAML::Node node = YAML::Load(std::string(line));
    static const std::regex part_re(R"(([^.\[\]]+)|\[(\d+)\])");
    for (auto it = std::sregex_iterator(field.begin(), field.end(), part_re);
         it != std::sregex_iterator(); ++it) {
      YAML::Node next;
      if ((*it)[1].matched) {
        if (!node.IsMap() || !node[(*it)[1].str()]) return column(node);
        next = node[(*it)[1].str()];
      } else {
        const std::size_t index = std::stoul((*it)[2].str());
        if (!node.IsSequence() || index >= node.size()) return column(node);
        next = node[index];
      }
      node.reset(next);
    }
    return column(node);
  } catch (const std::exception&) {
    return 0;
  }
}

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
    case CommandKind::kReplanned:
    case CommandKind::kTaskFailed:
      j["reason"] = c.reason;
      break;
    case CommandKind::kTaskDone:
      break;
  }
  return j;
}

LiveSession::LiveSession(Fleet fleet, LiveOptions options)
    : map_(fleet.scenario.map), places_(std::move(fleet.places)), planning_(fleet.planning) {
  if (planning_) {
    // The file's PDDL tasks are planned ahead (a chain through the predicted world, as in a
    // simulation), and every PDDL task is given its plan at its release: from the world as it
    // is then, when it is a goal (pipeline/release_planner.h).
    ReleasePlanner::Options planning;
    planning.threads = planning_->planner_threads;
    planning.world = world_of(*planning_);  // planning latency: none (planning takes wall time)
    planning.keep_world = true;
    planner_ = std::make_unique<ReleasePlanner>(fleet.scenario, planning_->requests,
                                                planning_->mapping, planning);
    options.task_source = planner_->source();
    options.replan = planner_->replanner();
  }
  dispatcher_ = std::make_unique<LiveDispatcher>(fleet.scenario, options);
}

LiveSession::~LiveSession() = default;

std::string LiveSession::number(std::string line) {
  // {"n":7,...}: every line the server writes has its number, so that a bridge that gets lines
  // again (after a restart) can tell which it has seen.
  return fmt::format("{{\"n\":{},{}", ++written_, std::string_view(line).substr(1));
}

std::string LiveSession::error_reply(const std::string& field, const std::string& message,
                                     int column) const {
  Json j;
  j["time"] = dispatcher_->now();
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
    out.push_back(number(error_reply("event", "the session has ended", 0)));
    return out;
  }
  if (line.size() > kMaxLineBytes) {
    out.push_back(number(
        error_reply("", fmt::format("the line is longer than {} bytes", kMaxLineBytes), 0)));
    return out;
  }
  // The line's one parse: strict JSON within the limits - nesting, numbers a double holds, each
  // key once (docs/live.md, "Limits"). Its fields are then read from that tree (yaml_of).
  Json parsed;
  try {
    std::vector<std::set<std::string>> keys;  // per open object, the keys so far
    const Json::parser_callback_t check = [&keys](int level, Json::parse_event_t event,
                                                  Json& value) {
      if (level > kMaxDepth) throw TooDeep();
      if (event == Json::parse_event_t::object_start) keys.emplace_back();
      if (event == Json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
      if (event == Json::parse_event_t::key && !keys.empty() &&
          !keys.back().insert(value.get<std::string>()).second) {
        throw DuplicateKey{value.get<std::string>()};
      }
      return true;
    };
    parsed = Json::parse(line, check);
    if (!parsed.is_object()) {
      out.push_back(number(error_reply("", "expected a JSON object per line", 1)));
      return out;
    }
    // Exactly once (docs/live.md, "Durable state"): a repeated `seq` is acknowledged only.
    if (const auto seq = parsed.find("seq"); seq != parsed.end()) {
      if (!seq->is_number_unsigned() || seq->get<std::uint64_t>() == 0) {
        out.push_back(number(error_reply("seq", "expected a sequence number (an integer >= 1)", 0)));
        return out;
      }
      const std::uint64_t n = seq->get<std::uint64_t>();
      if (n <= last_seq_) {
        Json ack;
        ack["time"] = dispatcher_->now();
        ack["command"] = "ack";
        ack["seq"] = n;
        ack["duplicate"] = true;
        out.push_back(number(dump_line(ack)));
        return out;
      }
      last_seq_ = n;  // answered now, whatever the answer
    }
  } catch (const nlohmann::json::parse_error& e) {
    out.push_back(
        number(error_reply("", std::string("not JSON: ") + e.what(), static_cast<int>(e.byte))));
    return out;
  } catch (const nlohmann::json::exception& e) {  // a number out of range: 1e400
    out.push_back(
        number(error_reply("", std::string("not a JSON line fleetplan reads: ") + e.what(), 0)));
    return out;
  } catch (const TooDeep&) {
    out.push_back(number(error_reply("", fmt::format("nested deeper than {} levels", kMaxDepth), 0)));
    return out;
  } catch (const DuplicateKey& d) {
    out.push_back(number(error_reply(d.key, "duplicate field", 0)));
    return out;
  }
  try {
    if (!apply_position(parsed)) {
      const YamlField root(
          std::make_shared<const ScenarioSource>(fmt::format("stdin:{}", line_number_), line),
          yaml_of(parsed), "");
      apply(root, &out);
    }
  } catch (const LiveError& e) {
    out.clear();
    out.push_back(error_reply(e.field(),
                              e.message().substr(e.field().empty() ? 0 : e.field().size() + 2), 0));
  } catch (const planner::InputError& e) {
    out.clear();
    const auto [field, text] = split_field(e.message());
    out.push_back(
        error_reply(field, text, e.where().column > 0 ? e.where().column : column_of(line, field)));
  } catch (const std::exception& e) {
    // A bug, not the input's fault - still no line ends the session: it is reported, logged,
    // and the next line is read.
    spdlog::error("line {}: internal error: {}", line_number_, e.what());
    out.clear();
    out.push_back(error_reply("", std::string("internal error: ") + e.what(), 0));
  }
  // Whatever the inputs so far made happen goes out, also after an error in a later field.
  for (const Command& c : dispatcher_->take_commands()) out.push_back(dump_line(command_json(c)));
  for (std::string& o : out) o = number(std::move(o));
  return out;
}

// Most lines of a busy fleet are positions: one of the plain shape - a robot's name, [x, y] as two
// numbers, no road map - is applied from the parsed line itself, as apply() would apply it (the
// same checks, the same order: the clock first, then the robot); any other shape goes through
// apply(), which reads it the same or says what is wrong. False: not applied.
bool LiveSession::apply_position(const Json& parsed) {
  const auto event = parsed.find("event");
  if (event == parsed.end() || !event->is_string() ||
      event->get_ref<const std::string&>() != "position" || map_.is_road_map()) {
    return false;
  }
  const auto plain_number = [](const Json& j) {
    if (!j.is_number()) return false;
    const double v = j.get<double>();
    return std::isfinite(v) && std::abs(v) <= YamlField::kMaxMagnitude;
  };
  for (const auto& [key, value] : parsed.items()) {
    if (key != "event" && key != "time" && key != "seq" && key != "robot" && key != "position") {
      return false;
    }
    if (key == "time" && !plain_number(value)) return false;
  }
  const auto robot = parsed.find("robot");
  const auto position = parsed.find("position");
  if (robot == parsed.end() || !robot->is_string() || position == parsed.end() ||
      !position->is_array() || position->size() != 2 || !plain_number((*position)[0]) ||
      !plain_number((*position)[1])) {
    return false;
  }
  const Point point{(*position)[0].get<double>(), (*position)[1].get<double>()};
  if (const auto time = parsed.find("time"); time != parsed.end()) {
    dispatcher_->advance_to(time->get<double>());
  }
  dispatcher_->position(robot->get_ref<const std::string&>(), point);
  return true;
}

void LiveSession::apply(const YamlField& root, std::vector<std::string>* out) {
  const std::string event = root.require("event").text();
  std::optional<double> time;
  if (auto t = root.find("time")) time = t->number();
  const auto advance = [&] {
    if (time) dispatcher_->advance_to(*time);
  };
  const PlaceBook places{&map_, places_};
  if (event == "tick") {
    root.expect_keys({"event", "time", "seq"});
    root.require("time");
    advance();
  } else if (event == "task") {
    root.expect_keys({"event", "time", "seq", "task"});
    release(root.require("task"), places, advance);
  } else if (event == "arrived") {
    root.expect_keys({"event", "time", "seq", "robot", "task", "action"});
    const std::string robot = root.require("robot").text();
    advance();
    dispatcher_->arrived(robot);
  } else if (event == "finished") {
    root.expect_keys({"event", "time", "seq", "robot", "task", "action"});
    const std::string robot = root.require("robot").text();
    advance();
    dispatcher_->finished(robot, optional_text(root, "task"), optional_text(root, "action"));
  } else if (event == "failed") {
    root.expect_keys({"event", "time", "seq", "robot", "task", "action", "reason", "observed"});
    const std::string robot = root.require("robot").text();
    const std::string task = optional_text(root, "task"), action = optional_text(root, "action");
    // What the robot saw (the tray is not where the plan said): in the world before the task
    // is planned again.
    std::vector<planner::GroundAtom> set, clear;
    if (auto observed = root.find("observed")) {
      world("observed");
      observed->expect_keys({"set", "clear"});
      if (auto f = observed->find("set")) set = facts_of(*f);
      if (auto f = observed->find("clear")) clear = facts_of(*f);
    }
    advance();
    dispatcher_->check_report(robot, task, action);
    if (planner_ && (!set.empty() || !clear.empty())) observe(set, clear);
    dispatcher_->failed(robot, optional_text(root, "reason"), task, action);
  } else if (event == "observe") {
    root.expect_keys({"event", "time", "seq", "set", "clear"});
    world("event");  // an error without one
    std::vector<planner::GroundAtom> set, clear;
    if (auto f = root.find("set")) set = facts_of(*f);
    if (auto f = root.find("clear")) clear = facts_of(*f);
    advance();
    observe(set, clear);
  } else if (event == "world") {
    root.expect_keys({"event", "time", "seq"});
    world("event");
    advance();
    out->push_back(world_reply());
  } else if (event == "robot_joined") {
    root.expect_keys({"event", "time", "seq", "robot"});
    Robot robot = read_robot(root.require("robot"), places);
    advance();
    dispatcher_->robot_joined(std::move(robot));
  } else if (event == "robot_left") {
    root.expect_keys({"event", "time", "seq", "robot", "reason"});
    const std::string robot = root.require("robot").text();
    const std::string reason = optional_text(root, "reason");
    advance();
    dispatcher_->robot_left(robot, reason.empty() ? "robot left" : reason);
  } else if (event == "position") {
    root.expect_keys({"event", "time", "seq", "robot", "position"});
    const std::string robot = root.require("robot").text();
    const Location at = read_place(root.require("position"), places);
    advance();
    dispatcher_->position(robot, at.point);
  } else if (event == "end") {
    root.expect_keys({"event", "time", "seq"});
    advance();
    ended_ = true;
  } else {
    root.require("event").fail(
        "unknown event '" + event +
        "' (tick, task, arrived, finished, failed, robot_joined, robot_left, position, "
        "observe, world, end)");
  }
}

void LiveSession::release(const YamlField& field, const PlaceBook& places,
                          const std::function<void()>& advance) {
  PddlTaskFields pddl;
  Task task = read_task(field, places, 0, planning_ ? &pddl : nullptr);
  if (dispatcher_->has_task(task.id)) {
    field.require("id").fail("task " + task.id + " was released before");
  }
  if (!pddl.present()) {
    advance();
    dispatcher_->release_task(std::move(task));
    return;
  }
  // A problem file or a goal: planned at its release in its own plan instance (a goal from the
  // world as it is); a task that cannot be planned gets task_failed with the planner's reason.
  TaskPlanRequest request = read_pddl_task(task, pddl, *planning_);
  advance();
  planner_->add_request(std::move(request));
  dispatcher_->release_task(std::move(task), /*planned_at_release=*/true);
}

void LiveSession::observe(const std::vector<planner::GroundAtom>& set,
                          const std::vector<planner::GroundAtom>& clear) {
  planner_->observe(dispatcher_->progress(), set, clear);
  observations_.push_back({dispatcher_->event_count(), planner_->shared_world(), set, clear});
}

ReleasePlanner& LiveSession::world(const char* field) const {
  if (!planner_ || !planner_->has_shared_world()) {
    throw LiveError(field,
                    "this session keeps no world: serve a planning scenario whose domain is "
                    "classical (docs/world.md)");
  }
  return *planner_;
}

std::vector<planner::GroundAtom> LiveSession::facts_of(const YamlField& field) const {
  std::vector<planner::GroundAtom> out;
  for (const YamlField& item : field.items()) {
    try {
      out.push_back(world("event").parse_fact(item.text()));
    } catch (const WorldError& e) {
      item.fail(e.message());
    }
  }
  return out;
}

std::string LiveSession::world_reply() const {
  Json j;
  j["time"] = dispatcher_->now();
  j["command"] = "world";
  const RunProgress progress = dispatcher_->progress();
  j["facts"] = planner_->facts(progress);
  // The steps under way (held, travelling, executing): their effects are still to come.
  Json steps = Json::array();
  const Scenario& s = dispatcher_->scenario();
  for (const auto& [t, a] : progress.in_flight) {
    const Action& action = dispatcher_->action(t, a);
    if (action.step.empty()) continue;
    steps.push_back({{"task", s.tasks[t].id}, {"action", action.name}, {"step", action.step}});
  }
  j["in_flight"] = std::move(steps);
  return dump_line(j);
}

void LiveSession::handle_lines(const std::vector<std::string>& lines, const ReplySink& sink) {
  for (const std::string& line : lines) {
    if (ended_) break;
    const std::vector<std::string> replies = handle_line(line);
    if (!replies.empty()) sink(replies);
  }
}

std::vector<std::string> LiveSession::handle_lines(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  handle_lines(lines, [&](const std::vector<std::string>& replies) {
    out.insert(out.end(), replies.begin(), replies.end());
  });
  return out;
}

std::string LiveSession::summary() {
  if (dispatcher_->compactions() > 0) {
    spdlog::info("compaction: {} finished task(s) let go in {} compaction(s)",
                 dispatcher_->tasks_compacted(), dispatcher_->compactions());
  }
  const SimulationResult result = dispatcher_->finish();
  const Metrics& m = result.metrics;
  Json j;
  j["time"] = dispatcher_->now();
  j["command"] = "summary";
  j["policy"] = result.policy;
  j["tasks_done"] = m.tasks_done;
  j["tasks_total"] = m.tasks_total;
  j["total_wait"] = m.total_wait;
  j["total_travel"] = m.total_travel;
  j["total_busy"] = m.total_busy;
  j["action_failures"] = m.action_failures;
  j["replans"] = m.replans;
  j["tasks_recovered"] = m.tasks_recovered;
  Json robots = Json::array();
  for (const RobotMetrics& r : m.robots) {
    robots.push_back({{"robot", r.robot},
                      {"wait", r.wait},
                      {"travel", r.travel},
                      {"busy", r.busy},
                      {"actions_done", r.actions_done}});
  }
  j["robots"] = std::move(robots);
  if (planner_ && planner_->has_world()) {
    // As after a simulated run (fleetplan run): the steps replayed on the world, the invariants.
    // A bug in the check must not cost the bridge its summary: it is reported in it instead.
    try {
      const Scenario dispatched = planner_->planned_scenario(dispatcher_->scenario(), 0);
      const ExecutionReport check = check_execution(
          dispatched, planner_->world_tasks(dispatcher_->scenario()), result, observations_);
      std::vector<std::string> violations =
          check_invariants(dispatched, result, /*listed_durations=*/false);
      violations.insert(violations.end(), check.violations.begin(), check.violations.end());
      for (const std::string& v : violations) spdlog::warn("execution check: {}", v);
      j["execution_check"] = {
          {"steps", check.steps}, {"goals", check.goals}, {"violations", violations}};
    } catch (const std::exception& e) {
      spdlog::error("execution check: internal error: {}", e.what());
      j["execution_check"] = {{"error", std::string("internal error: ") + e.what()}};
    }
  }
  ended_ = true;
  return number(dump_line(j));
}

}  // namespace fleetplan::dispatcher
