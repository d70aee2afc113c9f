#include "dispatcher/decompose/temporal_graph_builder.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <tuple>

#include "dispatcher/decompose/lifted_types.h"

namespace fleetplan::dispatcher {

namespace {

namespace temporal = planner::temporal;

// Happenings closer than this are simultaneous (the plan's epsilon is 0.001).
constexpr double kSameTime = 1e-6;

struct Step {
  std::string schema;      // the durative action's or instantaneous action's name
  int lifted_action = -1;  // its start snap (or the action) in the LiftedTask: the parameters
  std::vector<int> args;   // objects
  double start = 0, end = 0;
  int durative = -1;  // index into GroundTemporalTask::actions, or -1 for an instantaneous step
  planner::OperatorId start_op = -1, end_op = -1;
};

struct Happening {
  int step = 0;
  bool is_end = false;
  double time = 0;
  std::vector<planner::FactId> reads, writes;  // sorted, without the running-* bookkeeping fact
};

bool intersects(const std::vector<planner::FactId>& a, const std::vector<planner::FactId>& b) {
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (*i == *j) return true;
    *i < *j ? ++i : ++j;
  }
  return false;
}

void sort_unique(std::vector<planner::FactId>& v, planner::FactId drop) {
  std::erase(v, drop);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

Happening happening_of(const temporal::GroundTemporalTask& ground, const Step& step, int index,
                       bool is_end) {
  Happening h;
  h.step = index;
  h.is_end = is_end;
  h.time = is_end ? step.end : step.start;
  const planner::GroundOperator& op =
      ground.task.operators.at(is_end ? step.end_op : step.start_op);
  const auto read = [&](const planner::Condition& c) {
    h.reads.insert(h.reads.end(), c.pos.begin(), c.pos.end());
    h.reads.insert(h.reads.end(), c.neg.begin(), c.neg.end());
  };
  read(op.precondition);
  for (const planner::GroundEffect& e : op.effects) {
    read(e.condition);
    h.writes.push_back(e.fact);
  }
  planner::FactId running = -1;
  if (step.durative >= 0) {
    const temporal::GroundDurativeAction& a = ground.actions[step.durative];
    read(a.invariant);
    running = a.running;
  }
  sort_unique(h.reads, running);
  sort_unique(h.writes, running);
  return h;
}

bool interfere(const Happening& a, const Happening& b) {
  return intersects(a.writes, b.reads) || intersects(a.writes, b.writes) ||
         intersects(a.reads, b.writes);
}

// The step's location argument (mapping's parameter, else the first of a location type), or -1.
int location_argument(const planner::LiftedTask& task, const Step& step,
                      const SchemaMapping* schema, const std::vector<int>& location_types) {
  const std::vector<planner::Variable>& parameters = task.actions.at(step.lifted_action).parameters;
  if (schema != nullptr && !schema->location_parameter.empty()) {
    const int named = parameter_named(parameters, schema->location_parameter);
    if (named >= 0) return named;
    throw DecomposeError({}, fmt::format("the mapping names location parameter '{}', but action "
                                         "'{}' has no such parameter",
                                         schema->location_parameter, step.schema));
  }
  return first_location_parameter(task, parameters, location_types);
}

// The plan's steps with their ground snap operators and times.
std::vector<Step> resolve(const temporal::GroundTemporalTask& ground,
                          const temporal::TemporalPlan& plan) {
  std::vector<Step> steps;
  for (const temporal::TemporalStep& s : plan.steps) {
    Step step;
    step.schema = s.action;
    step.start = s.time;
    const std::string name = s.to_string();
    if (const int d = ground.find_durative(name); d >= 0) {
      step.durative = d;
      step.start_op = ground.actions[d].start;
      step.end_op = ground.actions[d].end;
      step.end = s.time + s.duration.value_or(ground.actions[d].min_duration);
    } else if (const planner::OperatorId op = ground.find_instant(name); op >= 0) {
      step.start_op = step.end_op = op;
      step.end = s.time;
    } else {
      throw std::logic_error("plan step " + name + " is no action of the ground task");
    }
    step.lifted_action = ground.task.operators[step.start_op].action;
    step.args = ground.task.operators[step.start_op].args;
    steps.push_back(std::move(step));
  }
  return steps;
}

// Keeps only the edges not implied by others (the plan is small: a DFS per edge will do).
std::vector<std::pair<int, int>> transitive_reduction(int n, std::set<std::pair<int, int>> edges) {
  std::vector<std::vector<int>> succ(n);
  for (const auto& [a, b] : edges) succ[a].push_back(b);
  std::vector<std::pair<int, int>> out;
  for (const auto& [a, b] : edges) {
    // Is b reachable from a without the edge (a, b)?
    std::vector<char> seen(n, 0);
    std::vector<int> stack;
    for (int c : succ[a]) {
      if (c != b) stack.push_back(c);
    }
    bool implied = false;
    while (!stack.empty() && !implied) {
      const int x = stack.back();
      stack.pop_back();
      if (x == b) implied = true;
      if (seen[x]) continue;
      seen[x] = 1;
      for (int y : succ[x]) stack.push_back(y);
    }
    if (!implied) out.emplace_back(a, b);
  }
  return out;
}

}  // namespace

ActionGraph build_temporal_action_graph(const temporal::LiftedTemporalTask& lifted,
                                        const temporal::GroundTemporalTask& ground,
                                        const temporal::TemporalPlan& plan,
                                        const DecomposeMapping& mapping,
                                        const GraphBuildOptions& options) {
  const planner::LiftedTask& task = lifted.task;
  const std::vector<Step> steps = resolve(ground, plan);
  const int n = static_cast<int>(steps.size());
  const std::vector<int> location_types = type_indices(task, mapping.location_types);
  const std::vector<int> robot_types = type_indices(task, mapping.robot_types);

  ActionGraph graph;
  std::map<std::string, int> schema_uses, actor_uses;
  std::vector<std::string> actors;
  std::vector<int> unplaced;  // steps without a location parameter
  for (int i = 0; i < n; ++i) {
    const Step& step = steps[i];
    const auto found = mapping.schemas.find(step.schema);
    const SchemaMapping* schema = found == mapping.schemas.end() ? nullptr : &found->second;
    Action action;
    const int uses = ++schema_uses[step.schema];
    action.name = uses == 1 ? step.schema : fmt::format("{}-{}", step.schema, uses);
    action.capability =
        schema != nullptr && !schema->capability.empty() ? schema->capability : step.schema;
    if (auto it = options.durations.find(step.schema); it != options.durations.end()) {
      action.duration = it->second;
    } else if (schema != nullptr && schema->duration) {
      action.duration = *schema->duration;
    } else {
      action.duration = step.end - step.start;
    }
    if (const int p = location_argument(task, step, schema, location_types); p >= 0) {
      const std::string& place = task.objects.at(step.args.at(p)).name;
      const auto it = mapping.places.find(place);
      if (it == mapping.places.end()) {
        throw DecomposeError({}, fmt::format("plan step {} {}: location '{}' has no place in the "
                                             "scenario (add it to `locations`, or use a waypoint "
                                             "of that name)",
                                             i + 1, plan.steps[i].to_string(), place));
      }
      action.location = it->second;
      action.location.name = place;
    } else {
      unplaced.push_back(i);
    }
    // The first robot argument is the actor; other robot arguments must be present (IROS
    // wait_load_at_machine ?r ?h ?m: ?h stands by at the machine while ?r is loaded).
    std::string actor;
    for (int object : step.args) {
      if (!is_of(task, task.objects.at(object).type, robot_types)) continue;
      const std::string& name = task.objects[object].name;
      if (actor.empty()) {
        actor = name;
        action.robot_type = task.types.at(task.objects[object].type).name;
        ++actor_uses[actor];
      } else if (name != actor && std::find(action.present.begin(), action.present.end(), name) ==
                                      action.present.end()) {
        action.present.push_back(name);
      }
    }
    action.actor = actor;
    actors.push_back(actor);
    graph.actions.push_back(std::move(action));
  }
  // A step without a location parameter happens where its actor is: at its previous (in time)
  // placed step, else its next one.
  for (int i : unplaced) {
    int before = -1, after = -1;  // the actor's latest placed step at or before i, earliest after
    for (int j = 0; j < n; ++j) {
      if (j == i || actors[j].empty() || actors[j] != actors[i]) continue;
      if (std::find(unplaced.begin(), unplaced.end(), j) != unplaced.end()) continue;
      if (steps[j].start <= steps[i].start) {
        if (before < 0 || steps[j].start > steps[before].start) before = j;
      } else if (after < 0 || steps[j].start < steps[after].start) {
        after = j;
      }
    }
    const int best = before >= 0 ? before : after;
    if (best < 0) {
      throw DecomposeError({}, fmt::format("plan step {} {}: action '{}' has no parameter of a "
                                           "location type ({}) and its actor no other step; map "
                                           "its location parameter in the scenario",
                                           i + 1, plan.steps[i].to_string(), steps[i].schema,
                                           fmt::join(mapping.location_types, ", ")));
    }
    graph.actions[i].location = graph.actions[best].location;
  }
  for (int i = 0; i < n; ++i) {
    if (!actors[i].empty() && actor_uses[actors[i]] > 1) graph.actions[i].binding_group = actors[i];
  }

  // Precedences between interfering happenings, in plan order.
  std::vector<Happening> happenings;
  for (int i = 0; i < n; ++i) {
    happenings.push_back(happening_of(ground, steps[i], i, false));
    if (steps[i].durative >= 0) happenings.push_back(happening_of(ground, steps[i], i, true));
  }
  std::set<std::pair<int, int>> edges;
  std::set<std::tuple<int, bool, int, bool>> timed;
  for (const Happening& a : happenings) {
    for (const Happening& b : happenings) {
      if (a.step == b.step || !(a.time < b.time - kSameTime) || !interfere(a, b)) continue;
      if (steps[a.step].end <= steps[b.step].start + kSameTime) {
        edges.emplace(a.step, b.step);
      } else {
        timed.emplace(a.step, a.is_end, b.step, b.is_end);
      }
    }
  }
  graph.edges = transitive_reduction(n, std::move(edges));
  for (const auto& [from, from_end, to, to_end] : timed) {
    graph.timed_orderings.push_back({from, from_end, to, to_end});
  }
  graph.validate();
  return graph;
}

}  // namespace fleetplan::dispatcher
