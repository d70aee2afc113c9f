// Builds small LiftedTasks by hand for the normaliser, grounder and validator tests, without the
// parser. Types, objects, predicates and functions can be named or given by index:
//
//   TaskBuilder b;
//   b.type("location");
//   b.objects("location", {"a", "b"});
//   b.predicate("at", {"location"});
//   auto x = b.var("?x", 0, "location");
//   b.action("go", {x}, b.atom("at", {v(x)}), {b.add("at", {v(x)})});
//
//   const int at = b.predicate("at", {room});       // by index:
//   b.action("stop", {var("?f", 0, {room})}, atom(at, {V(0)}), {del(at, {V(0)})});
#pragma once

#include <fmt/core.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "planner/lifted_task.h"

namespace fleetplan::planner::testing {

// A type, object, predicate or function: by name (looked up in the task) or by index.
struct Ref {
  Ref(int i) : index(i) {}                    // NOLINT: implicit on purpose
  Ref(const char* n) : name(n) {}             // NOLINT
  Ref(std::string n) : name(std::move(n)) {}  // NOLINT
  template <class Find>
  int resolve(Find find) const {
    return index >= 0 ? index : find(name);
  }
  std::string name;
  int index = -1;
};

// Formulas, effects and terms by index.
inline Term V(int slot) {
  return Term::variable(slot);
}
inline Term v(const Variable& var) {
  return Term::variable(var.slot);
}
inline Variable var(std::string name, int slot, std::vector<int> types = {0}) {
  return Variable{std::move(name), slot, std::move(types)};
}
inline Formula atom(int predicate, std::vector<Term> args) {
  Formula f;
  f.kind = Formula::Kind::kAtom;
  f.atom = Atom{predicate, std::move(args)};
  return f;
}
inline Formula compound(Formula::Kind kind, std::vector<Formula> children) {
  Formula f;
  f.kind = kind;
  f.children = std::move(children);
  return f;
}
inline Formula conj(std::vector<Formula> c) {
  return compound(Formula::Kind::kAnd, std::move(c));
}
inline Formula disj(std::vector<Formula> c) {
  return compound(Formula::Kind::kOr, std::move(c));
}
inline Formula neg(Formula c) {
  return compound(Formula::Kind::kNot, {std::move(c)});
}
inline Formula imply(Formula a, Formula b) {
  return compound(Formula::Kind::kImply, {std::move(a), std::move(b)});
}
inline Formula equals(Term a, Term b) {
  Formula f;
  f.kind = Formula::Kind::kEquals;
  f.terms = {a, b};
  return f;
}
inline Formula quantified(Formula::Kind kind, std::vector<Variable> vars, Formula body) {
  Formula f = compound(kind, {std::move(body)});
  f.variables = std::move(vars);
  return f;
}
inline Formula exists(std::vector<Variable> v, Formula b) {
  return quantified(Formula::Kind::kExists, std::move(v), std::move(b));
}
inline Formula forall(std::vector<Variable> v, Formula b) {
  return quantified(Formula::Kind::kForall, std::move(v), std::move(b));
}
inline Effect add(int predicate, std::vector<Term> args, Formula condition = {},
                  std::vector<Variable> vars = {}) {
  return Effect{std::move(vars), std::move(condition), Atom{predicate, std::move(args)}, false};
}
inline Effect del(int predicate, std::vector<Term> args, Formula condition = {},
                  std::vector<Variable> vars = {}) {
  return Effect{std::move(vars), std::move(condition), Atom{predicate, std::move(args)}, true};
}

class TaskBuilder {
 public:
  TaskBuilder() {
    task_.types.push_back({"object", -1});
    task_.domain_name = "test";
    task_.problem_name = "test";
  }

  int type(const std::string& name, const Ref& parent = "object") {
    task_.types.push_back({name, type_index(parent)});
    return static_cast<int>(task_.types.size()) - 1;
  }
  int object(const std::string& name, const Ref& type = 0) {
    task_.objects.push_back({name, type_index(type), false});
    return static_cast<int>(task_.objects.size()) - 1;
  }
  void objects(const Ref& type, const std::vector<std::string>& names) {
    for (const auto& n : names) object(n, type);
  }
  int predicate(const std::string& name, const std::vector<Ref>& types = {}, bool derived = false) {
    Predicate p{name, {}, derived};
    for (std::size_t i = 0; i < types.size(); ++i) {
      p.parameters.push_back(
          var(fmt::format("?p{}", i), static_cast<int>(i), {type_index(types[i])}));
    }
    task_.predicates.push_back(std::move(p));
    return static_cast<int>(task_.predicates.size()) - 1;
  }
  int function(const std::string& name, int arity) {
    Function f{name, {}};
    for (int i = 0; i < arity; ++i) f.parameters.push_back(var(fmt::format("?f{}", i), i));
    task_.functions.push_back(std::move(f));
    return static_cast<int>(task_.functions.size()) - 1;
  }

