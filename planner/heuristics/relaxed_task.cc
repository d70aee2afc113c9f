#include "planner/heuristics/relaxed_task.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <optional>
#include <unordered_map>

namespace fleetplan::planner {

namespace {
constexpr std::size_t kMaxNegatedConjuncts = 64;

// 64-bit keys for (effect, precondition set): a sum of per-proposition hashes, so that a subset's
// key is the sum over its members, whatever their order. A hit is verified before it counts.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
}  // namespace

void RelaxedTask::build_negated_axioms(const GroundTask& task) {
  negation_.assign(task.num_facts(), -1);
  std::vector<std::vector<const GroundAxiom*>> axioms_of(task.num_facts());
  for (const GroundAxiom& ax : task.axioms) axioms_of[ax.head].push_back(&ax);
  std::vector<FactId> queue;
  std::vector<char> requested(task.num_facts(), 0);
  const auto request = [&](FactId f) {
    if (task.facts[f].is_derived && !requested[f]) {
      requested[f] = 1;
      queue.push_back(f);
    }
  };
  for (const GroundOperator& op : task.operators) {
    for (FactId f : op.precondition.neg) request(f);
    for (const GroundEffect& e : op.effects) {
      for (FactId f : e.condition.neg) request(f);
    }
  }
  for (const GroundAxiom& ax : task.axioms) {
    for (FactId f : ax.body.neg) request(f);
  }
  for (FactId f : task.goal.neg) request(f);

  // DNF per requested d, with literals encoded as: fact f (>= 0) or "not d'" as -(d'+1).
  std::vector<std::vector<std::vector<int>>> dnf_of(task.num_facts());
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const FactId d = queue[qi];
    std::vector<std::vector<int>> dnf{{}};
    bool gave_up = false;
    for (const GroundAxiom* ax : axioms_of[d]) {
      bool trivially_true = false;
      std::vector<int> clause;
      for (FactId f : ax->body.pos) {
        if (!task.facts[f].is_derived) {
          trivially_true = true;  // not f is relaxed to true
          break;
        }
        clause.push_back(-(f + 1));
      }
      if (trivially_true) continue;
      for (FactId f : ax->body.neg) clause.push_back(f);
      if (clause.empty()) {  // d always holds: "not d" is unreachable
        dnf.clear();
        break;
      }
      std::vector<std::vector<int>> next;
      for (const auto& conj : dnf) {
        for (int lit : clause) {
          std::vector<int> c = conj;
          if (std::find(c.begin(), c.end(), lit) == c.end()) c.push_back(lit);
          std::sort(c.begin(), c.end());
          next.push_back(std::move(c));
        }
      }
      std::sort(next.begin(), next.end());
      next.erase(std::unique(next.begin(), next.end()), next.end());
      if (next.size() > kMaxNegatedConjuncts) {
        gave_up = true;
        break;
      }
      dnf = std::move(next);
    }
    if (gave_up) continue;  // relaxed to true: negation_[d] stays -1
    bool always = false;
    for (const auto& conj : dnf) always = always || conj.empty();
    if (always) continue;
    negation_[d] = num_props_++;
    negated_derived_.emplace_back(d, negation_[d]);
    for (const auto& conj : dnf) {
      for (int lit : conj) {
        if (lit < 0) request(-lit - 1);
      }
    }
    dnf_of[d] = std::move(dnf);
  }
  // Emit the negated axioms now that every "not d" proposition has its id. A literal "not d'"
  // whose d' was relaxed to true is dropped from the conjunct.
  for (const auto& [d, neg] : negated_derived_) {
    for (const auto& conj : dnf_of[d]) {
      std::vector<PropId> pre;
      for (int lit : conj) {
        if (lit >= 0) {
          pre.push_back(lit);
        } else if (negation_[-lit - 1] >= 0) {
          pre.push_back(negation_[-lit - 1]);
        }
      }
      negated_bodies_.push_back(std::move(pre));
      negated_heads_.push_back(neg);
    }
  }
}

std::vector<PropId> RelaxedTask::relaxed_condition(const Condition& c) const {
  std::vector<PropId> pre = c.pos;
  for (FactId f : c.neg) {
    if (negation_[f] >= 0) pre.push_back(negation_[f]);
  }
  return pre;
}

