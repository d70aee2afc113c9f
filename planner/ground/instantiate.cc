#include "planner/ground/instantiate.h"

#include <algorithm>
#include <boost/container_hash/hash.hpp>
#include <map>
#include <tuple>
#include <unordered_map>

#include "planner/ground/action_cost.h"

namespace fleetplan::planner {

namespace {

bool contains(const std::vector<FactId>& sorted, FactId f) {
  return std::binary_search(sorted.begin(), sorted.end(), f);
}

bool subset(const std::vector<FactId>& a, const std::vector<FactId>& b) {
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

bool disjoint(const std::vector<FactId>& a, const std::vector<FactId>& b) {
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (*i == *j) return false;
    *i < *j ? ++i : ++j;
  }
  return true;
}

auto effect_key(const GroundEffect& e) {
  return std::tie(e.fact, e.is_add, e.condition.pos, e.condition.neg);
}

// Builds ground conditions from literals under a binding.
class LiteralGrounder {
 public:
  LiteralGrounder(const LiftedTask& lifted, const NormalizedTask& task, const AtomModel& model,
                  std::vector<FactId>& fact_of_atom)
      : lifted_(lifted), task_(task), model_(model), fact_of_atom_(fact_of_atom) {}

  const std::vector<int>& values(const std::vector<Term>& args, const std::vector<int>& binding) {
    scratch_.clear();
    for (const auto& t : args) scratch_.push_back(t.is_variable() ? binding[t.index] : t.index);
    return scratch_;
  }

  // False when the literal can never hold in a reachable state.
  bool add(const Literal& l, const std::vector<int>& binding, Condition& out) {
    const auto& v = values(l.args, binding);
    if (l.kind == Literal::Kind::kEquals) return (v[0] == v[1]) != l.negated;
    const AtomId id = model_.find(l.predicate, v.data());
    if (task_.predicates[l.predicate].is_static) return (id >= 0) != l.negated;
    if (id < 0) return l.negated;  // never reachable: always false
    (l.negated ? out.neg : out.pos).push_back(fact_of_atom_[id]);
    return true;
  }

  bool add_all(const std::vector<Literal>& literals, const std::vector<int>& binding,
               Condition& out) {
    for (const auto& l : literals) {
      if (!add(l, binding, out)) return false;
    }
    return normalize_condition(out);
  }

  AtomId atom(int predicate, const std::vector<Term>& args, const std::vector<int>& binding) {
    return model_.find(predicate, values(args, binding).data());
  }

