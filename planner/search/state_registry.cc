#include "planner/search/state_registry.h"

#include <algorithm>

namespace fleetplan::planner {

StateRegistry::StateRegistry(int num_facts)
    : words_(std::max(1, words_for_facts(num_facts))), table_(1024, 0) {}

std::uint32_t StateRegistry::hash(const StateWord* bits) const {
  // splitmix64-style mixing of each word, combined; cheap and good enough for open addressing.
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int w = 0; w < words_; ++w) {
    std::uint64_t x = bits[w] + 0x9e3779b97f4a7c15ULL * (w + 1);
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    h ^= x ^ (x >> 31);
    h *= 0x100000001b3ULL;
  }
  h ^= h >> 32;
  h *= 0xd6e8feb86659fd93ULL;
  return static_cast<std::uint32_t>(h ^ (h >> 32));
}

bool StateRegistry::equal(StateId id, const StateWord* bits) const {
  const StateWord* stored = data_.data() + static_cast<std::size_t>(id) * words_;
  for (int w = 0; w < words_; ++w) {
    if (stored[w] != bits[w]) return false;
  }
  return true;
}

std::pair<StateId, bool> StateRegistry::insert(std::span<const StateWord> bits) {
  if (static_cast<std::size_t>(num_states_) * 2 >= table_.size()) grow();
  const std::size_t mask = table_.size() - 1;
  const std::uint32_t h = hash(bits.data());
  std::size_t slot = h & mask;
  while (table_[slot] != 0) {
    const Slot s = table_[slot];
    if (slot_hash(s) == h && equal(slot_id(s), bits.data())) return {slot_id(s), false};
    slot = (slot + 1) & mask;
  }
  const StateId id = num_states_++;
  table_[slot] = make_slot(h, id);
  data_.insert(data_.end(), bits.begin(), bits.end());
  return {id, true};
}

void StateRegistry::grow() {
  std::vector<Slot> bigger(table_.size() * 2, 0);
  const std::size_t mask = bigger.size() - 1;
  for (Slot s : table_) {
    if (s == 0) continue;
    std::size_t slot = slot_hash(s) & mask;
    while (bigger[slot] != 0) slot = (slot + 1) & mask;
    bigger[slot] = s;
  }
  table_.swap(bigger);
}

}  // namespace fleetplan::planner
