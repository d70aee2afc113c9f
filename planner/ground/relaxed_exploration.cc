#include "planner/ground/relaxed_exploration.h"

#include <algorithm>

namespace fleetplan::planner {

namespace {

struct Rule {
  JoinQuery query;
  int head_predicate = 0;
  std::vector<Term> head_args;
  int num_slots = 0;
  std::vector<int> binding;
};

Rule make_rule(JoinQuery query, int head_predicate, std::vector<Term> head_args) {
  Rule r;
  r.query = std::move(query);
  r.head_predicate = head_predicate;
  r.head_args = std::move(head_args);
  return r;
}

struct Trigger {
  int rule = 0;
  JoinPlan plan;
};

std::vector<Term> slot_terms(const std::vector<Variable>& variables) {
  std::vector<Term> terms;
  for (const auto& v : variables) terms.push_back(Term::variable(v.slot));
  return terms;
}

int slots_needed(const std::vector<Term>& terms, int at_least) {
  for (const auto& t : terms) {
    if (t.is_variable()) at_least = std::max(at_least, t.index + 1);
  }
  return at_least;
}

}  // namespace

JoinQuery condition_query(const NormalizedTask& task, const std::vector<Literal>& literals,
                          const std::vector<Variable>& variables, int num_slots,
                          TypeDomains& domains) {
  JoinQuery q;
  for (const auto& v : variables) num_slots = std::max(num_slots, v.slot + 1);
  for (const auto& l : literals) num_slots = slots_needed(l.args, num_slots);
  q.domains.assign(num_slots, nullptr);
  for (const auto& l : literals) {
    if (l.kind == Literal::Kind::kEquals) {
      q.filters.push_back(
          {l.negated ? JoinFilter::Kind::kNotEquals : JoinFilter::Kind::kEquals, -1, l.args});
    } else if (!l.negated) {
      q.atoms.push_back({l.predicate, l.args});
    } else if (task.predicates[l.predicate].is_static) {
      q.filters.push_back({JoinFilter::Kind::kAbsent, l.predicate, l.args});
    }
    // A negated changing atom is relaxed away: it does not restrict reachability.
  }
  for (const auto& v : variables) {
    q.domains[v.slot] = domains.get(v.types.empty() ? std::vector<int>{0} : v.types);
  }
  auto cover = [&](const std::vector<Term>& terms) {
    for (const auto& t : terms) {
      if (t.is_variable() && !q.domains[t.index]) q.domains[t.index] = domains.get({0});
    }
  };
  for (const auto& a : q.atoms) cover(a.args);
  for (const auto& f : q.filters) cover(f.args);
  return q;
}

ExplorationResult explore(const LiftedTask& lifted, const NormalizedTask& task,
                          TypeDomains& domains) {
  const int num_task_predicates = static_cast<int>(task.predicates.size());
  std::vector<int> arities;
  for (const auto& p : task.predicates) arities.push_back(p.arity);
  std::vector<int> action_instances, axiom_instances;
  for (const auto& a : task.actions) {
    action_instances.push_back(static_cast<int>(arities.size()));
    arities.push_back(static_cast<int>(a.parameters.size()));
  }
  for (const auto& ax : task.axioms) {
    axiom_instances.push_back(static_cast<int>(arities.size()));
    arities.push_back(static_cast<int>(ax.variables.size()));
  }
  ExplorationResult result{AtomModel(arities), action_instances, axiom_instances, 0, 0};
  AtomModel& model = result.model;

  std::vector<Rule> rules;
  for (std::size_t i = 0; i < task.actions.size(); ++i) {
    const NormalAction& a = task.actions[i];
    Rule applicable =
        make_rule(condition_query(task, a.precondition, a.parameters, a.num_variables, domains),
                  action_instances[i], slot_terms(a.parameters));
    rules.push_back(std::move(applicable));
    for (const auto& e : a.effects) {
      if (e.negated) continue;
      std::vector<Variable> vars = e.variables;
      Rule effect = make_rule(condition_query(task, e.condition, vars, a.num_variables, domains),
                              e.predicate, e.args);
      const int n = static_cast<int>(effect.query.domains.size());
      effect.query.domains.resize(std::max(n, slots_needed(e.args, a.num_variables)), nullptr);
      for (const auto& t : e.args) {
        if (t.is_variable() && !effect.query.domains[t.index]) {
          effect.query.domains[t.index] = domains.get({0});
        }
      }
      // The parameters come bound (and type-checked) with the action instance.
      for (const auto& p : a.parameters) effect.query.domains[p.slot] = nullptr;
      effect.query.atoms.insert(effect.query.atoms.begin(),
                                JoinAtom{action_instances[i], slot_terms(a.parameters)});
      rules.push_back(std::move(effect));
    }
  }
  for (std::size_t j = 0; j < task.axioms.size(); ++j) {
    const NormalAxiom& ax = task.axioms[j];
    Rule body = make_rule(condition_query(task, ax.body, ax.variables, ax.num_variables, domains),
                          axiom_instances[j], slot_terms(ax.variables));
    const std::size_t num_slots = body.query.domains.size();
    rules.push_back(std::move(body));
    // The projection onto the head: every slot comes bound with the axiom instance.
    Rule head;
    head.query.atoms.push_back({axiom_instances[j], slot_terms(ax.variables)});
    head.query.domains.assign(num_slots, nullptr);
    head.head_predicate = ax.predicate;
    head.head_args = ax.head_args;
    rules.push_back(std::move(head));
  }
  result.num_rules = rules.size();

  auto is_static = [&](int model_predicate) {
    return model_predicate < num_task_predicates && task.predicates[model_predicate].is_static;
  };
  std::vector<std::vector<Trigger>> triggers(model.num_predicates());
  std::vector<std::pair<int, JoinPlan>> static_rules;
  for (int r = 0; r < static_cast<int>(rules.size()); ++r) {
    Rule& rule = rules[r];
    rule.num_slots = static_cast<int>(rule.query.domains.size());
    rule.binding.assign(rule.num_slots, -1);
    bool only_static = true;
    for (int k = 0; k < static_cast<int>(rule.query.atoms.size()); ++k) {
      const int p = rule.query.atoms[k].predicate;
      if (is_static(p)) continue;
      only_static = false;
      triggers[p].push_back({r, compile_join(rule.query, model, k, {})});
    }
    if (only_static) static_rules.emplace_back(r, compile_join(rule.query, model, -1, {}));
  }

  std::vector<AtomId> queue;
  std::vector<int> head_args;
  auto emit_for = [&](const Rule& rule) {
    const Rule* r = &rule;
    return [&, r](const std::vector<int>& binding) {
      head_args.clear();
      for (const auto& t : r->head_args) {
        head_args.push_back(t.is_variable() ? binding[t.index] : t.index);
      }
      auto [id, is_new] = model.insert(r->head_predicate, head_args.data());
      if (is_new) queue.push_back(id);
    };
  };

  for (const auto& atom : lifted.init) {
    if (atom.predicate < 0 || atom.predicate >= num_task_predicates) continue;
    if (task.predicates[atom.predicate].is_derived) continue;  // derived atoms are never given
    auto [id, is_new] = model.insert(atom.predicate, atom.args.data());
    if (!is_new) continue;
    if (is_static(atom.predicate)) {
      model.publish(id);
    } else {
      queue.push_back(id);
    }
  }
  for (auto& [r, plan] : static_rules) {
    Rule& rule = rules[r];
    run_join(rule.query, plan, model, rule.binding, emit_for(rule));
  }
  std::vector<int> trigger_args;
  for (std::size_t next = 0; next < queue.size(); ++next) {
    const AtomId id = queue[next];
    model.publish(id);
    const int p = model.predicate(id);
    trigger_args.assign(model.args(id), model.args(id) + model.arity(p));
    for (auto& trigger : triggers[p]) {
      Rule& rule = rules[trigger.rule];
      run_join(rule.query, trigger.plan, model, rule.binding, emit_for(rule), trigger_args.data());
    }
  }
  result.queue_pushes = queue.size();
  return result;
}

}  // namespace fleetplan::planner