  Variable var(const std::string& name, int slot, const Ref& type = 0) const {
    return Variable{name, slot, {type_index(type)}};
  }
  Term obj(const std::string& name) const { return Term::object(task_.find_object(name)); }

  // Formulas and effects with predicates by name.
  Formula atom(const std::string& pred, const std::vector<Term>& args) const {
    return testing::atom(task_.find_predicate(pred), args);
  }
  Effect add(const std::string& pred, const std::vector<Term>& args, Formula condition = {},
             std::vector<Variable> vars = {}) const {
    return testing::add(task_.find_predicate(pred), args, std::move(condition), std::move(vars));
  }
  Effect del(const std::string& pred, const std::vector<Term>& args, Formula condition = {},
             std::vector<Variable> vars = {}) const {
    return testing::del(task_.find_predicate(pred), args, std::move(condition), std::move(vars));
  }

  // num_variables < 0: one more than the highest slot its parameters, formulas and effects use.
  Action& action(const std::string& name, std::vector<Variable> params, Formula precondition,
                 std::vector<Effect> effects, int num_variables = -1) {
    Action a;
    a.name = name;
    a.parameters = std::move(params);
    a.precondition = std::move(precondition);
    a.effects = std::move(effects);
    a.num_variables = num_variables;
    if (num_variables < 0) {
      a.num_variables = slots(a.parameters, a.precondition);
      for (const auto& e : a.effects) {
        a.num_variables = std::max(a.num_variables, slots(e.variables, e.condition));
      }
    }
    task_.actions.push_back(std::move(a));
    return task_.actions.back();
  }
  void axiom(const Ref& pred, std::vector<Variable> params, Formula body, int num_variables = -1) {
    Axiom ax;
    ax.predicate = pred.resolve([&](const std::string& n) { return task_.find_predicate(n); });
    ax.parameters = std::move(params);
    ax.body = std::move(body);
    ax.num_variables = num_variables < 0 ? slots(ax.parameters, ax.body) : num_variables;
    task_.axioms.push_back(std::move(ax));
  }

  void init(const Ref& pred, const std::vector<Ref>& args) {
    GroundAtom a{pred.resolve([&](const std::string& n) { return task_.find_predicate(n); }), {}};
    for (const Ref& o : args) a.args.push_back(object_index(o));
    task_.init.push_back(std::move(a));
  }
  void value(const Ref& function, const std::vector<Ref>& args, double v) {
    FunctionValue fv{
        function.resolve([&](const std::string& n) { return task_.find_function(n); }), {}, v};
    for (const Ref& o : args) fv.args.push_back(object_index(o));
    task_.init_values.push_back(std::move(fv));
  }
  void goal(Formula f) { task_.goal = std::move(f); }
  void use_costs() {
    task_.has_action_costs = true;
    task_.metric = Metric::kMinimizeTotalCost;
  }

  LiftedTask build() const {
    LiftedTask t = task_;
    t.index_objects_by_type();
    return t;
  }
  LiftedTask& raw() { return task_; }

 private:
  int type_index(const Ref& r) const {
    return r.resolve([&](const std::string& n) { return task_.find_type(n); });
  }
  int object_index(const Ref& r) const {
    return r.resolve([&](const std::string& n) { return task_.find_object(n); });
  }
  // One more than the highest slot the variables and the formula use.
  static int slots(const std::vector<Variable>& variables, const Formula& f) {
    int n = 0;
    for (const auto& p : variables) n = std::max(n, p.slot + 1);
    note_slots(f, n);
    return n;
  }
  static void note_slots(const Formula& f, int& n) {
    for (const auto& p : f.variables) n = std::max(n, p.slot + 1);
    for (const auto& t : f.atom.args) {
      if (t.is_variable()) n = std::max(n, t.index + 1);
    }
    for (const auto& c : f.children) note_slots(c, n);
  }

  LiftedTask task_;
};

}  // namespace fleetplan::planner::testing
