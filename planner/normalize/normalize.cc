#include "planner/normalize/normalize.h"

#include <algorithm>

#include "planner/errors.h"
#include "planner/normalize/condition_compiler.h"
#include "planner/normalize/stratify.h"

namespace fleetplan::planner {

namespace {

std::vector<Variable> join_variables(std::vector<Variable> a, const std::vector<Variable>& b) {
  for (const auto& v : b) {
    auto same = [&](const Variable& x) { return x.slot == v.slot; };
    if (std::none_of(a.begin(), a.end(), same)) a.push_back(v);
  }
  return a;
}

std::vector<Term> slots_of(const std::vector<Variable>& variables) {
  std::vector<Term> terms;
  for (const auto& v : variables) terms.push_back(Term::variable(v.slot));
  return terms;
}

// Costs may only read static functions. The front end has no numeric effects other than the
// total-cost increase itself, so total-cost is the one fluent function there is.
void check_cost(const LiftedTask& task, const Action& action, const NumericExpression& e) {
  if (e.kind == NumericExpression::Kind::kFunction) {
    const bool fluent = e.function < 0 || e.function >= static_cast<int>(task.functions.size()) ||
                        task.functions[e.function].name == "total-cost";
    if (fluent) {
      throw UnsupportedFeature(action.where, "the cost of action '" + action.name +
                                                 "' depends on a fluent function (total-cost); "
                                                 "only static functions are supported in costs");
    }
  }
  for (const auto& c : e.children) check_cost(task, action, c);
}

void normalize_action(const LiftedTask& lifted, const Action& action, int schema,
                      ConditionCompiler& compiler, NormalizedTask& out) {
  if (action.cost) check_cost(lifted, action, *action.cost);
  std::vector<NormalEffect> effects;
  for (const auto& e : action.effects) {
    if (out.predicates.at(e.atom.predicate).is_derived) {
      throw SemanticError(action.where, "action '" + action.name +
                                            "' changes the derived predicate '" +
                                            out.predicates[e.atom.predicate].name + "'");
    }
    const auto outer = join_variables(action.parameters, e.variables);
    for (auto& clause : compiler.compile(e.condition, outer)) {
      NormalEffect ne;
      ne.variables = join_variables(e.variables, clause.variables);
      ne.condition = std::move(clause.literals);
      ne.predicate = e.atom.predicate;
      ne.args = e.atom.args;
      ne.negated = e.negated;
      effects.push_back(std::move(ne));
    }
  }
  for (auto& clause : compiler.compile(action.precondition, action.parameters)) {
    NormalAction na;
    na.name = action.name;
    na.schema = schema;
    na.parameters = join_variables(action.parameters, clause.variables);
    na.num_schema_parameters = static_cast<int>(action.parameters.size());
    na.precondition = std::move(clause.literals);
    na.effects = effects;
    na.cost = action.cost;
    na.num_variables = action.num_variables;
    for (const auto& v : na.parameters) na.num_variables = std::max(na.num_variables, v.slot + 1);
    na.where = action.where;
    out.actions.push_back(std::move(na));
  }
}

void normalize_goal(const LiftedTask& lifted, ConditionCompiler& compiler, NormalizedTask& out) {
  std::vector<Clause> clauses = compiler.compile(lifted.goal, {});
  auto is_ground = [](const Clause& c) {
    if (!c.variables.empty()) return false;
    for (const auto& l : c.literals) {
      for (const auto& t : l.args) {
        if (t.is_variable()) return false;
      }
    }
    return true;
  };
  if (clauses.size() == 1 && is_ground(clauses[0])) {
    out.goal = std::move(clauses[0].literals);
    return;
  }
  // Not a conjunction of ground literals: the goal becomes one derived atom (none of the
  // clauses is needed when the goal is false: then the atom has no axiom at all).
  const int goal_predicate = static_cast<int>(out.predicates.size());
  out.predicates.push_back(NormalPredicate{"new-goal", 0, true, false, -1});
  int num_slots = 0;
  for (const auto& c : clauses) {
    for (const auto& v : c.variables) num_slots = std::max(num_slots, v.slot + 1);
  }
  for (auto& c : clauses) {
    NormalAxiom ax;
    ax.predicate = goal_predicate;
    ax.variables = std::move(c.variables);
    ax.body = std::move(c.literals);
    ax.num_variables = num_slots;
    for (const auto& l : ax.body) {
      for (const auto& t : l.args) {
        if (t.is_variable()) ax.num_variables = std::max(ax.num_variables, t.index + 1);
      }
    }
    ax.where = lifted.goal.where;
    out.axioms.push_back(std::move(ax));
  }
  out.goal = {Literal::atom(goal_predicate, {})};
}

void mark_static(NormalizedTask& out) {
  std::vector<bool> changed(out.predicates.size(), false);
  for (const auto& a : out.actions) {
    for (const auto& e : a.effects) changed[e.predicate] = true;
  }
  for (std::size_t p = 0; p < out.predicates.size(); ++p) {
    out.predicates[p].is_static = !out.predicates[p].is_derived && !changed[p];
  }
}

}  // namespace

NormalizedTask normalize(const LiftedTask& task, const NormalizeOptions& options) {
  NormalizedTask out;
  for (const auto& p : task.predicates) {
    out.predicates.push_back(
        NormalPredicate{p.name, static_cast<int>(p.parameters.size()), p.is_derived, false, -1});
  }
  ConditionCompiler compiler(out, options.max_clauses);
  for (int a = 0; a < static_cast<int>(task.actions.size()); ++a) {
    normalize_action(task, task.actions[a], a, compiler, out);
  }
  for (const auto& ax : task.axioms) {
    for (auto& clause : compiler.compile(ax.body, ax.parameters)) {
      NormalAxiom na;
      na.predicate = ax.predicate;
      na.head_args = slots_of(ax.parameters);
      na.variables = join_variables(ax.parameters, clause.variables);
      na.body = std::move(clause.literals);
      na.num_variables = ax.num_variables;
      for (const auto& v : na.variables) na.num_variables = std::max(na.num_variables, v.slot + 1);
      na.where = ax.where;
      out.axioms.push_back(std::move(na));
    }
  }
  normalize_goal(task, compiler, out);
  mark_static(out);
  stratify(out);
  return out;
}

}  // namespace fleetplan::planner
