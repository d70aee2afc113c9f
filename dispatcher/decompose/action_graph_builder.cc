#include "dispatcher/decompose/action_graph_builder.h"

#include <fmt/format.h>

#include <stdexcept>

#include "dispatcher/decompose/deorder.h"
#include "dispatcher/decompose/lifted_types.h"

namespace fleetplan::dispatcher {

namespace {

struct Decoder {
  const planner::LiftedTask& lifted;
  const DecomposeMapping& mapping;
  const GraphBuildOptions& options;
  std::vector<int> location_types = type_indices(lifted, mapping.location_types);
  std::vector<int> robot_types = type_indices(lifted, mapping.robot_types);

  [[noreturn]] void fail(const planner::GroundOperator& op, int step,
                         const std::string& message) const {
    throw DecomposeError({}, fmt::format("plan step {} {}: {}", step + 1, op.name, message));
  }

  int location_argument(const planner::GroundOperator& op, int step,
                        const SchemaMapping* schema) const {
    const planner::Action& action = lifted.actions.at(op.action);
    if (schema != nullptr && !schema->location_parameter.empty()) {
      const int named = parameter_named(action.parameters, schema->location_parameter);
      if (named >= 0) return named;
      fail(op, step,
           fmt::format("the mapping names location parameter '{}', but action '{}' has "
                       "no such parameter",
                       schema->location_parameter, action.name));
    }
    const int first = first_location_parameter(lifted, action.parameters, location_types);
    if (first >= 0) return first;
    fail(op, step,
         fmt::format("action '{}' has no parameter of a location type ({}); map its "
                     "location parameter in the scenario",
                     action.name, fmt::join(mapping.location_types, ", ")));
  }

  Location place_of(const planner::GroundOperator& op, int step, int object) const {
    const std::string& name = lifted.objects.at(object).name;
    const auto it = mapping.places.find(name);
    if (it == mapping.places.end()) {
      fail(op, step,
           fmt::format("location '{}' has no place in the scenario (add it to "
                       "`locations`, or use a waypoint of that name)",
                       name));
    }
    Location location = it->second;
    location.name = name;
    return location;
  }

  // The argument index of the step's actor, or -1 when it names no robot.
  int actor_argument(const planner::GroundOperator& op) const {
    for (std::size_t a = 0; a < op.args.size(); ++a) {
      if (is_of(lifted, lifted.objects.at(op.args[a]).type, robot_types))
        return static_cast<int>(a);
    }
    return -1;
  }

  double duration(const std::string& schema_name, const SchemaMapping* schema) const {
    if (auto it = options.durations.find(schema_name); it != options.durations.end()) {
      return it->second;
    }
    if (schema != nullptr && schema->duration) return *schema->duration;
    return mapping.default_duration;
  }
};

}  // namespace

ActionGraph build_action_graph(const planner::LiftedTask& lifted, const planner::GroundTask& ground,
                               const std::vector<planner::OperatorId>& plan,
                               const DecomposeMapping& mapping, const GraphBuildOptions& options) {
  const Decoder decoder{lifted, mapping, options};
  ActionGraph graph;
  std::map<std::string, int> schema_uses;
  std::map<std::string, int> actor_uses;
  std::vector<std::string> actors;
  for (int step = 0; step < static_cast<int>(plan.size()); ++step) {
    const planner::GroundOperator& op = ground.operators.at(plan[step]);
    if (op.action < 0 || op.action >= static_cast<int>(lifted.actions.size())) {
      throw std::logic_error("ground operator " + op.name + " has no schema");
    }
    const std::string& schema_name = lifted.actions[op.action].name;
    const auto found = mapping.schemas.find(schema_name);
    const SchemaMapping* schema = found == mapping.schemas.end() ? nullptr : &found->second;

    Action action;
    const int uses = ++schema_uses[schema_name];
    action.name = uses == 1 ? schema_name : fmt::format("{}-{}", schema_name, uses);
    action.capability =
        schema != nullptr && !schema->capability.empty() ? schema->capability : schema_name;
    action.location =
        decoder.place_of(op, step, op.args.at(decoder.location_argument(op, step, schema)));
    action.duration = decoder.duration(schema_name, schema);
    action.step = op.name;
    std::string actor;
    if (const int a = decoder.actor_argument(op); a >= 0) {
      const planner::Object& object = lifted.objects[op.args[a]];
      actor = object.name;
      action.actor = actor;  // the placeholder (a plan made again keeps its robot: docs/world.md)
      action.robot_type = lifted.types.at(object.type).name;
      ++actor_uses[actor];
    }
    actors.push_back(actor);
    graph.actions.push_back(std::move(action));
  }
  // A group of one constrains nothing; only actors of two or more steps bind.
  for (std::size_t i = 0; i < actors.size(); ++i) {
    if (!actors[i].empty() && actor_uses[actors[i]] > 1) graph.actions[i].binding_group = actors[i];
  }
  graph.edges = deorder(ground, plan).edges;
  graph.validate();
  return graph;
}

}  // namespace fleetplan::dispatcher
