#include "planner/ground/mutex_groups.h"

#include <algorithm>
#include <map>
#include <queue>
#include <utility>

namespace fleetplan::planner {

std::vector<std::vector<FactId>> instantiate_mutex_groups(const std::vector<Invariant>& invariants,
                                                          const GroundTask& task) {
  std::vector<char> initially_true(task.facts.size(), 0);
  for (FactId f : task.initial_state) initially_true[f] = 1;

  // Facts by lifted predicate, so that each invariant only looks at the facts it covers.
  std::map<int, std::vector<FactId>> facts_of;
  for (FactId f = 0; f < task.num_facts(); ++f) {
    const Fact& fact = task.facts[f];
    if (fact.predicate >= 0 && !fact.is_derived) facts_of[fact.predicate].push_back(f);
  }

  std::vector<std::vector<FactId>> groups;
  for (const auto& inv : invariants) {
    std::map<std::vector<int>, std::vector<FactId>> by_instance;
    for (const auto& part : inv.parts) {
      const auto it = facts_of.find(part.predicate);
      if (it == facts_of.end()) continue;
      for (FactId f : it->second) {
        std::vector<int> key;
        key.reserve(part.order.size());
        for (int position : part.order) key.push_back(task.facts[f].args[position]);
        by_instance[std::move(key)].push_back(f);
      }
    }
    for (auto& [key, facts] : by_instance) {
      if (facts.size() < 2) continue;
      const auto true_now = std::count_if(facts.begin(), facts.end(),
                                          [&](FactId f) { return initially_true[f] != 0; });
      if (true_now != 1) continue;
      std::sort(facts.begin(), facts.end());
      groups.push_back(std::move(facts));
    }
  }
  std::sort(groups.begin(), groups.end());
  groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
  return groups;
}

std::vector<std::vector<FactId>> choose_variables(const std::vector<std::vector<FactId>>& groups,
                                                  int num_facts) {
  std::vector<char> covered(num_facts, 0);
  auto uncovered = [&](std::size_t g) {
    return static_cast<std::size_t>(
        std::count_if(groups[g].begin(), groups[g].end(), [&](FactId f) { return !covered[f]; }));
  };
  // Lazy greedy: a group's count only falls, so a popped group whose count is still current
  // is the best one. Ties go to the lower index, for a deterministic result.
  std::priority_queue<std::pair<std::size_t, int>> queue;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    queue.emplace(groups[g].size(), -static_cast<int>(g));
  }
  std::vector<std::vector<FactId>> variables;
  while (!queue.empty()) {
    const auto [size, negated_index] = queue.top();
    queue.pop();
    if (size < 2) break;
    const auto g = static_cast<std::size_t>(-negated_index);
    const std::size_t now = uncovered(g);
    if (now != size) {
      queue.emplace(now, negated_index);
      continue;
    }
    std::vector<FactId> variable;
    for (FactId f : groups[g]) {
      if (!covered[f]) variable.push_back(f);
      covered[f] = 1;
    }
    variables.push_back(std::move(variable));
  }
  return variables;
}

MutexPruningStatistics remove_mutex_operators(GroundTask& task,
                                              const std::vector<std::vector<FactId>>& groups) {
  MutexPruningStatistics stats;
  std::vector<std::vector<int>> groups_of(task.facts.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (FactId f : groups[g]) groups_of[f].push_back(static_cast<int>(g));
  }
  std::vector<int> seen;
  const auto before = task.operators.size();
  std::erase_if(task.operators, [&](const GroundOperator& op) {
    seen.clear();
    for (FactId f : op.precondition.pos)
      seen.insert(seen.end(), groups_of[f].begin(), groups_of[f].end());
    std::sort(seen.begin(), seen.end());
    // A fact is in a group once, and precondition facts are unique: a repeated group means
    // two different facts of it.
    return std::adjacent_find(seen.begin(), seen.end()) != seen.end();
  });
  stats.operators_removed = before - task.operators.size();
  return stats;
}

}  // namespace fleetplan::planner
