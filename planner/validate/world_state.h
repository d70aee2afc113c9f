// A state of the lifted semantics: the set of true ground atoms (closed world), hashed.
//
// The validator keeps the state lifted on purpose - it must not share the grounder's tables, so
// that it stays an independent check of the planner.
#pragma once

#include <boost/container_hash/hash.hpp>
#include <cstddef>
#include <unordered_map>
#include <unordered_set>

#include "planner/lifted_task.h"

namespace fleetplan::planner {

struct GroundAtomHash {
  std::size_t operator()(const GroundAtom& a) const {
    std::size_t seed = static_cast<std::size_t>(a.predicate);
    boost::hash_range(seed, a.args.begin(), a.args.end());
    return seed;
  }
};

using AtomSet = std::unordered_set<GroundAtom, GroundAtomHash>;

// Static function values from :init, keyed like atoms (predicate = function index).
using FunctionTable = std::unordered_map<GroundAtom, double, GroundAtomHash>;

inline AtomSet initial_state(const LiftedTask& task) {
  return AtomSet(task.init.begin(), task.init.end());
}

inline FunctionTable function_table(const LiftedTask& task) {
  FunctionTable table;
  for (const auto& v : task.init_values) table[GroundAtom{v.function, v.args}] = v.value;
  return table;
}

}  // namespace fleetplan::planner
