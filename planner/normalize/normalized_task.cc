#include "planner/normalize/normalized_task.h"

#include <map>

namespace fleetplan::planner {

namespace {

using SlotNames = std::map<int, std::string>;

void add_names(SlotNames& names, const std::vector<Variable>& variables) {
  for (const auto& v : variables) names[v.slot] = v.name;
}

std::string term_string(const LiftedTask& lifted, const SlotNames& names, const Term& t) {
  if (!t.is_variable()) return lifted.objects[t.index].name;
  auto it = names.find(t.index);
  if (it != names.end()) return it->second;
  std::string s = "?_";
  s += std::to_string(t.index);
  return s;
}

std::string literal_string(const LiftedTask& lifted, const NormalizedTask& task,
                           const SlotNames& names, const Literal& l) {
  std::string s = "(";
  s += l.kind == Literal::Kind::kEquals ? "=" : task.predicates[l.predicate].name;
  for (const auto& t : l.args) {
    s += " ";
    s += term_string(lifted, names, t);
  }
  s += ")";
  if (!l.negated) return s;
  std::string negated = "(not ";
  negated += s;
  negated += ")";
  return negated;
}

std::string conjunction_string(const LiftedTask& lifted, const NormalizedTask& task,
                               const SlotNames& names, const std::vector<Literal>& literals) {
  std::string s = "(and";
  for (const auto& l : literals) {
    s += " ";
    s += literal_string(lifted, task, names, l);
  }
  s += ")";
  return s;
}

std::string variables_string(const std::vector<Variable>& variables) {
  std::string s = "(";
  for (std::size_t i = 0; i < variables.size(); ++i) s += (i ? " " : "") + variables[i].name;
  return s + ")";
}

}  // namespace

std::string to_string(const LiftedTask& lifted, const NormalizedTask& task, const Literal& literal,
                      const std::vector<Variable>& scope) {
  SlotNames names;
  add_names(names, scope);
  return literal_string(lifted, task, names, literal);
}

std::string to_string(const LiftedTask& lifted, const NormalizedTask& task) {
  std::string out;
  for (const auto& a : task.actions) {
    SlotNames names;
    add_names(names, a.parameters);
    for (const auto& e : a.effects) add_names(names, e.variables);
    out += "(:action " + a.name + " " + variables_string(a.parameters) + "\n  :pre " +
           conjunction_string(lifted, task, names, a.precondition) + "\n";
    for (const auto& e : a.effects) {
      Literal head = Literal::atom(e.predicate, e.args, e.negated);
      out += "  :eff (forall " + variables_string(e.variables) + " (when " +
             conjunction_string(lifted, task, names, e.condition) + " " +
             literal_string(lifted, task, names, head) + "))\n";
    }
    out += ")\n";
  }
  for (const auto& ax : task.axioms) {
    SlotNames names;
    add_names(names, ax.variables);
    Literal head = Literal::atom(ax.predicate, ax.head_args);
    out += "(:derived " + literal_string(lifted, task, names, head) + " " +
           conjunction_string(lifted, task, names, ax.body) + ") ; layer " +
           std::to_string(task.predicates[ax.predicate].layer) + "\n";
  }
  out += "(:goal " + conjunction_string(lifted, task, {}, task.goal) + ")\n";
  return out;
}

}  // namespace fleetplan::planner
