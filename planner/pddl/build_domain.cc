// The domain: requirements, types, constants, predicates, functions, axioms and actions.
#include <string>

#include "planner/pddl/build_context.h"

namespace fleetplan::planner::pddl {

namespace {

// The parameters of a predicate or function declaration. Only their positions matter, so a
// repeated name (logistics00 declares `(in ?obj ?obj)`) is a warning, not an error.
std::vector<Variable> declare_parameters(const std::vector<ast::TypedVariables>& lists,
                                         BuildContext& context) {
  context.begin_schema();
  std::vector<Variable> parameters;
  for (const auto& list : lists) {
    const std::vector<int> types = resolve_type(list.type, context);
    for (const auto& v : list.variables) {
      const std::string name = lower(v.text);
      for (const auto& other : parameters) {
        if (other.name == name) context.warn(v, "repeated parameter name '" + name + "'");
      }
      parameters.push_back(context.declare_variable(v, types));
    }
  }
  return parameters;
}

void build_predicates(const std::vector<ast::AtomSkeleton>& predicates, BuildContext& context) {
  LiftedTask& task = context.task;
  for (const auto& p : predicates) {
    const std::string name = lower(p.name.text);
    const auto [it, inserted] =
        context.predicate_index.try_emplace(name, static_cast<int>(task.predicates.size()));
    if (!inserted) context.error(p.name, "duplicate predicate '" + name + "'");
    task.predicates.push_back({name, declare_parameters(p.parameters, context), false});
  }
}

void build_functions(const std::vector<ast::TypedFunctions>& groups, BuildContext& context) {
  LiftedTask& task = context.task;
  for (const auto& group : groups) {
    if (group.type &&
        (!group.type->keyword.empty() || lower(group.type->names.front().text) != "number")) {
      context.unsupported(*group.type, "object fluents are not supported yet");
    }
    for (const auto& f : group.functions) {
      const std::string name = lower(f.name.text);
      if (name == "total-cost") {
        context.require_any(":action-costs", ":numeric-fluents", f);
      } else {
        // IPC 2008's :action-costs allows static functions in cost expressions.
        context.require_any(":numeric-fluents", ":action-costs", f);
      }
      const auto [it, inserted] =
          context.function_index.try_emplace(name, static_cast<int>(task.functions.size()));
      if (!inserted) context.error(f.name, "duplicate function '" + name + "'");
      task.functions.push_back({name, declare_parameters(f.parameters, context)});
    }
  }
}

// Marks the heads of :derived as derived predicates (effects may not touch them, so this comes
// before the actions).
void mark_derived(const std::vector<ast::Derived>& axioms, BuildContext& context) {
  for (const auto& d : axioms) {
    context.require(":derived-predicates", d);
    const std::string name = lower(d.head.name.text);
    const auto it = context.predicate_index.find(name);
    if (it == context.predicate_index.end()) {
      context.error(d.head.name, "undefined predicate '" + name + "'");
    }
    context.task.predicates[it->second].is_derived = true;
  }
}

void build_axiom(const ast::Derived& d, BuildContext& context) {
  LiftedTask& task = context.task;
  const std::string name = lower(d.head.name.text);
  Axiom axiom;
  axiom.predicate = context.predicate_index.at(name);
  axiom.where = context.where(d);
  const Predicate& predicate = task.predicates[axiom.predicate];
  context.begin_schema();
  // The head's variables take the declared types unless the head gives its own.
  std::size_t count = 0;
  for (const auto& list : d.head.parameters) count += list.variables.size();
  if (count != predicate.parameters.size()) {
    context.error(d.head, "predicate '" + name + "' takes " +
                              std::to_string(predicate.parameters.size()) + " arguments, got " +
                              std::to_string(count));
  }
  for (const auto& list : d.head.parameters) {
    const std::vector<int> types =
        list.type ? resolve_type(list.type, context) : std::vector<int>{};
    for (const auto& v : list.variables) {
      const std::string var = lower(v.text);
      for (const auto& other : axiom.parameters) {
        if (other.name == var) context.error(v, "duplicate variable '" + var + "'");
      }
      const std::size_t i = axiom.parameters.size();
      axiom.parameters.push_back(
          context.declare_variable(v, types.empty() ? predicate.parameters[i].types : types));
    }
  }
  axiom.body = build_formula(d.body, context);
  axiom.num_variables = context.num_slots();
  task.axioms.push_back(std::move(axiom));
}

void build_action(const ast::Action& a, BuildContext& context) {
  LiftedTask& task = context.task;
  Action action;
  action.name = lower(a.name.text);
  action.where = context.where(a);
  const auto [it, inserted] =
      context.action_index.try_emplace(action.name, static_cast<int>(task.actions.size()));
  if (!inserted) context.error(a.name, "duplicate action '" + action.name + "'");
  context.begin_schema();
  action.parameters = context.declare_variables(a.parameters);
  action.precondition = a.precondition ? build_formula(*a.precondition, context) : Formula::truth();
  if (a.effect) build_effects(*a.effect, action, context);
  action.num_variables = context.num_slots();
  task.actions.push_back(std::move(action));
}

}  // namespace

void build_domain(const ast::Domain& domain, BuildContext& context) {
  LiftedTask& task = context.task;
  context.set_source(domain.source.get());
  task.domain_name = lower(domain.name.text);
  for (const auto& r : domain.requirements) {
    for (const auto& name : r.names) context.declare_requirement(name);
  }
  task.types = {{"object", -1}};
  context.type_index = {{"object", 0}};
  build_types(domain.types, context);
  build_objects(domain.constants, true, context);
  build_predicates(domain.predicates, context);
  build_functions(domain.functions, context);
  if (!domain.durative_actions.empty()) {
    context.unsupported(domain.durative_actions.front(),
                        "durative actions are planned by the temporal planner (fleetplan "
                        "plan); this front end takes classical domains only");
  }
  mark_derived(domain.derived, context);
  for (const auto& d : domain.derived) build_axiom(d, context);
  for (const auto& a : domain.actions) build_action(a, context);
}

}  // namespace fleetplan::planner::pddl
