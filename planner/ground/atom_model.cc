#include "planner/ground/atom_model.h"

#include <algorithm>
#include <boost/container_hash/hash.hpp>

namespace fleetplan::planner {

std::size_t hash_key(const int* values, std::size_t n) {
  std::size_t h = n;
  for (std::size_t i = 0; i < n; ++i) boost::hash_combine(h, values[i]);
  return h;
}

AtomModel::AtomModel(std::vector<int> arities)
    : arities_(std::move(arities)),
      published_(arities_.size()),
      known_(1024, HashById{this}, EqualById{this}),
      indexes_of_predicate_(arities_.size()) {}

std::size_t AtomModel::hash_atom(int predicate, const int* args) const {
  std::size_t h = hash_key(args, static_cast<std::size_t>(arities_[predicate]));
  boost::hash_combine(h, predicate);
  return h;
}

std::size_t AtomModel::HashById::operator()(AtomId id) const {
  return model->hash_atom(model->predicate_of_[id], model->args(id));
}

std::size_t AtomModel::HashById::operator()(const Probe& p) const {
  return model->hash_atom(p.predicate, p.args);
}

bool AtomModel::EqualById::same(const Probe& a, const Probe& b) const {
  return a.predicate == b.predicate &&
         std::equal(a.args, a.args + model->arities_[a.predicate], b.args);
}

std::pair<AtomId, bool> AtomModel::insert(int predicate, const int* args) {
  if (AtomId known = find(predicate, args); known >= 0) return {known, false};
  const auto id = static_cast<AtomId>(predicate_of_.size());
  predicate_of_.push_back(predicate);
  offset_.push_back(static_cast<std::uint32_t>(args_.size()));
  args_.insert(args_.end(), args, args + arities_[predicate]);
  known_.insert(id);
  published_flag_.push_back(0);
  return {id, true};
}

AtomId AtomModel::find(int predicate, const int* args) const {
  auto it = known_.find(Probe{predicate, args});
  return it == known_.end() ? -1 : *it;
}

void AtomModel::publish(AtomId id) {
  if (published_flag_[id]) return;
  published_flag_[id] = 1;
  const int p = predicate_of_[id];
  published_[p].push_back(id);
  for (int i : indexes_of_predicate_[p]) add_to_index(indexes_[i], id);
}

void AtomModel::add_to_index(Index& index, AtomId id) {
  const int* a = args(id);
  const std::size_t n = index.positions.size();
  key_scratch_.resize(n);
  for (std::size_t i = 0; i < n; ++i) key_scratch_[i] = a[index.positions[i]];
  index.buckets[hash_key(key_scratch_.data(), n)].push_back(id);
}

int AtomModel::index(int predicate, const std::vector<int>& positions) {
  auto key = std::make_pair(predicate, positions);
  auto it = index_ids_.find(key);
  if (it != index_ids_.end()) return it->second;
  const int id = static_cast<int>(indexes_.size());
  indexes_.push_back(Index{predicate, positions, {}});
  indexes_of_predicate_[predicate].push_back(id);
  index_ids_.emplace(std::move(key), id);
  for (AtomId a : published_[predicate]) add_to_index(indexes_[id], a);
  return id;
}

const std::vector<AtomId>* AtomModel::lookup(int index, const int* key) const {
  const Index& ix = indexes_[index];
  auto it = ix.buckets.find(hash_key(key, ix.positions.size()));
  return it == ix.buckets.end() ? nullptr : &it->second;
}

}  // namespace fleetplan::planner
