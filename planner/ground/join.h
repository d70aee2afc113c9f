// Conjunctive queries over an AtomModel: the join at the heart of relaxed exploration and of
// operator instantiation.
//
// A query is a conjunction of atoms that must be in the model, filters ((in)equalities, atoms
// that must be absent) and a type domain per variable slot. compile_join() orders it greedily,
// as Fast Downward's greedy_join does: start from what is bound (a trigger atom, given slots),
// then always join the atom with the most bound arguments next, looking it up in a hash index
// keyed by exactly those arguments. Slots no atom binds are enumerated over their type last.
// No step ever enumerates a cross product of parameters that an atom could have bound.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "planner/ground/atom_model.h"
#include "planner/lifted_task.h"

namespace fleetplan::planner {

// The objects of a union of types, as a list and as a membership table.
struct Domain {
  std::vector<int> objects;
  std::vector<char> member;
  bool everything = false;  // every object fits: no check needed
};

class TypeDomains {
 public:
  explicit TypeDomains(const LiftedTask& task) : task_(task) {}
  const Domain* get(const std::vector<int>& union_of_types);

 private:
  const LiftedTask& task_;
  std::map<std::vector<int>, std::unique_ptr<Domain>> cache_;
};

struct JoinAtom {
  int predicate = 0;  // model predicate
  std::vector<Term> args;
};

struct JoinFilter {
  enum class Kind : std::uint8_t { kEquals, kNotEquals, kAbsent };
  Kind kind = Kind::kEquals;
  int predicate = -1;  // kAbsent
  std::vector<Term> args;
};

struct JoinQuery {
  std::vector<JoinAtom> atoms;
  std::vector<JoinFilter> filters;
  std::vector<const Domain*> domains;  // per slot; nullptr for a slot the query does not use
};

struct JoinStep {
  enum class Kind : std::uint8_t { kUnify, kMatch, kEnumerate, kCheckType, kCheckFilter };
  Kind kind = Kind::kMatch;
  int item = 0;    // atom (kUnify, kMatch), slot (kEnumerate, kCheckType), filter (kCheckFilter)
  int index = -1;  // kMatch: model index over the key positions
  std::vector<int> key_positions;           // kMatch; kUnify: positions holding objects
  std::vector<Term> key;                    // the bound term at each key position
  std::vector<std::pair<int, int>> binds;   // (position, slot): first occurrence
  std::vector<std::pair<int, int>> checks;  // (position, slot): repeated in the atom
};

struct JoinPlan {
  std::vector<JoinStep> steps;
};

// `trigger`: the atom given by the caller (kUnify), or -1. `bound`: slots set beforehand.
JoinPlan compile_join(const JoinQuery& query, AtomModel& model, int trigger,
                      const std::vector<int>& bound);

// Calls emit(binding) for every binding of the query's slots that satisfies it (possibly more
// than once for the same binding). `binding` has one entry per slot, with the bound slots set.
template <typename Emit>
class JoinRunner {
 public:
  JoinRunner(const JoinQuery& query, const JoinPlan& plan, const AtomModel& model,
             std::vector<int>& binding, Emit& emit)
      : query_(query), plan_(plan), model_(model), binding_(binding), emit_(emit) {}

  void run(const int* trigger_args = nullptr) {
    trigger_args_ = trigger_args;
    step(0);
  }

 private:
  int value(const Term& t) const { return t.is_variable() ? binding_[t.index] : t.index; }

  bool bind_and_check(const JoinStep& s, const int* a) {
    for (const auto& [pos, slot] : s.binds) binding_[slot] = a[pos];
    for (const auto& [pos, slot] : s.checks) {
      if (binding_[slot] != a[pos]) return false;
    }
    return true;
  }

  bool filter_holds(const JoinFilter& f) {
    switch (f.kind) {
      case JoinFilter::Kind::kEquals:
        return value(f.args[0]) == value(f.args[1]);
      case JoinFilter::Kind::kNotEquals:
        return value(f.args[0]) != value(f.args[1]);
      case JoinFilter::Kind::kAbsent:
        scratch_.clear();
        for (const auto& t : f.args) scratch_.push_back(value(t));
        return model_.find(f.predicate, scratch_.data()) < 0;
    }
    return false;
  }

  void step(std::size_t i) {
    if (i == plan_.steps.size()) {
      emit_(binding_);
      return;
    }
    const JoinStep& s = plan_.steps[i];
    switch (s.kind) {
      case JoinStep::Kind::kUnify: {
        const int* a = trigger_args_;
        for (std::size_t k = 0; k < s.key_positions.size(); ++k) {
          if (a[s.key_positions[k]] != value(s.key[k])) return;
        }
        if (bind_and_check(s, a)) step(i + 1);
        return;
      }
      case JoinStep::Kind::kMatch: {
        const std::size_t n = s.key_positions.size();
        int key[16];
        std::vector<int> big_key;
        int* k = key;
        if (n > 16) {
          big_key.resize(n);
          k = big_key.data();
        }
        for (std::size_t j = 0; j < n; ++j) k[j] = value(s.key[j]);
        const std::vector<AtomId>* candidates =
            n == 0 ? &model_.published(query_.atoms[s.item].predicate) : model_.lookup(s.index, k);
        if (!candidates) return;
        // Publishing happens between joins, never inside one, so `candidates` stays valid; the
        // atom's arguments are re-read after each recursion because emit() may insert atoms.
        for (std::size_t c = 0; c < candidates->size(); ++c) {
          const int* a = model_.args((*candidates)[c]);
          bool same = true;
          for (std::size_t j = 0; j < n && same; ++j) same = a[s.key_positions[j]] == k[j];
          if (same && bind_and_check(s, a)) step(i + 1);
        }
        return;
      }
      case JoinStep::Kind::kEnumerate:
        for (int o : query_.domains[s.item]->objects) {
          binding_[s.item] = o;
          step(i + 1);
        }
        return;
      case JoinStep::Kind::kCheckType:
        if (query_.domains[s.item]->member[binding_[s.item]]) step(i + 1);
        return;
      case JoinStep::Kind::kCheckFilter:
        if (filter_holds(query_.filters[s.item])) step(i + 1);
        return;
    }
  }

  const JoinQuery& query_;
  const JoinPlan& plan_;
  const AtomModel& model_;
  std::vector<int>& binding_;
  Emit& emit_;
  const int* trigger_args_ = nullptr;
  std::vector<int> scratch_;
};

template <typename Emit>
void run_join(const JoinQuery& query, const JoinPlan& plan, const AtomModel& model,
              std::vector<int>& binding, Emit&& emit, const int* trigger_args = nullptr) {
  JoinRunner<std::remove_reference_t<Emit>> runner(query, plan, model, binding, emit);
  runner.run(trigger_args);
}

}  // namespace fleetplan::planner
