#include "planner/ground/relevance.h"

#include <algorithm>
#include <numeric>
#include <tuple>
#include <utility>

namespace fleetplan::planner {

namespace {

class RelevanceAnalysis {
 public:
  RelevanceAnalysis(const GroundTask& task, Relevance kind,
                    const std::vector<std::vector<FactId>>* variables)
      : task_(task),
        variables_(variables),
        kind_(kind),
        pos_(task.num_facts(), false),
        neg_(task.num_facts(), false),
        adders_(task.num_facts()),
        deleters_(task.num_facts()),
        axioms_of_(task.num_facts()),
        op_relevant_(task.num_operators(), false),
        axiom_relevant_(task.axioms.size(), false) {
    for (OperatorId o = 0; o < task.num_operators(); ++o) {
      const auto& effects = task.operators[o].effects;
      for (int e = 0; e < static_cast<int>(effects.size()); ++e) {
        (effects[e].is_add ? adders_ : deleters_)[effects[e].fact].emplace_back(o, e);
      }
    }
    for (int a = 0; a < static_cast<int>(task.axioms.size()); ++a) {
      axioms_of_[task.axioms[a].head].push_back(a);
    }
    if (variables_) {
      variable_of_.assign(task.num_facts(), -1);
      for (std::size_t v = 0; v < variables_->size(); ++v) {
        for (FactId f : (*variables_)[v]) variable_of_[f] = static_cast<int>(v);
      }
      variable_done_pos_.assign(variables_->size(), false);
      variable_done_neg_.assign(variables_->size(), false);
    }
  }

  void run() {
    mark(task_.goal, false);
    while (!queue_.empty()) {
      auto [fact, negative] = queue_.back();
      queue_.pop_back();
      if (kind_ == Relevance::kCausal) {
        // Any effect on the fact makes the operator relevant, and with it all it mentions.
        for (const auto* list : {&adders_[fact], &deleters_[fact]}) {
          for (auto [o, e] : *list) {
            if (op_relevant_[o]) continue;
            op_relevant_[o] = true;
            const auto& op = task_.operators[o];
            mark(op.precondition, false);
            for (const auto& eff : op.effects) {
              mark(eff.condition, false);
              if (!variables_) mark_fact(eff.fact, false);
            }
          }
        }
      } else {
        // Only an effect that makes the fact as needed helps, and only its condition matters.
        for (auto [o, e] : (negative ? deleters_ : adders_)[fact]) {
          const auto& op = task_.operators[o];
          if (!op_relevant_[o]) {
            op_relevant_[o] = true;
            mark(op.precondition, false);
          }
          mark(op.effects[e].condition, false);
        }
      }
      for (int a : axioms_of_[fact]) {
        if (axiom_relevant_[a]) continue;
        axiom_relevant_[a] = true;
        mark(task_.axioms[a].body, false);
        mark(task_.axioms[a].body, true);
      }
    }
  }

  bool operator_relevant(OperatorId o) const { return op_relevant_[o]; }
  bool axiom_relevant(int a) const { return axiom_relevant_[a]; }
  bool fact_relevant(FactId f) const { return pos_[f] || neg_[f]; }

 private:
  void mark_fact(FactId f, bool negative) {
    auto& flags = negative ? neg_ : pos_;
    if (flags[f]) return;
    flags[f] = true;
    queue_.emplace_back(f, negative);
    // A variable is relevant as a whole: so is every other value of it.
    if (variables_ && variable_of_[f] >= 0) {
      auto& done = negative ? variable_done_neg_ : variable_done_pos_;
      const int v = variable_of_[f];
      if (done[v]) return;
      done[v] = true;
      for (FactId g : (*variables_)[v]) mark_fact(g, negative);
    }
  }
  // `flip`: the condition must become false (a negatively relevant derived fact's body).
  void mark(const Condition& c, bool flip) {
    for (FactId f : c.pos) mark_fact(f, flip);
    for (FactId f : c.neg) mark_fact(f, !flip);
  }

