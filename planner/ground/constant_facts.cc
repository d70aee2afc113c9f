#include "planner/ground/constant_facts.h"

#include <algorithm>
#include <vector>

namespace fleetplan::planner {

namespace {

bool any_of_facts(const std::vector<FactId>& facts, const std::vector<char>& marked) {
  return std::any_of(facts.begin(), facts.end(), [&](FactId f) { return marked[f] != 0; });
}

void drop_marked(std::vector<FactId>& facts, const std::vector<char>& marked) {
  std::erase_if(facts, [&](FactId f) { return marked[f] != 0; });
}

// A condition that needs a constant fact false never holds (false); otherwise it loses the
// constant facts.
bool simplify(Condition& c, const std::vector<char>& constant) {
  if (any_of_facts(c.neg, constant)) return false;
  drop_marked(c.pos, constant);
  return true;
}

}  // namespace

ConstantFactStatistics remove_constant_facts(GroundTask& task) {
  ConstantFactStatistics stats;
  std::vector<char> constant(task.num_facts(), 0);
  for (FactId f : task.initial_state) constant[f] = !task.facts[f].is_derived;
  for (const auto& op : task.operators) {
    for (const auto& e : op.effects) {
      if (!e.is_add) constant[e.fact] = 0;
    }
  }
  for (FactId f : task.goal.neg) constant[f] = 0;
  stats.facts = static_cast<std::size_t>(std::count(constant.begin(), constant.end(), 1));
  if (stats.facts == 0) return stats;

  const std::size_t operators_before = task.operators.size();
  std::erase_if(task.operators, [&](GroundOperator& op) {
    if (!simplify(op.precondition, constant)) return true;
    const bool had_effects = !op.effects.empty();
    std::erase_if(op.effects, [&](GroundEffect& e) {
      if (!simplify(e.condition, constant)) return true;
      return e.is_add && constant[e.fact] != 0;
    });
    return had_effects && op.effects.empty();
  });
  stats.operators_removed = operators_before - task.operators.size();

  const std::size_t axioms_before = task.axioms.size();
  std::erase_if(task.axioms, [&](GroundAxiom& ax) { return !simplify(ax.body, constant); });
  stats.axioms_removed = axioms_before - task.axioms.size();

  drop_marked(task.goal.pos, constant);
  drop_marked(task.initial_state, constant);
  return stats;
}

}  // namespace fleetplan::planner
