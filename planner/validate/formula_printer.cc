#include "planner/validate/formula_printer.h"

namespace fleetplan::planner {

namespace {

class Printer {
 public:
  Printer(const LiftedTask& task, std::vector<int> binding, std::vector<std::string> names)
      : task_(task), binding_(std::move(binding)), names_(std::move(names)) {}

  std::string print(const Formula& f) {
    using K = Formula::Kind;
    switch (f.kind) {
      case K::kTrue:
        return "(and)";
      case K::kFalse:
        return "(or)";
      case K::kAtom: {
        std::string s = "(" + task_.predicates[f.atom.predicate].name;
        for (const Term& t : f.atom.args) s.append(" ").append(term(t));
        return s + ")";
      }
      case K::kEquals:
        return std::string("(= ").append(term(f.terms[0])).append(" ").append(term(f.terms[1])) +
               ")";
      case K::kNot:
        return std::string("(not ").append(print(f.children[0])).append(")");
      case K::kAnd:
        return connective("and", f);
      case K::kOr:
        return connective("or", f);
      case K::kImply:
        return connective("imply", f);
      case K::kExists:
        return quantifier("exists", f);
      case K::kForall:
        return quantifier("forall", f);
    }
    return "?";
  }

 private:
  std::string term(const Term& t) {
    if (!t.is_variable()) return task_.objects[t.index].name;
    const int slot = t.index;
    if (slot < static_cast<int>(binding_.size()) && binding_[slot] >= 0) {
      return task_.objects[binding_[slot]].name;
    }
    if (slot < static_cast<int>(names_.size()) && !names_[slot].empty()) return names_[slot];
    return "?v" + std::to_string(slot);
  }

  std::string connective(const char* op, const Formula& f) {
    std::string s = std::string("(") + op;
    for (const Formula& c : f.children) s.append(" ").append(print(c));
    return s + ")";
  }

  std::string quantifier(const char* op, const Formula& f) {
    std::string s = std::string("(") + op + " (";
    for (std::size_t i = 0; i < f.variables.size(); ++i) {
      const Variable& v = f.variables[i];
      // The evaluator leaves the last tried object in a quantified slot: it is not a binding.
      if (v.slot >= static_cast<int>(binding_.size())) binding_.resize(v.slot + 1, -1);
      if (v.slot >= static_cast<int>(names_.size())) names_.resize(v.slot + 1);
      binding_[v.slot] = -1;
      names_[v.slot] = v.name;
      if (i > 0) s += " ";
      s.append(v.name).append(type_suffix(v));
    }
    return s.append(") ").append(print(f.children[0])).append(")");
  }

  std::string type_suffix(const Variable& v) const {
    // Untyped domains read better without "- object" everywhere.
    if (v.types.empty() || (v.types.size() == 1 && v.types[0] == 0)) return "";
    if (v.types.size() == 1) return " - " + task_.types[v.types[0]].name;
    std::string s = " - (either";
    for (int t : v.types) s.append(" ").append(task_.types[t].name);
    return s + ")";
  }

  const LiftedTask& task_;
  std::vector<int> binding_;
  std::vector<std::string> names_;
};

}  // namespace

std::string to_pddl(const LiftedTask& task, const Formula& f, const std::vector<int>& binding,
                    const std::vector<std::string>& names) {
  return Printer(task, binding, names).print(f);
}

std::vector<std::string> explain_false(const LiftedTask& task, FormulaEvaluator& eval,
                                       const Formula& f, std::vector<int>& binding,
                                       const AtomSet& state,
                                       const std::vector<std::string>& names) {
  std::vector<const Formula*> conjuncts;
  flatten_conjunction(f, conjuncts);
  std::vector<std::string> out;
  for (const Formula* c : conjuncts) {
    // Evaluate on a copy: evaluation overwrites quantified slots, printing must see the binding.
    std::vector<int> scratch = binding;
    if (!eval.holds(*c, scratch, state)) out.push_back(to_pddl(task, *c, binding, names));
  }
  return out;
}

}  // namespace fleetplan::planner