  const GroundTask& task_;
  const std::vector<std::vector<FactId>>* variables_;
  std::vector<int> variable_of_;
  std::vector<bool> variable_done_pos_, variable_done_neg_;
  Relevance kind_;
  std::vector<bool> pos_, neg_;
  std::vector<std::vector<std::pair<OperatorId, int>>> adders_, deleters_;
  std::vector<std::vector<int>> axioms_of_;
  std::vector<bool> op_relevant_, axiom_relevant_;
  std::vector<std::pair<FactId, bool>> queue_;
};

void remap(std::vector<FactId>& facts, const std::vector<FactId>& new_id) {
  for (auto& f : facts) f = new_id[f];
  std::sort(facts.begin(), facts.end());
}

void remap(Condition& c, const std::vector<FactId>& new_id) {
  remap(c.pos, new_id);
  remap(c.neg, new_id);
}

}  // namespace

RelevanceStatistics remove_irrelevant(GroundTask& task, Relevance kind,
                                      const std::vector<std::vector<FactId>>* variables) {
  RelevanceAnalysis analysis(task, kind, kind == Relevance::kCausal ? variables : nullptr);
  analysis.run();
  RelevanceStatistics stats;
  std::vector<GroundOperator> operators;
  for (OperatorId o = 0; o < task.num_operators(); ++o) {
    if (!analysis.operator_relevant(o)) {
      ++stats.operators_removed;
      continue;
    }
    GroundOperator& op = task.operators[o];
    const std::size_t before = op.effects.size();
    std::erase_if(op.effects,
                  [&](const GroundEffect& e) { return !analysis.fact_relevant(e.fact); });
    stats.effects_removed += before - op.effects.size();
    operators.push_back(std::move(op));
  }
  task.operators = std::move(operators);
  std::vector<GroundAxiom> axioms;
  for (int a = 0; a < static_cast<int>(task.axioms.size()); ++a) {
    if (analysis.axiom_relevant(a)) {
      axioms.push_back(std::move(task.axioms[a]));
    } else {
      ++stats.axioms_removed;
    }
  }
  task.axioms = std::move(axioms);
  return stats;
}

std::vector<FactId> compact(GroundTask& task) {
  std::vector<bool> used(task.num_facts(), false);
  auto use = [&](const Condition& c) {
    for (FactId f : c.pos) used[f] = true;
    for (FactId f : c.neg) used[f] = true;
  };
  for (const auto& op : task.operators) {
    use(op.precondition);
    for (const auto& e : op.effects) {
      use(e.condition);
      used[e.fact] = true;
    }
  }
  for (const auto& ax : task.axioms) {
    use(ax.body);
    used[ax.head] = true;
  }
  use(task.goal);

  std::vector<FactId> order;
  for (FactId f = 0; f < task.num_facts(); ++f) {
    if (used[f]) order.push_back(f);
  }
  std::stable_sort(order.begin(), order.end(), [&](FactId a, FactId b) {
    const Fact& x = task.facts[a];
    const Fact& y = task.facts[b];
    return std::tie(x.predicate, x.args) < std::tie(y.predicate, y.args);
  });
  std::vector<FactId> new_id(task.num_facts(), -1);
  std::vector<Fact> facts;
  for (FactId f : order) {
    new_id[f] = static_cast<FactId>(facts.size());
    facts.push_back(std::move(task.facts[f]));
  }
  task.facts = std::move(facts);

  for (auto& op : task.operators) {
    remap(op.precondition, new_id);
    for (auto& e : op.effects) {
      remap(e.condition, new_id);
      e.fact = new_id[e.fact];
    }
  }
  for (auto& ax : task.axioms) {
    remap(ax.body, new_id);
    ax.head = new_id[ax.head];
  }
  remap(task.goal, new_id);
  std::vector<FactId> init;
  for (FactId f : task.initial_state) {
    if (new_id[f] >= 0) init.push_back(new_id[f]);
  }
  std::sort(init.begin(), init.end());
  task.initial_state = std::move(init);

  // By schema and arguments (the order of the names, without comparing strings); sorting
  // indices and moving each operator once is much cheaper than sorting the operators.
  std::vector<OperatorId> order_ops(task.operators.size());
  std::iota(order_ops.begin(), order_ops.end(), 0);
  std::stable_sort(order_ops.begin(), order_ops.end(), [&](OperatorId a, OperatorId b) {
    const GroundOperator& x = task.operators[a];
    const GroundOperator& y = task.operators[b];
    return std::tie(x.action, x.args) < std::tie(y.action, y.args);
  });
  std::vector<GroundOperator> sorted;
  sorted.reserve(order_ops.size());
  for (OperatorId o : order_ops) sorted.push_back(std::move(task.operators[o]));
  task.operators = std::move(sorted);
  for (auto& op : task.operators) {
    std::sort(op.effects.begin(), op.effects.end(),
              [](const GroundEffect& a, const GroundEffect& b) {
                return std::tie(a.fact, a.is_add, a.condition.pos, a.condition.neg) <
                       std::tie(b.fact, b.is_add, b.condition.pos, b.condition.neg);
              });
  }
  return new_id;
}

}  // namespace fleetplan::planner
