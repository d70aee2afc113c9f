// A read-only view of one packed state: bit i is fact i of the GroundTask.
//
// Search stores states as packed 64-bit words (planner/search/state_registry.h); heuristics read
// them through this view so that they do not depend on how search stores or numbers states.
// Derived facts are part of the state: search recomputes them after every transition.
#pragma once

#include <cstdint>
#include <span>

#include "planner/ground_task.h"

namespace fleetplan::planner {

using StateWord = std::uint64_t;
inline constexpr int kBitsPerWord = 64;

inline int words_for_facts(int num_facts) {
  return (num_facts + kBitsPerWord - 1) / kBitsPerWord;
}

class StateView {
 public:
  StateView() = default;
  explicit StateView(std::span<const StateWord> words) : words_(words) {}

  bool test(FactId fact) const {
    return (words_[fact / kBitsPerWord] >> (fact % kBitsPerWord)) & 1U;
  }
  bool satisfies(const Condition& condition) const {
    for (FactId f : condition.pos) {
      if (!test(f)) return false;
    }
    for (FactId f : condition.neg) {
      if (test(f)) return false;
    }
    return true;
  }
  std::span<const StateWord> words() const { return words_; }

 private:
  std::span<const StateWord> words_;
};

inline void set_bit(std::span<StateWord> words, FactId fact) {
  words[fact / kBitsPerWord] |= StateWord{1} << (fact % kBitsPerWord);
}
inline void clear_bit(std::span<StateWord> words, FactId fact) {
  words[fact / kBitsPerWord] &= ~(StateWord{1} << (fact % kBitsPerWord));
}

}  // namespace fleetplan::planner
