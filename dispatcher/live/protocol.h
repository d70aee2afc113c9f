// The JSON-lines protocol of `fleetplan serve` (the reference is docs/live.md).
//
// In: one JSON object per line, `"event"` says which: tick, task, arrived, finished, failed,
// robot_joined, robot_left, position, end. Any event may carry `"time"` (minutes; the clock
// moves there first). Out: one JSON object per line, `"command"` says which: assign, goto,
// start, preempt, resume, cancel, unassignable, task_done, deadline_missed - and the replies
// error (a line that cannot be applied, naming the field) and summary (at the end).
// A bad line never stops the session: it gets an error reply and the next line is read.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "dispatcher/io/yaml_field.h"
#include "dispatcher/live/fleet_reader.h"
#include "dispatcher/live/live_dispatcher.h"

namespace fleetplan::dispatcher {

nlohmann::ordered_json command_json(const Command& command);

// A task event whose task has no `actions` but a PDDL problem or goal goes to this hook
// (fleetplan serve installs one once per-task planning exists); it returns the task with its
// action graph or throws an InputError (ScenarioError naming the field, or the planner's).
using TaskPlannerHook = std::function<Task(const YamlField& task, const PlaceBook& places)>;

class LiveSession {
 public:
  LiveSession(Fleet fleet, const LiveOptions& options);

  // One input line -> the lines to write (commands, or one error reply). Blank lines and lines
  // starting with '#' are ignored. Never throws for bad input.
  std::vector<std::string> handle_line(std::string_view line);
  bool ended() const { return ended_; }  // after an `end` event
  // The summary reply: tasks done, total wait (the paper's metric) and per-robot figures.
  // Ends the session.
  std::string summary();

  void set_task_planner(TaskPlannerHook hook) { plan_task_ = std::move(hook); }
  LiveDispatcher& dispatcher() { return dispatcher_; }

 private:
  void apply(const YamlField& root, std::vector<std::string>* out);
  std::string error_reply(const std::string& field, const std::string& message, int column) const;

  Map map_;  // the fleet's map, owned here so that places stay valid
  std::map<std::string, Location> places_;
  LiveDispatcher dispatcher_;
  TaskPlannerHook plan_task_;
  int line_number_ = 0;
  bool ended_ = false;
};

}  // namespace fleetplan::dispatcher
