#include "dispatcher/world/world.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <sstream>

#include "planner/pddl/front_end.h"
#include "planner/pddl/signature.h"
#include "planner/validate/axiom_evaluator.h"
#include "planner/validate/formula_evaluator.h"
#include "planner/validate/formula_printer.h"
#include "planner/validate/plan_reader.h"
#include "planner/validate/validator.h"

namespace fleetplan::dispatcher {

namespace {

using planner::AtomSet;
using planner::Formula;
using planner::GroundAtom;

std::string problem_text(const std::string& domain_name, const std::string& objects,
                         const std::string& init, const std::string& goal) {
  return fmt::format("(define (problem world)\n  (:domain {})\n  (:objects {})\n  (:init {})\n"
                     "  (:goal {}))\n",
                     domain_name, objects, init, goal);
}

std::string number(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

// Patterns match when their predicates agree and every argument agrees or is "any".
bool matches(const AtomPattern& a, const AtomPattern& b) {
  if (a.predicate != b.predicate || a.args.size() != b.args.size()) return false;
  for (std::size_t k = 0; k < a.args.size(); ++k) {
    if (a.args[k] >= 0 && b.args[k] >= 0 && a.args[k] != b.args[k]) return false;
  }
  return true;
}

bool any_match(const std::vector<AtomPattern>& xs, const std::vector<AtomPattern>& ys,
               bool opposite_writes_only) {
  for (const AtomPattern& x : xs) {
    for (const AtomPattern& y : ys) {
      if (opposite_writes_only && x.add == y.add) continue;
      if (matches(x, y)) return true;
    }
  }
  return false;
}

}  // namespace

bool must_follow(const StepAccess& earlier, const StepAccess& later) {
  return any_match(earlier.writes, later.reads, false) ||
         any_match(earlier.reads, later.writes, false) ||
         any_match(earlier.writes, later.writes, true);
}

World::World(std::shared_ptr<const planner::pddl::ast::Domain> domain, const std::string& objects,
             const std::string& init, const std::vector<std::string>& placeholders)
    : domain_(std::move(domain)), objects_(objects) {
  const std::string text = problem_text(planner::pddl::domain_name(*domain_), objects, init, "(and)");
  task_ = planner::pddl::build_task(
      *domain_,
      planner::pddl::parse_problem(text, "the world (pddl.objects, pddl.init and the placeholders)"),
      {}, nullptr);
  index_placeholders(placeholders);
}

World::World(std::shared_ptr<const planner::pddl::ast::Domain> domain,
             const std::string& problem, const std::string& problem_name)
    : domain_(std::move(domain)) {
  task_ = planner::pddl::build_task(*domain_, planner::pddl::parse_problem(problem, problem_name),
                                    {}, nullptr);
  index_placeholders({});
}

World::World(const std::string& domain_text, const std::string& domain_file,
             const std::string& objects, const std::string& init,
             const std::vector<std::string>& placeholders)
    : World(std::make_shared<const planner::pddl::ast::Domain>(
                planner::pddl::parse_domain(domain_text, domain_file)),
            objects, init, placeholders) {}

World::~World() = default;

void World::index_placeholders(const std::vector<std::string>& placeholders) {
  placeholder_.assign(task_.objects.size(), 0);
  for (const std::string& name : placeholders) {
    const int o = task_.find_object(name);
    if (o >= 0) placeholder_[o] = 1;
  }
  for (const GroundAtom& atom : task_.init) {
    if (is_own(atom)) initial_own_.insert(atom);
  }
  // The basic predicates each derived one reads, through chains of axioms.
  const int predicates = static_cast<int>(task_.predicates.size());
  std::vector<std::set<int>> direct(predicates);
  std::function<void(const Formula&, std::set<int>&)> collect = [&](const Formula& f,
                                                                    std::set<int>& out) {
    if (f.kind == Formula::Kind::kAtom) out.insert(f.atom.predicate);
    for (const Formula& child : f.children) collect(child, out);
  };
  for (const planner::Axiom& axiom : task_.axioms) collect(axiom.body, direct[axiom.predicate]);
  basic_of_derived_.assign(predicates, {});
  for (int p = 0; p < predicates; ++p) {
    if (!task_.predicates[p].is_derived) continue;
    std::set<int> seen{p}, basic;
    std::vector<int> work{p};
    while (!work.empty()) {
      const int q = work.back();
      work.pop_back();
      for (int r : direct[q]) {
        if (!seen.insert(r).second) continue;
        if (task_.predicates[r].is_derived) {
          work.push_back(r);
        } else {
          basic.insert(r);
        }
      }
    }
    basic_of_derived_[p].assign(basic.begin(), basic.end());
  }
  eval_ = std::make_unique<planner::FormulaEvaluator>(task_);
  axioms_ = std::make_unique<planner::AxiomStateView>(task_, *eval_);
  binding_.assign(std::max(1, eval_->max_slots()), -1);
}

bool World::is_own(const GroundAtom& atom) const {
  return std::any_of(atom.args.begin(), atom.args.end(),
                     [&](int o) { return o >= 0 && placeholder_[o]; });
}

WorldState World::initial_state() const {
  WorldState state;
  for (const GroundAtom& atom : task_.init) {
    if (!is_own(atom)) state.shared.insert(atom);
  }
  return state;
}

WorldStep World::resolve(const std::string& text) const {
  const planner::Plan plan = planner::read_plan(text, "plan step");
  if (plan.steps.size() != 1) throw WorldError({}, "not one plan step: " + text);
  const planner::PlanStep& step = plan.steps[0];
  WorldStep out;
  out.text = step.to_string();
  out.action = task_.find_action(step.action);
  if (out.action < 0) throw WorldError({}, "step " + out.text + ": no action " + step.action);
  const planner::Action& action = task_.actions[out.action];
  if (step.args.size() != action.parameters.size()) {
    throw WorldError({}, fmt::format("step {}: {} takes {} argument(s)", out.text, action.name,
                                     action.parameters.size()));
  }
  for (std::size_t k = 0; k < step.args.size(); ++k) {
    const int o = task_.find_object(step.args[k]);
    if (o < 0) throw WorldError({}, "step " + out.text + ": no object " + step.args[k]);
    const planner::Variable& parameter = action.parameters[k];
    if (!parameter.types.empty() && !task_.fits(o, parameter.types)) {
      throw WorldError({}, fmt::format("step {}: {} is not of the type of {}", out.text,
                                       step.args[k], parameter.name));
    }
    out.args.push_back(o);
  }
  return out;
}

planner::GroundAtom World::parse_fact(const std::string& text) const {
  planner::Plan plan;
  try {
    plan = planner::read_plan(text, "fact");  // "(name obj ...)", the shape of a plan step
  } catch (const planner::InputError&) {
    throw WorldError({}, "not a fact: '" + text + "' (expected a ground atom like (at tray ward-a))");
  }
  if (plan.steps.size() != 1) throw WorldError({}, "not one fact: '" + text + "'");
  const planner::PlanStep& step = plan.steps[0];
  const std::string shown = step.to_string();
  planner::GroundAtom atom;
  atom.predicate = task_.find_predicate(step.action);
  if (atom.predicate < 0) throw WorldError({}, "fact " + shown + ": no predicate " + step.action);
  const planner::Predicate& predicate = task_.predicates[atom.predicate];
  if (predicate.is_derived) {
    throw WorldError({}, "fact " + shown + ": " + predicate.name +
                             " is derived (by the domain's axioms), not observed");
  }
  if (step.args.size() != predicate.parameters.size()) {
    throw WorldError({}, fmt::format("fact {}: {} takes {} argument(s)", shown, predicate.name,
                                     predicate.parameters.size()));
  }
  for (std::size_t k = 0; k < step.args.size(); ++k) {
    const int o = task_.find_object(step.args[k]);
    if (o < 0) throw WorldError({}, "fact " + shown + ": no object " + step.args[k]);
    const planner::Variable& parameter = predicate.parameters[k];
    if (!parameter.types.empty() && !task_.fits(o, parameter.types)) {
      throw WorldError({}, fmt::format("fact {}: {} is not of the type of {}", shown,
                                       step.args[k], parameter.name));
    }
    atom.args.push_back(o);
  }
  if (is_own(atom)) {
    throw WorldError({}, "fact " + shown +
                             ": names a placeholder robot (a task's own role, not a fact of "
                             "the world)");
  }
  return atom;
}

Formula World::parse_goal(const std::string& goal) const {
  const std::string text = problem_text(task_.domain_name, objects_, "", goal);
  const planner::LiftedTask with_goal =
      planner::pddl::build_task(*domain_, planner::pddl::parse_problem(text, "goal"), {}, nullptr);
  return with_goal.goal;  // same objects in the same order: the indices are the world's
}

const AtomSet& World::view(const WorldState& state, int task) {
  scratch_ = state.shared;
  const auto own = state.own.find(task);
  const AtomSet& facts = own == state.own.end() ? initial_own_ : own->second;
  scratch_.insert(facts.begin(), facts.end());
  return axioms_->of(scratch_);
}

void World::bind(const WorldStep& step) {
  std::fill(binding_.begin(), binding_.end(), -1);
  for (std::size_t k = 0; k < step.args.size(); ++k) {
    binding_[task_.actions[step.action].parameters[k].slot] = step.args[k];
  }
}

std::vector<std::string> World::unmet_precondition(const WorldState& state, int task,
                                                   const WorldStep& step) {
  const AtomSet& current = view(state, task);
  bind(step);
  const Formula& pre = task_.actions[step.action].precondition;
  if (eval_->holds(pre, binding_, current)) return {};
  bind(step);
  return planner::explain_false(task_, *eval_, pre, binding_, current);
}

std::vector<std::string> World::unmet_goal(const WorldState& state, int task,
                                           const Formula& goal) {
  const AtomSet& current = view(state, task);
  std::fill(binding_.begin(), binding_.end(), -1);
  if (eval_->holds(goal, binding_, current)) return {};
  std::fill(binding_.begin(), binding_.end(), -1);
  return planner::explain_false(task_, *eval_, goal, binding_, current);
}

World::Effects World::effects(const WorldState& state, int task, const WorldStep& step) {
  const AtomSet& current = view(state, task);
  bind(step);
  // The step applied to a copy: what it added, and the basic atoms it removed.
  AtomSet after = current;
  planner::apply_action(task_.actions[step.action], binding_, current, *eval_, after);
  Effects out;
  for (const GroundAtom& atom : after) {
    if (!current.count(atom)) out.adds.push_back(atom);
  }
  for (const GroundAtom& atom : current) {
    if (!after.count(atom) && !task_.predicates[atom.predicate].is_derived) {
      out.deletes.push_back(atom);
    }
  }
  return out;
}

void World::apply(WorldState& state, int task, const Effects& effects) const {
  auto own_of = [&]() -> AtomSet& {
    auto it = state.own.find(task);
    if (it == state.own.end()) it = state.own.emplace(task, initial_own_).first;
    return it->second;
  };
  for (const GroundAtom& atom : effects.deletes) {
    (is_own(atom) ? own_of() : state.shared).erase(atom);
  }
  for (const GroundAtom& atom : effects.adds) {
    (is_own(atom) ? own_of() : state.shared).insert(atom);
  }
}

void World::apply(WorldState& state, int task, const WorldStep& step) {
  apply(state, task, effects(state, task, step));
}

// The atom with its bound arguments, -1 for an unbound one; nothing for a task's own fact.
std::optional<AtomPattern> World::pattern(const planner::Atom& atom, const std::vector<int>& bound,
                                          bool own) const {
  AtomPattern p;
  p.predicate = atom.predicate;
  for (const planner::Term& term : atom.args) {
    int o = term.index;
    if (term.is_variable()) o = term.index < static_cast<int>(bound.size()) ? bound[term.index] : -1;
    if (o >= 0 && placeholder_[o] && !own) return std::nullopt;
    p.args.push_back(o);
  }
  return p;
}

void World::collect_reads(const Formula& f, const std::vector<int>& bound,
                          std::vector<AtomPattern>& out, bool own) const {
  if (f.kind == Formula::Kind::kAtom) {
    if (task_.predicates[f.atom.predicate].is_derived) {
      for (int basic : basic_of_derived_[f.atom.predicate]) {
        AtomPattern any;
        any.predicate = basic;
        any.args.assign(task_.predicates[basic].parameters.size(), -1);
        out.push_back(std::move(any));
      }
    } else if (auto p = pattern(f.atom, bound, own)) {
      out.push_back(std::move(*p));
    }
  }
  for (const Formula& child : f.children) collect_reads(child, bound, out, own);
}

StepAccess World::access(const WorldStep& step, bool own) const {
  const planner::Action& action = task_.actions[step.action];
  std::vector<int> bound(action.num_variables, -1);
  for (std::size_t k = 0; k < step.args.size(); ++k) bound[action.parameters[k].slot] = step.args[k];
  StepAccess out;
  collect_reads(action.precondition, bound, out.reads, own);
  for (const planner::Effect& effect : action.effects) {
    collect_reads(effect.condition, bound, out.reads, own);
    if (auto write = pattern(effect.atom, bound, own)) {
      write->add = !effect.negated;
      out.writes.push_back(std::move(*write));
    }
  }
  return out;
}

StepAccess World::access(const Formula& goal) const {
  StepAccess out;
  collect_reads(goal, {}, out.reads);
  return out;
}

std::string World::atom_text(const GroundAtom& atom) const {
  return planner::to_string(task_, atom);
}

std::vector<std::string> World::facts(const WorldState& state) const {
  std::vector<std::string> out;
  for (const GroundAtom& atom : state.shared) out.push_back(atom_text(atom));
  std::sort(out.begin(), out.end());
  return out;
}

std::string World::init_text(const WorldState& state) const { return init_text(state, -1); }

std::string World::init_text(const WorldState& state, int task) const {
  std::vector<std::string> parts = facts(state);
  std::vector<std::string> own;
  const auto mine = state.own.find(task);
  for (const GroundAtom& atom : mine == state.own.end() ? initial_own_ : mine->second) {
    own.push_back(atom_text(atom));
  }
  std::sort(own.begin(), own.end());
  parts.insert(parts.end(), own.begin(), own.end());
  for (const planner::FunctionValue& value : task_.init_values) {
    std::string application = "(" + task_.functions[value.function].name;
    for (int o : value.args) application += " " + task_.objects[o].name;
    parts.push_back("(= " + application + ") " + number(value.value) + ")");
  }
  std::string out;
  for (const std::string& part : parts) out += (out.empty() ? "" : " ") + part;
  return out;
}

}  // namespace fleetplan::dispatcher
