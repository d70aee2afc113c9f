// The atoms found so far by relaxed exploration, with the hash indexes that joins look up.
//
// Atoms are stored flat (one int vector for every argument list) and identified by a dense
// AtomId. An atom is first inserted (known, maybe still waiting in the exploration queue) and
// later published: only published atoms are visible to index lookups, which is what makes the
// semi-naive evaluation of relaxed_exploration.cc find each rule instance when its last body
// atom is published.
#pragma once

#include <cstdint>
#include <map>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace fleetplan::planner {

using AtomId = std::int32_t;

class AtomModel {
 public:
  explicit AtomModel(std::vector<int> arities);

  int num_predicates() const { return static_cast<int>(arities_.size()); }
  int arity(int predicate) const { return arities_[predicate]; }
  std::size_t size() const { return predicate_of_.size(); }

  // Adds the atom if it is new; returns its id and whether it was new. `args` must not point
  // into the model itself.
  std::pair<AtomId, bool> insert(int predicate, const int* args);
  // -1 when the atom is not known.
  AtomId find(int predicate, const int* args) const;

  int predicate(AtomId id) const { return predicate_of_[id]; }
  // Valid until the next insert.
  const int* args(AtomId id) const { return args_.data() + offset_[id]; }

  // Makes the atom visible to lookups (idempotent).
  void publish(AtomId id);
  bool is_published(AtomId id) const { return published_flag_[id] != 0; }
  const std::vector<AtomId>& published(int predicate) const { return published_[predicate]; }

  // An index over the published atoms of `predicate` keyed by the arguments at `positions`
  // (ascending); the same request returns the same index. Building one late indexes every atom
  // already published.
  int index(int predicate, const std::vector<int>& positions);
  // Published atoms whose key may equal `key` (one value per position, in order). The bucket is
  // chosen by hash, so callers compare the key themselves; nullptr when there is none.
  const std::vector<AtomId>* lookup(int index, const int* key) const;

 private:
  struct Index {
    int predicate = 0;
    std::vector<int> positions;
    std::unordered_map<std::size_t, std::vector<AtomId>> buckets;
  };
  // An atom that need not be stored: what find() looks up. The set of known atoms hashes and
  // compares stored ids and probes alike (heterogeneous lookup).
  struct Probe {
    int predicate;
    const int* args;
  };
  struct HashById {
    using is_transparent = void;
    const AtomModel* model;
    std::size_t operator()(AtomId id) const;
    std::size_t operator()(const Probe& p) const;
  };
  struct EqualById {
    using is_transparent = void;
    const AtomModel* model;
    Probe probe(AtomId id) const { return {model->predicate_of_[id], model->args(id)}; }
    bool same(const Probe& a, const Probe& b) const;
    bool operator()(AtomId a, AtomId b) const { return same(probe(a), probe(b)); }
    bool operator()(const Probe& a, AtomId b) const { return same(a, probe(b)); }
    bool operator()(AtomId a, const Probe& b) const { return same(probe(a), b); }
  };

  std::size_t hash_atom(int predicate, const int* args) const;
  void add_to_index(Index& index, AtomId id);

  std::vector<int> arities_;
  std::vector<int> predicate_of_;
  std::vector<std::uint32_t> offset_;
  std::vector<int> args_;
  std::vector<char> published_flag_;
  std::vector<std::vector<AtomId>> published_;
  std::unordered_set<AtomId, HashById, EqualById> known_;
  std::vector<Index> indexes_;
  std::vector<std::vector<int>> indexes_of_predicate_;
  std::map<std::pair<int, std::vector<int>>, int> index_ids_;
  std::vector<int> key_scratch_;
};

// Hash of a key (the values at an index's positions), shared by AtomModel and its callers.
std::size_t hash_key(const int* values, std::size_t n);

}  // namespace fleetplan::planner
