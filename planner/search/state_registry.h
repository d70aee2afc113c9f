// The state registry: every state search has seen, stored once, packed, numbered densely.
//
// A state is ceil(num_facts / 64) words (planner/heuristics/state_view.h), derived facts
// included. States live back to back in one flat array; an open-addressing hash table finds a
// state's id from its bits. Ids are what search nodes, parent pointers and path-dependent
// heuristics key on. A table slot holds the id and 32 bits of the state's hash: a probe reads the
// stored state only when the hashes agree, and growing the table never rereads the states (each
// lookup would otherwise cost a cache miss per probed slot on a large registry).
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "planner/heuristics/state_view.h"

namespace fleetplan::planner {

using StateId = std::int32_t;
inline constexpr StateId kNoState = -1;

class StateRegistry {
 public:
  explicit StateRegistry(int num_facts);

  // The id of `bits` (which must have words_per_state() words); .second is true if it is new.
  std::pair<StateId, bool> insert(std::span<const StateWord> bits);

  StateView get(StateId id) const {
    return StateView({data_.data() + static_cast<std::size_t>(id) * words_, std::size_t(words_)});
  }
  int words_per_state() const { return words_; }
  int size() const { return num_states_; }
  std::size_t memory_bytes() const {
    return data_.capacity() * sizeof(StateWord) + table_.capacity() * sizeof(Slot);
  }

 private:
  std::uint32_t hash(const StateWord* bits) const;
  bool equal(StateId id, const StateWord* bits) const;
  void grow();

  // (hash << 32) | (id + 1); 0 marks an empty slot.
  using Slot = std::uint64_t;
  static Slot make_slot(std::uint32_t h, StateId id) {
    return (Slot{h} << 32) | static_cast<std::uint32_t>(id + 1);
  }
  static StateId slot_id(Slot s) { return static_cast<StateId>(s & 0xffffffffU) - 1; }
  static std::uint32_t slot_hash(Slot s) { return static_cast<std::uint32_t>(s >> 32); }

  int words_;
  int num_states_ = 0;
  std::vector<StateWord> data_;
  std::vector<Slot> table_;  // size is a power of two
};

}  // namespace fleetplan::planner