void RelaxedTask::state_props(const StateView& state, std::vector<PropId>& out) const {
  out.clear();
  // Word by word, lowest set bit first: ascending fact order, touching only the true facts.
  const auto words = state.words();
  for (std::size_t w = 0; w < words.size(); ++w) {
    for (StateWord bits = words[w]; bits != 0; bits &= bits - 1) {
      const FactId f = static_cast<FactId>(w) * kBitsPerWord + std::countr_zero(bits);
      if (f >= num_facts_) break;
      out.push_back(f);
    }
  }
  for (const auto& [d, neg] : negated_derived_) {
    if (!state.test(d)) out.push_back(neg);
  }
  // Variable order (as Fast Downward pushes a state's facts): the queue pops the last first.
  if (!sort_state_props_) return;
  std::sort(out.begin(), out.end(), [&](PropId a, PropId b) {
    return prop_rank_[a] != prop_rank_[b] ? prop_rank_[a] < prop_rank_[b] : a < b;
  });
}

std::vector<PropId> RelaxedTask::initial_props() const {
  const GroundTask& task = *task_;
  std::vector<StateWord> bits(std::max(1, words_for_facts(num_facts_)), 0);
  for (FactId f : task.initial_state) set_bit(bits, f);
  // Derived facts, layer by layer to a fixpoint (once per task: no need to be clever).
  for (int layer = 0; layer < task.num_axiom_layers; ++layer) {
    for (bool changed = true; changed;) {
      changed = false;
      for (const GroundAxiom& ax : task.axioms) {
        if (ax.layer != layer || StateView(bits).test(ax.head)) continue;
        if (StateView(bits).satisfies(ax.body)) {
          set_bit(bits, ax.head);
          changed = true;
        }
      }
    }
  }
  std::vector<PropId> props;
  state_props(StateView(bits), props);
  return props;
}

