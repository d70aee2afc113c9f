#include "planner/search/state_model.h"

#include <algorithm>

namespace fleetplan::planner {

StateModel::StateModel(const GroundTask& task)
    : task_(task),
      words_(std::max(1, words_for_facts(task.num_facts()))),
      successors_(task),
      axioms_(task) {}

std::vector<StateWord> StateModel::initial_state() {
  std::vector<StateWord> bits(words_, 0);
  for (FactId f : task_.initial_state) set_bit(bits, f);
  axioms_.evaluate(bits);
  return bits;
}

void StateModel::apply(const StateView& state, OperatorId op, std::span<StateWord> out) {
  const auto words = state.words();
  std::copy(words.begin(), words.end(), out.begin());
  adds_.clear();
  deletes_.clear();
  for (const GroundEffect& e : task_.operators[op].effects) {
    if (!e.condition.empty() && !state.satisfies(e.condition)) continue;
    (e.is_add ? adds_ : deletes_).push_back(e.fact);
  }
  for (FactId f : deletes_) clear_bit(out, f);
  for (FactId f : adds_) set_bit(out, f);
  axioms_.evaluate(out);
}

}  // namespace fleetplan::planner
