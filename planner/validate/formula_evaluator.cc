#include "planner/validate/formula_evaluator.h"

#include <algorithm>
#include <stdexcept>

namespace fleetplan::planner {

namespace {

void note_slots(const std::vector<Term>& terms, int& max_slots) {
  for (const Term& t : terms) {
    if (t.is_variable()) max_slots = std::max(max_slots, t.index + 1);
  }
}

void note_slots(const Formula& f, int& max_slots) {
  note_slots(f.atom.args, max_slots);
  note_slots(f.terms, max_slots);
  for (const Variable& v : f.variables) max_slots = std::max(max_slots, v.slot + 1);
  for (const Formula& c : f.children) note_slots(c, max_slots);
}

void collect_variable_slots(const Formula& f, std::vector<int>& out) {
  for (const Term& t : f.atom.args) {
    if (t.is_variable()) out.push_back(t.index);
  }
  for (const Term& t : f.terms) {
    if (t.is_variable()) out.push_back(t.index);
  }
  for (const Formula& c : f.children) collect_variable_slots(c, out);
}

}  // namespace

void flatten_conjunction(const Formula& f, std::vector<const Formula*>& out) {
  if (f.kind == Formula::Kind::kAnd) {
    for (const Formula& c : f.children) flatten_conjunction(c, out);
  } else if (f.kind != Formula::Kind::kTrue) {
    out.push_back(&f);
  }
}

FormulaEvaluator::FormulaEvaluator(const LiftedTask& task)
    : task_(task), values_(function_table(task)) {
  for (const Action& a : task.actions) {
    max_slots_ = std::max(max_slots_, a.num_variables);
    for (const Variable& v : a.parameters) max_slots_ = std::max(max_slots_, v.slot + 1);
    note_slots(a.precondition, max_slots_);
    for (const Effect& e : a.effects) {
      for (const Variable& v : e.variables) max_slots_ = std::max(max_slots_, v.slot + 1);
      note_slots(e.condition, max_slots_);
      note_slots(e.atom.args, max_slots_);
    }
  }
  for (const Axiom& a : task.axioms) {
    max_slots_ = std::max(max_slots_, a.num_variables);
    for (const Variable& v : a.parameters) max_slots_ = std::max(max_slots_, v.slot + 1);
    note_slots(a.body, max_slots_);
  }
  note_slots(task.goal, max_slots_);
}

GroundAtom FormulaEvaluator::instantiate(const Atom& atom, const std::vector<int>& binding) const {
  GroundAtom g{atom.predicate, {}};
  g.args.reserve(atom.args.size());
  for (const Term& t : atom.args) g.args.push_back(t.is_variable() ? binding[t.index] : t.index);
  return g;
}

bool FormulaEvaluator::holds(const Formula& f, std::vector<int>& binding, const AtomSet& state) {
  using K = Formula::Kind;
  switch (f.kind) {
    case K::kTrue:
      return true;
    case K::kFalse:
      return false;
    case K::kAtom: {
      scratch_.predicate = f.atom.predicate;
      scratch_.args.resize(f.atom.args.size());
      for (std::size_t i = 0; i < f.atom.args.size(); ++i) {
        const Term& t = f.atom.args[i];
        scratch_.args[i] = t.is_variable() ? binding[t.index] : t.index;
        if (scratch_.args[i] < 0) throw std::logic_error("validator: unbound variable in atom");
      }
      return state.count(scratch_) > 0;
    }
    case K::kEquals: {
      const auto value = [&](const Term& t) {
        return t.is_variable() ? binding[t.index] : t.index;
      };
      return value(f.terms[0]) == value(f.terms[1]);
    }
    case K::kNot:
      return !holds(f.children[0], binding, state);
    case K::kAnd:
      return std::all_of(f.children.begin(), f.children.end(),
                         [&](const Formula& c) { return holds(c, binding, state); });
    case K::kOr:
      return std::any_of(f.children.begin(), f.children.end(),
                         [&](const Formula& c) { return holds(c, binding, state); });
    case K::kImply:
      return !holds(f.children[0], binding, state) || holds(f.children[1], binding, state);
    case K::kExists:
      return holds_exists(f, binding, state);
    case K::kForall: {
      // forall x: phi  ==  no x with not phi.
      const std::vector<Variable>& vars = f.variables;
      // Recursive lambda over the variables, stopping at the first counterexample.
      auto refute = [&](auto& self, std::size_t i) -> bool {
        if (i == vars.size()) return !holds(f.children[0], binding, state);
        return any_object(vars[i], [&](int o) {
          binding[vars[i].slot] = o;
          return self(self, i + 1);
        });
      };
      return !refute(refute, 0);
    }
  }
  return false;
}

bool FormulaEvaluator::holds_exists(const Formula& f, std::vector<int>& binding,
                                    const AtomSet& state) {
  auto it = exists_chains_.find(&f);
  if (it == exists_chains_.end()) {
    // (exists (?a) (exists (?b) (and ...))) searches ?a, ?b over the conjuncts in one go.
    std::vector<Variable> vars;
    const Formula* body = &f;
    while (body->kind == Formula::Kind::kExists) {
      vars.insert(vars.end(), body->variables.begin(), body->variables.end());
      body = &body->children[0];
    }
    std::vector<const Formula*> conjuncts;
    flatten_conjunction(*body, conjuncts);
    it = exists_chains_.emplace(&f, std::make_pair(std::move(vars), std::move(conjuncts))).first;
  }
  return search(it->second.first, it->second.second, binding, state, [] { return true; });
}

const FormulaEvaluator::Schedule& FormulaEvaluator::schedule(
    const std::vector<Variable>& vars, const std::vector<const Formula*>& conjuncts) {
  const auto key =
      std::make_pair(static_cast<const void*>(&vars),
                     conjuncts.empty() ? nullptr : static_cast<const void*>(conjuncts[0]));
  auto it = schedules_.find(key);
  if (it != schedules_.end()) return it->second;
  Schedule plan(vars.size() + 1);
  std::vector<int> slots;
  for (const Formula* c : conjuncts) {
    slots.clear();
    collect_variable_slots(*c, slots);
    std::size_t level = 0;
    for (std::size_t i = 0; i < vars.size(); ++i) {
      if (std::find(slots.begin(), slots.end(), vars[i].slot) != slots.end()) level = i + 1;
    }
    plan[level].push_back(c);
  }
  return schedules_.emplace(key, std::move(plan)).first->second;
}

std::optional<double> FormulaEvaluator::evaluate(const NumericExpression& e,
                                                 const std::vector<int>& binding,
                                                 GroundAtom* missing) const {
  using K = NumericExpression::Kind;
  if (e.kind == K::kConstant) return e.value;
  if (e.kind == K::kFunction) {
    GroundAtom key{e.function, {}};
    for (const Term& t : e.args) key.args.push_back(t.is_variable() ? binding[t.index] : t.index);
    auto it = values_.find(key);
    if (it == values_.end()) {
      if (missing) *missing = key;
      return std::nullopt;
    }
    return it->second;
  }
  std::vector<double> v;
  for (const NumericExpression& c : e.children) {
    auto x = evaluate(c, binding, missing);
    if (!x) return std::nullopt;
    v.push_back(*x);
  }
  if (v.empty()) return 0.0;
  switch (e.kind) {
    case K::kAdd: {
      double s = 0;
      for (double x : v) s += x;
      return s;
    }
    case K::kSubtract:
      return v.size() == 1 ? -v[0] : v[0] - v[1];
    case K::kMultiply: {
      double p = 1;
      for (double x : v) p *= x;
      return p;
    }
    case K::kDivide:
      return v.size() == 1 ? v[0] : v[0] / v[1];
    case K::kNegate:
      return -v[0];
    default:
      return std::nullopt;
  }
}

}  // namespace fleetplan::planner