RelaxedTask::RelaxedTask(const GroundTask& task, CostType cost_type, RelaxedOrder relaxed_order)
    : task_(&task), num_facts_(task.num_facts()), num_props_(task.num_facts()) {
  build_negated_axioms(task);
  // Negative conditions on basic facts: as Fast Downward's translator (a binary variable whose
  // other value is "not f"), "not f" is a proposition of its own, true where f is false and added
  // by every operator that deletes f. Dropping them instead makes, e.g., tidybot's unpark
  // invisible to the relaxation (base moves need "not parked"). Kept with the derived ones:
  // state_props() treats both alike.
  const auto note_negative = [&](const Condition& c) {
    for (FactId f : c.neg) {
      if (task.facts[f].is_derived || negation_[f] >= 0) continue;
      negation_[f] = num_props_++;
      negated_derived_.emplace_back(f, negation_[f]);
    }
  };
  for (const GroundOperator& op : task.operators) {
    note_negative(op.precondition);
    for (const GroundEffect& e : op.effects) note_negative(e.condition);
  }
  for (const GroundAxiom& ax : task.axioms) note_negative(ax.body);
  note_negative(task.goal);
  // Fast Downward's orders, for its tie-breaking among equally cheap supporters: operators by
  // name (its relaxed operators are in operator order), each one's effects and a state's
  // propositions by variable (planner/ground/variable_order.h).
  std::vector<OperatorId> by_name(task.num_operators());
  prop_rank_.assign(num_props_, 0);
  if (relaxed_order.fast_downward) {
    const TieBreakingOrder computed =
        relaxed_order.precomputed != nullptr ? TieBreakingOrder{} : fast_downward_order(task);
    const TieBreakingOrder& order =
        relaxed_order.precomputed != nullptr ? *relaxed_order.precomputed : computed;
    for (OperatorId o = 0; o < task.num_operators(); ++o) by_name[order.name_rank[o]] = o;
    for (FactId f = 0; f < num_facts_; ++f) prop_rank_[f] = order.fact_rank[f];
    for (const auto& [f, neg] : negated_derived_) prop_rank_[neg] = order.fact_rank[f];
  } else {
    for (OperatorId o = 0; o < task.num_operators(); ++o) by_name[o] = o;
    for (int p = 0; p < num_props_; ++p) prop_rank_[p] = p;
  }
  sort_state_props_ = relaxed_order.fast_downward;
  const auto by_rank = [&](PropId a, PropId b) {
    const int ra = a < static_cast<int>(prop_rank_.size()) ? prop_rank_[a] : num_facts_ + a;
    const int rb = b < static_cast<int>(prop_rank_.size()) ? prop_rank_[b] : num_facts_ + b;
    return ra != rb ? ra < rb : a < b;
  };
  for (OperatorId o : by_name) {
    const GroundOperator& op = task.operators[o];
    const int cost = adjusted_cost(task, op, cost_type);
    std::vector<PropId> adds;
    bool has_conditional = false;
    std::vector<std::vector<PropId>> conditions(op.effects.size());
    std::vector<PropId> targets(op.effects.size(), -1);
    for (std::size_t k = 0; k < op.effects.size(); ++k) {
      const GroundEffect& e = op.effects[k];
      if (e.is_add) {
        targets[k] = e.fact;
      } else if (!task.facts[e.fact].is_derived && negation_[e.fact] >= 0) {
        // A delete adds "not f", unless an unconditional add of f wins over it.
        const bool re_added =
            std::any_of(op.effects.begin(), op.effects.end(), [&](const GroundEffect& a) {
              return a.is_add && a.fact == e.fact && a.condition.empty();
            });
        if (!re_added) targets[k] = negation_[e.fact];
      }
      if (targets[k] < 0) continue;
      conditions[k] = relaxed_condition(e.condition);
      if (conditions[k].empty()) {
        adds.push_back(targets[k]);  // a condition of negative basic literals only is relaxed away
      } else {
        has_conditional = true;
      }
    }
    PropId fired = -1;
    if (has_conditional) {
      fired = num_props_++;
      adds.push_back(fired);
    }
    std::sort(adds.begin(), adds.end());
    adds.erase(std::unique(adds.begin(), adds.end()), adds.end());
    std::sort(adds.begin(), adds.end(), by_rank);
    add_op(relaxed_condition(op.precondition), std::move(adds), cost, o, false);
    if (!has_conditional) continue;
    for (std::size_t k = 0; k < op.effects.size(); ++k) {
      if (targets[k] < 0 || conditions[k].empty()) continue;
      std::vector<PropId> pre = std::move(conditions[k]);
      pre.push_back(fired);
      add_op(std::move(pre), {targets[k]}, 0, o, true);
    }
  }
  for (const GroundAxiom& ax : task.axioms) {
    add_op(relaxed_condition(ax.body), {ax.head}, 0, -1, false);
  }
  for (std::size_t i = 0; i < negated_bodies_.size(); ++i) {
    add_op(negated_bodies_[i], {negated_heads_[i]}, 0, -1, false);
  }
  goal_ = relaxed_condition(task.goal);
  std::sort(goal_.begin(), goal_.end());

  // Index consumers and achievers (counting sort into flat arrays).
  consumer_offsets_.assign(num_props_ + 1, 0);
  for (PropId p : pre_props_) ++consumer_offsets_[p + 1];
  for (int p = 0; p < num_props_; ++p) consumer_offsets_[p + 1] += consumer_offsets_[p];
  consumers_.resize(pre_props_.size());
  std::vector<int> fill(consumer_offsets_.begin(), consumer_offsets_.end() - 1);
  achievers_.assign(num_props_, {});
  for (int i = 0; i < static_cast<int>(ops_.size()); ++i) {
    const RelaxedOperator& op = ops_[i];
    for (int k = op.pre_begin; k < op.pre_end; ++k) consumers_[fill[pre_props_[k]]++] = i;
    for (int k = op.eff_begin; k < op.eff_end; ++k) achievers_[eff_props_[k]].push_back(i);
    if (op.pre_begin == op.pre_end) unconditioned_.push_back(i);
  }
}

void RelaxedTask::add_op(std::vector<PropId> pre, std::vector<PropId> eff, int cost, OperatorId op,
                         bool conditional) {
  std::sort(pre.begin(), pre.end());
  pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
  RelaxedOperator r;
  r.pre_begin = static_cast<int>(pre_props_.size());
  pre_props_.insert(pre_props_.end(), pre.begin(), pre.end());
  r.pre_end = static_cast<int>(pre_props_.size());
  r.eff_begin = static_cast<int>(eff_props_.size());
  eff_props_.insert(eff_props_.end(), eff.begin(), eff.end());
  r.eff_end = static_cast<int>(eff_props_.size());
  r.cost = cost;
  r.op = op;
  r.is_conditional = conditional;
  ops_.push_back(r);
}