 private:
  const LiftedTask& lifted_;
  const NormalizedTask& task_;
  const AtomModel& model_;
  std::vector<FactId>& fact_of_atom_;
  std::vector<int> scratch_;
};

std::string fact_name(const LiftedTask& lifted, const NormalizedTask& task, int predicate,
                      const int* args) {
  std::string s = "(";
  s += task.predicates[predicate].name;
  for (int i = 0; i < task.predicates[predicate].arity; ++i) {
    s += " ";
    s += lifted.objects[args[i]].name;
  }
  s += ")";
  return s;
}

bool same_operator(const GroundOperator& a, const GroundOperator& b) {
  if (a.name != b.name || a.cost != b.cost || a.precondition.pos != b.precondition.pos ||
      a.precondition.neg != b.precondition.neg || a.effects.size() != b.effects.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.effects.size(); ++i) {
    if (effect_key(a.effects[i]) != effect_key(b.effects[i])) return false;
  }
  return true;
}

std::size_t operator_hash(const GroundOperator& op) {
  std::size_t h = std::hash<std::string>{}(op.name);
  boost::hash_combine(h, boost::hash_range(op.precondition.pos.begin(), op.precondition.pos.end()));
  boost::hash_combine(h, boost::hash_range(op.precondition.neg.begin(), op.precondition.neg.end()));
  for (const auto& e : op.effects) {
    boost::hash_combine(h, e.fact);
    boost::hash_combine(h, e.is_add);
  }
  return h;
}

}  // namespace

bool normalize_condition(Condition& c) {
  for (auto* v : {&c.pos, &c.neg}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  return disjoint(c.pos, c.neg);
}

bool simplify_operator(GroundOperator& op, bool keep_noop_effects) {
  const Condition& pre = op.precondition;
  std::vector<GroundEffect> effects;
  for (auto& e : op.effects) {
    Condition& c = e.condition;
    // The precondition holds whenever the effect is evaluated.
    if (!disjoint(c.pos, pre.neg) || !disjoint(c.neg, pre.pos)) continue;
    std::erase_if(c.pos, [&](FactId f) { return contains(pre.pos, f); });
    std::erase_if(c.neg, [&](FactId f) { return contains(pre.neg, f); });
    effects.push_back(std::move(e));
  }
  std::sort(effects.begin(), effects.end(), [](const GroundEffect& a, const GroundEffect& b) {
    return effect_key(a) < effect_key(b);
  });
  effects.erase(std::unique(effects.begin(), effects.end(),
                            [](const GroundEffect& a, const GroundEffect& b) {
                              return effect_key(a) == effect_key(b);
                            }),
                effects.end());
  // Add wins: a delete is void whenever an add of the same fact fires with it.
  auto overridden = [&](const GroundEffect& del) {
    return std::any_of(effects.begin(), effects.end(), [&](const GroundEffect& add) {
      return add.is_add && add.fact == del.fact && subset(add.condition.pos, del.condition.pos) &&
             subset(add.condition.neg, del.condition.neg);
    });
  };
  std::vector<GroundEffect> kept;
  for (auto& e : effects) {
    if (!e.is_add && overridden(e)) continue;
    kept.push_back(std::move(e));
  }
  if (!keep_noop_effects) {
    auto deleted = [&](FactId f) {
      return std::any_of(kept.begin(), kept.end(),
                         [&](const GroundEffect& e) { return !e.is_add && e.fact == f; });
    };
    std::vector<GroundEffect> changing;
    for (auto& e : kept) {
      const bool noop =
          e.is_add
              ? (contains(pre.pos, e.fact) || contains(e.condition.pos, e.fact)) && !deleted(e.fact)
              : contains(pre.neg, e.fact) || contains(e.condition.neg, e.fact);
      if (!noop) changing.push_back(std::move(e));
    }
    kept = std::move(changing);
  }
  op.effects = std::move(kept);
  return keep_noop_effects || !op.effects.empty();
}

GroundTask instantiate(const LiftedTask& lifted, const NormalizedTask& task,
                       ExplorationResult& explored, TypeDomains& domains,
                       const GroundOptions& options, GroundStatistics& stats) {
  AtomModel& model = explored.model;
  const int num_task_predicates = static_cast<int>(task.predicates.size());
  GroundTask out;
  out.has_action_costs = lifted.has_action_costs;
  out.num_axiom_layers = task.num_axiom_layers;
  for (const auto& o : lifted.objects) out.object_names.push_back(o.name);

  // Facts: every reachable atom that can change or is derived.
  std::vector<FactId> fact_of_atom(model.size(), -1);
  for (AtomId id = 0; id < static_cast<AtomId>(model.size()); ++id) {
    const int p = model.predicate(id);
    if (p >= num_task_predicates || task.predicates[p].is_static) continue;
    fact_of_atom[id] = out.num_facts();
    const int* a = model.args(id);
    // Fact::predicate indexes the lifted task's predicates; the ones normalisation made up
    // (new-axiom@N, new-goal) have none.
    const int lifted_predicate = p < static_cast<int>(lifted.predicates.size()) ? p : -1;
    out.facts.push_back(Fact{fact_name(lifted, task, p, a), lifted_predicate,
                             std::vector<int>(a, a + task.predicates[p].arity),
                             task.predicates[p].is_derived});
  }
  stats.reachable_atoms = out.facts.size();
  LiteralGrounder grounder(lifted, task, model, fact_of_atom);
  ActionCostEvaluator costs(lifted);

  // Operators of one schema can only coincide when the schema has several variants (a split
  // disjunction) or parameters beyond its own (existentials); only those are checked.
  std::vector<int> variants(lifted.actions.size(), 0);
  for (const auto& a : task.actions) {
    variants[a.schema] +=
        1 + (a.parameters.size() > static_cast<std::size_t>(a.num_schema_parameters));
  }
  std::unordered_map<std::size_t, std::vector<OperatorId>> seen;
  std::vector<int> binding;
  for (std::size_t i = 0; i < task.actions.size(); ++i) {
    const NormalAction& a = task.actions[i];
    // Effects with variables of their own are joined against the model, parameters bound.
    std::vector<JoinQuery> queries(a.effects.size());
    std::vector<JoinPlan> plans(a.effects.size());
    std::vector<int> parameter_slots;
    for (const auto& p : a.parameters) parameter_slots.push_back(p.slot);
    int num_slots = a.num_variables;
    for (std::size_t k = 0; k < a.effects.size(); ++k) {
      const NormalEffect& e = a.effects[k];
      if (e.variables.empty()) continue;
      queries[k] = condition_query(task, e.condition, e.variables, a.num_variables, domains);
      for (const auto& t : e.args) {
        if (t.is_variable() && !queries[k].domains.at(t.index)) {
          queries[k].domains[t.index] = domains.get({0});
        }
      }
      for (int s : parameter_slots) {
        if (s < static_cast<int>(queries[k].domains.size())) queries[k].domains[s] = nullptr;
      }
      plans[k] = compile_join(queries[k], model, -1, parameter_slots);
      num_slots = std::max(num_slots, static_cast<int>(queries[k].domains.size()));
    }

    const auto& instances = model.published(explored.action_instances[i]);
    stats.reachable_actions += instances.size();
    for (AtomId inst : instances) {
      binding.assign(num_slots, -1);
      const int* args = model.args(inst);
      for (std::size_t k = 0; k < a.parameters.size(); ++k) binding[a.parameters[k].slot] = args[k];
      GroundOperator op;
      op.name = "(" + a.name;
      for (int k = 0; k < a.num_schema_parameters; ++k) {
        const int obj = binding[a.parameters[k].slot];
        op.args.push_back(obj);
        op.name += " ";
        op.name += lifted.objects[obj].name;
      }
      op.name += ")";
      op.action = a.schema;
      if (!grounder.add_all(a.precondition, binding, op.precondition)) {
        ++stats.operators_dropped_contradictory;
        continue;
      }
      auto add_effect = [&](const NormalEffect& e, const std::vector<int>& b) {
        GroundEffect ge;
        ge.is_add = !e.negated;
        if (!grounder.add_all(e.condition, b, ge.condition)) return;
        const AtomId atom = grounder.atom(e.predicate, e.args, b);
        if (atom < 0) return;  // a delete of an atom that is never reachable
        ge.fact = fact_of_atom[atom];
        op.effects.push_back(std::move(ge));
      };
      for (std::size_t k = 0; k < a.effects.size(); ++k) {
        if (a.effects[k].variables.empty()) {
          add_effect(a.effects[k], binding);
        } else {
          run_join(queries[k], plans[k], model, binding,
                   [&](const std::vector<int>& b) { add_effect(a.effects[k], b); });
        }
      }
      if (!simplify_operator(op, options.keep_noop_effects)) {
        ++stats.operators_dropped_noop;
        continue;
      }
      op.cost = costs.cost(a, binding, op.name, &stats.warnings);
      if (variants[a.schema] > 1) {
        auto& bucket = seen[operator_hash(op)];
        if (std::any_of(bucket.begin(), bucket.end(), [&](OperatorId other) {
              return same_operator(out.operators[other], op);
            })) {
          ++stats.operators_dropped_duplicate;
          continue;
        }
        bucket.push_back(out.num_operators());
      }
      out.operators.push_back(std::move(op));
    }
  }

  // Axioms.
  std::map<std::pair<FactId, std::pair<std::vector<FactId>, std::vector<FactId>>>, bool>
      seen_axioms;
  for (std::size_t j = 0; j < task.axioms.size(); ++j) {
    const NormalAxiom& ax = task.axioms[j];
    const auto& instances = model.published(explored.axiom_instances[j]);
    stats.reachable_axioms += instances.size();
    for (AtomId inst : instances) {
      binding.assign(std::max<int>(ax.num_variables, 1), -1);
      for (std::size_t k = 0; k < ax.variables.size(); ++k) {
        const int slot = ax.variables[k].slot;
        if (slot >= static_cast<int>(binding.size())) binding.resize(slot + 1, -1);
        binding[slot] = model.args(inst)[k];
      }
      GroundAxiom ga;
      if (!grounder.add_all(ax.body, binding, ga.body)) continue;
      const AtomId head = grounder.atom(ax.predicate, ax.head_args, binding);
      if (head < 0) continue;
      ga.head = fact_of_atom[head];
      if (contains(ga.body.pos, ga.head)) continue;  // p :- p, ... derives nothing
      ga.layer = task.predicates[ax.predicate].layer;
      if (!seen_axioms
               .emplace(std::make_pair(ga.head, std::make_pair(ga.body.pos, ga.body.neg)), true)
               .second) {
        continue;
      }
      out.axioms.push_back(std::move(ga));
    }
  }
  std::stable_sort(out.axioms.begin(), out.axioms.end(),
                   [](const GroundAxiom& a, const GroundAxiom& b) { return a.layer < b.layer; });

  // Initial state.
  for (const auto& atom : lifted.init) {
    if (atom.predicate < 0 || atom.predicate >= num_task_predicates) continue;
    const auto& p = task.predicates[atom.predicate];
    if (p.is_static || p.is_derived) continue;
    const AtomId id = model.find(atom.predicate, atom.args.data());
    if (id >= 0) out.initial_state.push_back(fact_of_atom[id]);
  }
  std::sort(out.initial_state.begin(), out.initial_state.end());
  out.initial_state.erase(std::unique(out.initial_state.begin(), out.initial_state.end()),
                          out.initial_state.end());

  // Goal. A literal that can never hold still gets a fact of its own (one nothing changes), so
  // the task says honestly that it is unsolvable.
  const std::vector<int> no_binding;
  for (const auto& l : task.goal) {
    Condition c;
    if (grounder.add(l, no_binding, c)) {
      out.goal.pos.insert(out.goal.pos.end(), c.pos.begin(), c.pos.end());
      out.goal.neg.insert(out.goal.neg.end(), c.neg.begin(), c.neg.end());
      continue;
    }
    stats.goal_relaxed_reachable = false;
    const FactId f = out.num_facts();
    const auto& v = grounder.values(l.args, no_binding);
    if (l.kind == Literal::Kind::kEquals) {
      out.facts.push_back(Fact{"(unsatisfiable-goal)", -1, {}, false});
    } else {
      const bool lifted_predicate = l.predicate < static_cast<int>(lifted.predicates.size());
      out.facts.push_back(Fact{fact_name(lifted, task, l.predicate, v.data()),
                               lifted_predicate ? l.predicate : -1, v,
                               task.predicates[l.predicate].is_derived});
    }
    // A negated atom that is statically true: the atom holds from the start, forever.
    if (l.negated && l.kind == Literal::Kind::kAtom) {
      out.initial_state.push_back(f);
      out.goal.neg.push_back(f);
    } else {
      out.goal.pos.push_back(f);
    }
  }
  normalize_condition(out.goal);
  return out;
}

}  // namespace fleetplan::planner
