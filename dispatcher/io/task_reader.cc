// The `tasks` section: each task, its actions and their ordering (the task's action graph).
#include <fmt/format.h>

#include <map>
#include <set>
#include <stdexcept>

#include "dispatcher/io/reader_parts.h"
#include "dispatcher/io/scenario_time.h"

namespace fleetplan::dispatcher {

namespace {

Priority read_priority(const YamlField& field) {
  const std::string value = field.text();
  if (value == "normal" || value == "1") return Priority::kNormal;
  if (value == "emergency" || value == "2") return Priority::kEmergency;
  field.fail("priority must be normal, emergency, 1 or 2, got '" + value + "'");
}

// `after: pick` or `after: [pick, load]`: the names, each with its field for messages.
std::vector<YamlField> dependency_fields(const YamlField& field) {
  if (field.is_scalar()) return {field};
  return field.items();
}

Action read_action(const YamlField& field, const PlaceBook& places) {
  field.expect_keys({"name", "capability", "at", "duration", "group", "robot_type", "after"});
  Action action;
  const YamlField capability = field.require("capability");
  action.capability = capability.text();
  if (action.capability.empty()) capability.fail("a capability must not be empty");
  // A task of one action rarely needs a name: the capability serves.
  action.name = action.capability;
  if (auto name = field.find("name")) {
    action.name = name->text();
    if (action.name.empty()) name->fail("an action name must not be empty");
  }
  action.location = read_place(field.require("at"), places);
  action.duration = read_duration(field.require("duration"));
  if (auto group = field.find("group")) action.binding_group = group->text();
  if (auto type = field.find("robot_type")) action.robot_type = type->text();
  return action;
}

}  // namespace

Task read_task(const YamlField& field, const PlaceBook& places, double start_clock,
               PddlTaskFields* pddl) {
  field.expect_keys({"id", "description", "release", "deadline", "priority", "price_base",
                     "actions", "problem", "goal", "durations", "planner"});
  Task task;
  const YamlField id = field.require("id");
  task.id = id.text();
  if (task.id.empty()) id.fail("a task id must not be empty");
  if (auto description = field.find("description")) task.description = description->text();
  if (auto release = field.find("release")) task.release = read_time(*release, start_clock);
  if (auto deadline = field.find("deadline")) {
    task.deadline = read_time(*deadline, start_clock);
    if (task.deadline < task.release) {
      deadline->fail(fmt::format("deadline (minute {}) is before the release (minute {})",
                                 task.deadline, task.release));
    }
  }
  if (auto priority = field.find("priority")) task.priority = read_priority(*priority);
  if (auto price = field.find("price_base")) {
    task.price_base = price->number();
    if (task.price_base <= 0)
      price->fail(fmt::format("price_base must be > 0, got {}", task.price_base));
  }

  PddlTaskFields given{field.find("problem"), field.find("goal"), field.find("durations"),
                       field.find("planner")};
  if (given.problem && given.goal) given.goal->fail("give either `problem` or `goal`, not both");
  if (given.present() || given.durations || given.planner) {
    const YamlField& first = given.problem     ? *given.problem
                             : given.goal      ? *given.goal
                             : given.durations ? *given.durations
                                               : *given.planner;
    if (pddl == nullptr) {
      first.fail(
          "a task given as PDDL needs the top-level `pddl` section (its domain), and "
          "`fleetplan run`");
    }
    if (!given.present()) {
      first.fail(fmt::format("`{}` belongs to a task given by `problem` or `goal`",
                             given.durations ? "durations" : "planner"));
    }
    if (auto actions = field.find("actions")) {
      actions->fail("a task has either `actions` or a PDDL `problem`/`goal`, not both");
    }
    *pddl = std::move(given);
    return task;
  }

  const YamlField actions = field.require("actions");
  std::map<std::string, int> index;
  std::vector<std::optional<YamlField>> after_fields;
  for (const YamlField& item : actions.items()) {
    Action action = read_action(item, places);
    if (!index.emplace(action.name, static_cast<int>(task.graph.actions.size())).second) {
      const auto name = item.find("name");
      (name ? *name : item)
          .fail("duplicate action name '" + action.name + "' in task " + task.id +
                (name ? "" : " (give the actions distinct names)"));
    }
    task.graph.actions.push_back(std::move(action));
    after_fields.push_back(item.find("after"));
  }
  if (task.graph.actions.empty()) actions.fail("a task needs at least one action");

  // Dependencies may name actions listed later, so they are resolved once all names are known.
  for (int succ = 0; succ < static_cast<int>(after_fields.size()); ++succ) {
    if (!after_fields[succ]) continue;
    std::set<int> seen;
    for (const YamlField& name_field : dependency_fields(*after_fields[succ])) {
      const std::string name = name_field.text();
      const auto it = index.find(name);
      if (it == index.end()) {
        std::string known;
        for (const auto& [n, i] : index) known += (known.empty() ? "" : ", ") + n;
        name_field.fail("unknown action '" + name + "' in task " + task.id + " (actions: " + known +
                        ")");
      }
      if (it->second == succ) name_field.fail("an action cannot come after itself");
      if (!seen.insert(it->second).second) name_field.fail("'" + name + "' is listed twice");
      task.graph.edges.emplace_back(it->second, succ);
    }
  }
  try {
    task.graph.validate();
  } catch (const std::invalid_argument& e) {
    actions.fail(std::string("task ") + task.id + ": " + e.what());
  }
  return task;
}

}  // namespace fleetplan::dispatcher