std::vector<char> dominated_effects(const RelaxedTask& relaxed) {
  constexpr int kMaxPreconditionsToTest = 5;
  const auto& ops = relaxed.ops();
  std::size_t num_effects = 0;
  for (const RelaxedOperator& op : ops) {
    num_effects = std::max(num_effects, static_cast<std::size_t>(op.eff_end));
  }
  const auto several_achievers = [&](PropId e) { return relaxed.achievers(e).size() > 1; };
  std::vector<char> dominated(num_effects, 0);
  const auto effect_key = [](PropId e) { return mix(2 * static_cast<std::uint64_t>(e)); };
  const auto prop_key = [](PropId p) { return mix(2 * static_cast<std::uint64_t>(p) + 1); };
  // Only effects with several achievers can be dominated. Per key the least (cost, effect entry);
  // `op_of` maps an effect entry back to its operator, to verify a hit.
  std::unordered_map<std::uint64_t, std::pair<int, int>> best;
  std::vector<int> op_of(num_effects, -1);
  for (int i = 0; i < static_cast<int>(ops.size()); ++i) {
    const RelaxedOperator& op = ops[i];
    std::uint64_t pre_key = 0;
    for (const PropId* q = relaxed.pre_begin(op); q != relaxed.pre_end(op); ++q) {
      pre_key += prop_key(*q);
    }
    for (int k = op.eff_begin; k < op.eff_end; ++k) {
      const PropId e = relaxed.eff_begin(op)[k - op.eff_begin];
      if (!several_achievers(e)) continue;
      op_of[k] = i;
      const std::pair<int, int> value{op.cost, k};
      auto [it, inserted] = best.try_emplace(effect_key(e) + pre_key, value);
      if (!inserted && value < it->second) it->second = value;
    }
  }
  // Is effect entry `entry` an achiever of `e` whose precondition is that of `op` (restricted to
  // the positions in `mask`, when given)?
  const auto same = [&](int entry, PropId e, const RelaxedOperator& op,
                        std::optional<unsigned> mask) {
    const RelaxedOperator& other = ops[op_of[entry]];
    if (relaxed.eff_begin(other)[entry - other.eff_begin] != e) return false;
    const PropId* q = relaxed.pre_begin(other);
    const PropId* pre = relaxed.pre_begin(op);
    for (int i = 0; i < op.num_pre(); ++i) {
      if (mask && !(*mask & (1u << i))) continue;
      if (q == relaxed.pre_end(other) || *q != pre[i]) return false;
      ++q;
    }
    return q == relaxed.pre_end(other);
  };
  std::uint64_t subset_keys[1u << kMaxPreconditionsToTest];
  for (const RelaxedOperator& op : ops) {
    const int n = op.num_pre();
    const PropId* pre = relaxed.pre_begin(op);
    const unsigned all = n <= kMaxPreconditionsToTest ? (1u << n) - 1 : 0;
    if (n <= kMaxPreconditionsToTest) {
      subset_keys[0] = 0;
      for (unsigned mask = 1; mask <= all; ++mask) {
        const int low = std::countr_zero(mask);
        subset_keys[mask] = subset_keys[mask & (mask - 1)] + prop_key(pre[low]);
      }
    }
    std::uint64_t pre_key = 0;
    for (int i = 0; i < n; ++i) pre_key += prop_key(pre[i]);
    for (int k = op.eff_begin; k < op.eff_end; ++k) {
      const PropId e = relaxed.eff_begin(op)[k - op.eff_begin];
      if (!several_achievers(e)) continue;
      // The same precondition: the least (cost, entry) wins.
      const auto own = best.find(effect_key(e) + pre_key);
      if (own->second.second != k && same(own->second.second, e, op, std::nullopt)) {
        dominated[k] = 1;
        continue;
      }
      if (n > kMaxPreconditionsToTest) continue;
      for (unsigned mask = 0; mask < all; ++mask) {
        const auto it = best.find(effect_key(e) + subset_keys[mask]);
        if (it != best.end() && it->second.first <= op.cost &&
            same(it->second.second, e, op, mask)) {
          dominated[k] = 1;
          break;
        }
      }
    }
  }
  return dominated;
}

}  // namespace fleetplan::planner
