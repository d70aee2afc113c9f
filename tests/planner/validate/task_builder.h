// Builds small LiftedTasks by hand, so that the validator can be tested without the parser.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "planner/lifted_task.h"

namespace fleetplan::planner::testing {

inline Term V(int slot) {
  return Term::variable(slot);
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
  TaskBuilder() { task_.types.push_back(Type{"object", -1}); }

  int type(const std::string& name, int parent = 0) {
    task_.types.push_back(Type{name, parent});
    return static_cast<int>(task_.types.size()) - 1;
  }
  int object(const std::string& name, int type = 0) {
    task_.objects.push_back(Object{name, type, false});
    return static_cast<int>(task_.objects.size()) - 1;
  }
  int predicate(const std::string& name, std::vector<int> types = {}, bool derived = false) {
    Predicate p{name, {}, derived};
    for (std::size_t i = 0; i < types.size(); ++i) {
      p.parameters.push_back(var("?a" + std::to_string(i), static_cast<int>(i), {types[i]}));
    }
    task_.predicates.push_back(std::move(p));
    return static_cast<int>(task_.predicates.size()) - 1;
  }
  int function(const std::string& name, int arity) {
    Function f{name, {}};
    for (int i = 0; i < arity; ++i) f.parameters.push_back(var("?f" + std::to_string(i), i));
    task_.functions.push_back(std::move(f));
    return static_cast<int>(task_.functions.size()) - 1;
  }
  Action& action(const std::string& name, std::vector<Variable> parameters, Formula pre,
                 std::vector<Effect> effects, int num_variables = -1) {
    Action a;
    a.name = name;
    a.num_variables = num_variables < 0 ? static_cast<int>(parameters.size()) : num_variables;
    a.parameters = std::move(parameters);
    a.precondition = std::move(pre);
    a.effects = std::move(effects);
    task_.actions.push_back(std::move(a));
    return task_.actions.back();
  }
  void axiom(int predicate, std::vector<Variable> parameters, Formula body, int num_variables) {
    task_.axioms.push_back(
        Axiom{predicate, std::move(parameters), std::move(body), num_variables, {}});
  }
  void init(int predicate, std::vector<int> args) {
    task_.init.push_back(GroundAtom{predicate, std::move(args)});
  }
  void value(int function, std::vector<int> args, double v) {
    task_.init_values.push_back(FunctionValue{function, std::move(args), v});
  }
  void goal(Formula g) { task_.goal = std::move(g); }
  LiftedTask& raw() { return task_; }

  LiftedTask build() {
    task_.index_objects_by_type();
    return task_;
  }

 private:
  LiftedTask task_;
};

}  // namespace fleetplan::planner::testing
