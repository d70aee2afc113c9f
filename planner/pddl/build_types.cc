// :types, type annotations, :constants and :objects.
#include <string>

#include "planner/pddl/build_context.h"

namespace fleetplan::planner::pddl {

namespace {

// The index of type `name`, declaring it (with parent object) if it is new. Fast Downward
// declares a type that is only used as a parent this way.
int type_or_implicit(const std::string& name, BuildContext& context) {
  const auto [it, inserted] =
      context.type_index.try_emplace(name, static_cast<int>(context.task.types.size()));
  if (inserted) context.task.types.push_back({name, 0});
  return it->second;
}

}  // namespace

void build_types(const std::vector<ast::TypedNames>& types, BuildContext& context) {
  LiftedTask& task = context.task;
  // Explicitly declared names, to tell a duplicate from a name first seen as a parent.
  std::set<std::string> declared;
  for (const auto& group : types) {
    if (group.type && !group.type->keyword.empty()) {
      context.unsupported(*group.type, "'either' as a supertype is not supported");
    }
    if (group.type) context.require(":typing", *group.type);
    const int parent =
        group.type ? type_or_implicit(lower(group.type->names.front().text), context) : 0;
    for (const auto& n : group.names) {
      const std::string name = lower(n.text);
      if (name == "object") continue;  // `object - object` and `object` are no-ops
      const int t = type_or_implicit(name, context);
      if (!declared.insert(name).second) {
        // Storage (IPC 2006) declares `area - object` and later `area - surface`: a refinement
        // of the default parent is accepted, as Fast Downward does; anything else is a
        // duplicate.
        if (task.types[t].parent != 0 || parent == 0) {
          context.error(n, "duplicate type '" + name + "'");
        }
        context.warn(n, "type '" + name + "' is declared twice; its parent is now '" +
                            task.types[parent].name + "'");
      }
      task.types[t].parent = parent;
    }
  }
  // A cycle would make is_subtype loop; report it at the first type on one.
  for (const auto& group : types) {
    for (const auto& n : group.names) {
      const auto it = context.type_index.find(lower(n.text));
      if (it == context.type_index.end()) continue;
      int t = it->second;
      for (std::size_t steps = 0; t > 0; ++steps, t = task.types[t].parent) {
        if (steps > task.types.size()) {
          context.error(n, "type hierarchy has a cycle through '" + lower(n.text) + "'");
        }
      }
    }
  }
}

std::vector<int> resolve_type(const boost::optional<ast::Type>& type, BuildContext& context) {
  if (!type) return {0};
  context.require(":typing", *type);
  std::vector<int> result;
  for (const auto& n : type->names) {
    const std::string name = lower(n.text);
    const auto it = context.type_index.find(name);
    if (it == context.type_index.end()) context.error(n, "undefined type '" + name + "'");
    result.push_back(it->second);
  }
  return result;
}

void build_objects(const std::vector<ast::TypedNames>& objects, bool are_constants,
                   BuildContext& context) {
  LiftedTask& task = context.task;
  for (const auto& group : objects) {
    if (group.type && !group.type->keyword.empty()) {
      context.unsupported(*group.type, "'either' as the type of an object is not supported");
    }
    const int type = resolve_type(group.type, context).front();
    for (const auto& n : group.names) {
      const std::string name = lower(n.text);
      const auto [it, inserted] =
          context.object_index.try_emplace(name, static_cast<int>(task.objects.size()));
      if (!inserted) {
        const bool was_constant = task.objects[it->second].is_constant;
        context.error(n, std::string("duplicate ") + (are_constants ? "constant" : "object") +
                             " '" + name + "'" +
                             (was_constant && !are_constants ? " (declared as a constant)" : ""));
      }
      task.objects.push_back({name, type, are_constants});
    }
  }
}

}  // namespace fleetplan::planner::pddl
