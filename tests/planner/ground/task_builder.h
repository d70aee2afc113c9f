// Builds small LiftedTasks by hand for the normaliser and grounder tests, without the parser.
//
//   TaskBuilder b;
//   b.type("location");
//   b.objects("location", {"a", "b"});
//   b.predicate("at", {"location"});
//   auto x = b.var("?x", 0, "location");
//   b.action("go", {x}, atom("at", {x}), {add("at", {x})});
#pragma once

#include <fmt/core.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "planner/lifted_task.h"

namespace fleetplan::planner::testing {

class TaskBuilder {
 public:
  TaskBuilder() {
    task_.types.push_back({"object", -1});
    task_.domain_name = "test";
    task_.problem_name = "test";
  }

  int type(const std::string& name, const std::string& parent = "object") {
    task_.types.push_back({name, task_.find_type(parent)});
    return static_cast<int>(task_.types.size()) - 1;
  }
  void objects(const std::string& type_name, const std::vector<std::string>& names) {
    for (const auto& n : names) task_.objects.push_back({n, task_.find_type(type_name), false});
  }
  int predicate(const std::string& name, const std::vector<std::string>& types,
                bool derived = false) {
    Predicate p{name, {}, derived};
    for (std::size_t i = 0; i < types.size(); ++i) {
      p.parameters.push_back(
          {fmt::format("?p{}", i), static_cast<int>(i), {task_.find_type(types[i])}});
    }
    task_.predicates.push_back(p);
    return static_cast<int>(task_.predicates.size()) - 1;
  }
  int function(const std::string& name, int arity) {
    Function f{name, {}};
    for (int i = 0; i < arity; ++i) f.parameters.push_back({"?f", i, {0}});
    task_.functions.push_back(f);
    return static_cast<int>(task_.functions.size()) - 1;
  }

  Variable var(const std::string& name, int slot, const std::string& type_name = "object") {
    return Variable{name, slot, {task_.find_type(type_name)}};
  }
  Term obj(const std::string& name) { return Term::object(task_.find_object(name)); }

  // Formula constructors; predicate names are looked up at once.
  Formula atom(const std::string& pred, const std::vector<Term>& args) {
    Formula f;
    f.kind = Formula::Kind::kAtom;
    f.atom = {task_.find_predicate(pred), args};
    return f;
  }
  Atom ground_atom(const std::string& pred, const std::vector<Term>& args) {
    return {task_.find_predicate(pred), args};
  }
  Effect add(const std::string& pred, const std::vector<Term>& args, Formula condition = {},
             std::vector<Variable> vars = {}) {
    return Effect{std::move(vars), std::move(condition), ground_atom(pred, args), false};
  }
  Effect del(const std::string& pred, const std::vector<Term>& args, Formula condition = {},
             std::vector<Variable> vars = {}) {
    return Effect{std::move(vars), std::move(condition), ground_atom(pred, args), true};
  }

  Action& action(const std::string& name, std::vector<Variable> params, Formula precondition,
                 std::vector<Effect> effects) {
    Action a;
    a.name = name;
    a.parameters = std::move(params);
    a.precondition = std::move(precondition);
    a.effects = std::move(effects);
    a.num_variables = 0;
    for (const auto& v : a.parameters) a.num_variables = std::max(a.num_variables, v.slot + 1);
    note_slots(a.precondition, a.num_variables);
    for (const auto& e : a.effects) {
      for (const auto& v : e.variables) a.num_variables = std::max(a.num_variables, v.slot + 1);
      note_slots(e.condition, a.num_variables);
    }
    task_.actions.push_back(std::move(a));
    return task_.actions.back();
  }
  void axiom(const std::string& pred, std::vector<Variable> params, Formula body) {
    Axiom ax;
    ax.predicate = task_.find_predicate(pred);
    ax.parameters = std::move(params);
    ax.body = std::move(body);
    for (const auto& v : ax.parameters) ax.num_variables = std::max(ax.num_variables, v.slot + 1);
    note_slots(ax.body, ax.num_variables);
    task_.axioms.push_back(std::move(ax));
  }

  void init(const std::string& pred, const std::vector<std::string>& args) {
    GroundAtom a{task_.find_predicate(pred), {}};
    for (const auto& n : args) a.args.push_back(task_.find_object(n));
    task_.init.push_back(a);
  }
  void value(const std::string& function, const std::vector<std::string>& args, double v) {
    FunctionValue fv{task_.find_function(function), {}, v};
    for (const auto& n : args) fv.args.push_back(task_.find_object(n));
    task_.init_values.push_back(fv);
  }
  void goal(Formula f) { task_.goal = std::move(f); }
  void use_costs() {
    task_.has_action_costs = true;
    task_.metric = Metric::kMinimizeTotalCost;
  }

  LiftedTask build() {
    LiftedTask t = task_;
    t.index_objects_by_type();
    return t;
  }
  LiftedTask& raw() { return task_; }

 private:
  static void note_slots(const Formula& f, int& n) {
    for (const auto& v : f.variables) n = std::max(n, v.slot + 1);
    for (const auto& t : f.atom.args) {
      if (t.is_variable()) n = std::max(n, t.index + 1);
    }
    for (const auto& c : f.children) note_slots(c, n);
  }

  LiftedTask task_;
};

inline Formula make(Formula::Kind kind, std::vector<Formula> children) {
  Formula f;
  f.kind = kind;
  f.children = std::move(children);
  return f;
}
inline Formula conj(std::vector<Formula> c) {
  return make(Formula::Kind::kAnd, std::move(c));
}
inline Formula disj(std::vector<Formula> c) {
  return make(Formula::Kind::kOr, std::move(c));
}
inline Formula neg(Formula f) {
  return make(Formula::Kind::kNot, {std::move(f)});
}
inline Formula imply(Formula a, Formula b) {
  return make(Formula::Kind::kImply, {std::move(a), std::move(b)});
}
inline Formula equals(Term a, Term b) {
  Formula f;
  f.kind = Formula::Kind::kEquals;
  f.terms = {a, b};
  return f;
}
inline Formula exists(std::vector<Variable> vars, Formula body) {
  Formula f = make(Formula::Kind::kExists, {std::move(body)});
  f.variables = std::move(vars);
  return f;
}
inline Formula forall(std::vector<Variable> vars, Formula body) {
  Formula f = make(Formula::Kind::kForall, {std::move(body)});
  f.variables = std::move(vars);
  return f;
}
inline Term v(const Variable& var) {
  return Term::variable(var.slot);
}

}  // namespace fleetplan::planner::testing
