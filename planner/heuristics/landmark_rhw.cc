#include "planner/heuristics/landmark_rhw.h"

#include <algorithm>
#include <deque>
#include <iterator>
#include <map>
#include <memory>
#include <utility>

#include "planner/heuristics/landmark_literal_task.h"
#include "planner/heuristics/landmark_lookahead.h"

namespace fleetplan::planner {
namespace {

enum class Order { kNatural = 0, kGreedyNecessary = 1 };

struct Node {
  std::vector<int> facts;  // sorted propositions of the LiteralTask
  bool disjunctive = false;
  bool removed = false;
  bool is_goal = false;
  bool in_init = false;
  std::vector<OperatorId> first_achievers;
  std::vector<int> forward;  // facts unreachable before this landmark (see expand)
};

class RhwFactory {
 public:
  RhwFactory(const GroundTask& task, const LiteralTask& relaxed, const RhwOptions& options)
      : task_(task), relaxed_(relaxed), init_(relaxed.initial()), options_(options) {}

  std::vector<Landmark> run(CostType cost_type, RhwStatistics& stats);

 private:
  int add_node(std::vector<int> facts, bool disjunctive);
  void add_edge(int from, int to, Order order);
  void simple_landmark(int p, int child, Order order);
  void disjunctive_landmark(const std::vector<int>& facts, int child);
  void expand(int n);
  void lookahead(int n);
  void explore_without(const std::vector<int>& facts);
  bool reached_before(int r) const;
  std::vector<int> greedy_preconditions(int r) const;
  void find_disjunctions(int n, const std::vector<std::vector<int>>& pres);
  bool is_simple(int p) const {
    return node_of_fact_[p] >= 0 && !nodes_[node_of_fact_[p]].disjunctive;
  }

  const GroundTask& task_;
  const LiteralTask& relaxed_;
  const std::vector<int>& init_;
  const RhwOptions& options_;
  RhwStatistics* stats_ = nullptr;
  std::vector<Node> nodes_;
  std::vector<int> node_of_fact_;
  std::map<std::pair<int, int>, Order> edges_;
  std::deque<int> queue_;
  std::vector<char> in_init_, reached_, excluded_prop_, excluded_op_;
  std::vector<int> unsatisfied_;
  std::vector<int> stack_;
  long long work_ = 0;
  std::unique_ptr<GroupTransitionGraphs> groups_;
};

std::vector<Landmark> RhwFactory::run(CostType cost_type, RhwStatistics& stats) {
  stats_ = &stats;
  const int num_props = relaxed_.num_props();
  node_of_fact_.assign(num_props, -1);
  in_init_.assign(num_props, 0);
  for (int p : init_) in_init_[p] = 1;
  reached_.assign(num_props, 0);
  excluded_prop_.assign(num_props, 0);
  excluded_op_.assign(relaxed_.ops().size(), 0);
  unsatisfied_.assign(relaxed_.ops().size(), 0);
  if (options_.lookahead) groups_ = std::make_unique<GroupTransitionGraphs>(task_, in_init_);
  for (int g : task_.goal.pos) {
    if (task_.facts[g].is_derived) continue;  // reached through axioms: nothing to back-chain
    nodes_[add_node({g}, false)].is_goal = true;
  }
  for (int g : task_.goal.neg) {
    if (!task_.facts[g].is_derived) nodes_[add_node({relaxed_.negation(g)}, false)].is_goal = true;
  }
  while (!queue_.empty()) {
    const int n = queue_.front();
    queue_.pop_front();
    if (!nodes_[n].removed && !nodes_[n].in_init) expand(n);
  }
  // Forward orderings (as Fast Downward's RHW factory): a landmark is naturally ordered before
  // each simple landmark that is unreachable without it.
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    if (nodes_[n].removed) continue;
    for (int p : nodes_[n].forward) {
      const int m = node_of_fact_[p];
      if (m >= 0 && !nodes_[m].disjunctive && !nodes_[m].removed) {
        add_edge(static_cast<int>(n), m, Order::kNatural);
      }
    }
  }

  std::vector<int> index(nodes_.size(), -1);
  std::vector<Landmark> out;
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    if (nodes_[n].removed) continue;
    index[n] = static_cast<int>(out.size());
    Landmark lm;
    for (int p : nodes_[n].facts) lm.facts.push_back(relaxed_.encode(p));
    std::sort(lm.facts.begin(), lm.facts.end());
    lm.fact = lm.facts[0];
    // Every operator that can make it true; a dead end when it is needed and there is none.
    lm.min_cost = nodes_[n].in_init ? 0 : kDeadEnd;
    for (int p : nodes_[n].facts) {
      for (int r : relaxed_.achievers(p)) {
        const OperatorId o = relaxed_.ops()[r].op;
        if (o < 0) continue;
        lm.achievers.push_back(o);
        if (!nodes_[n].in_init) {
          lm.min_cost = std::min(lm.min_cost, adjusted_cost(task_, task_.operators[o], cost_type));
        }
      }
    }
    std::sort(lm.achievers.begin(), lm.achievers.end());
    lm.achievers.erase(std::unique(lm.achievers.begin(), lm.achievers.end()), lm.achievers.end());
    lm.disjunctive = nodes_[n].disjunctive;
    lm.is_goal = nodes_[n].is_goal;
    lm.true_in_initial_state = nodes_[n].in_init;
    lm.first_achievers = std::move(nodes_[n].first_achievers);
    out.push_back(std::move(lm));
  }
  for (const auto& [edge, order] : edges_) {
    const int from = index[edge.first], to = index[edge.second];
    if (from < 0 || to < 0) continue;
    (order == Order::kGreedyNecessary ? out[to].greedy_necessary_parents : out[to].natural_parents)
        .push_back(from);
  }
  return out;
}

int RhwFactory::add_node(std::vector<int> facts, bool disjunctive) {
  const int n = static_cast<int>(nodes_.size());
  Node node;
  node.facts = std::move(facts);
  node.disjunctive = disjunctive;
  for (int f : node.facts) {
    node_of_fact_[f] = n;
    node.in_init = node.in_init || in_init_[f];
  }
  nodes_.push_back(std::move(node));
  queue_.push_back(n);
  ++(disjunctive ? stats_->disjunctive : stats_->simple);
  return n;
}

void RhwFactory::add_edge(int from, int to, Order order) {
  if (from == to) return;
  auto [it, inserted] = edges_.emplace(std::make_pair(from, to), order);
  if (!inserted && order > it->second) it->second = order;
}

void RhwFactory::simple_landmark(int p, int child, Order order) {
  const int m = node_of_fact_[p];
  if (m >= 0 && !nodes_[m].disjunctive) {
    add_edge(m, child, order);
    return;
  }
  if (m >= 0) {
    // p alone is a landmark: more informative than the disjunction holding it, which goes
    // (with its orderings, which need not hold for p).
    nodes_[m].removed = true;
    --stats_->disjunctive;
    for (int f : nodes_[m].facts) node_of_fact_[f] = -1;
  }
  add_edge(add_node({p}, false), child, order);
}

void RhwFactory::disjunctive_landmark(const std::vector<int>& facts, int child) {
  for (int f : facts) {
    // True initially: the disjunction says nothing. A simple landmark inside: no ordering
    // (the disjunction's is not one of the fact's).
    if (in_init_[f] || is_simple(f)) return;
  }
  for (int f : facts) {
    const int m = node_of_fact_[f];
    if (m < 0) continue;
    if (nodes_[m].facts == facts) add_edge(m, child, Order::kGreedyNecessary);
    return;  // the same disjunction, or one overlapping it (a fact is in one landmark only)
  }
  add_edge(add_node(facts, true), child, Order::kGreedyNecessary);
}

// Relaxed reachability without `facts`: the operators adding one of them are not applied.
// A first achievement of the landmark comes before any of its achievers is applied, and an
// achiever that adds it conditionally only loses that effect (a relaxed operator of its own).
void RhwFactory::explore_without(const std::vector<int>& facts) {
  const auto& ops = relaxed_.ops();
  std::fill(reached_.begin(), reached_.end(), 0);
  for (std::size_t i = 0; i < ops.size(); ++i) unsatisfied_[i] = ops[i].num_pre();
  for (int f : facts) {
    excluded_prop_[f] = 1;
    for (int r : relaxed_.achievers(f)) excluded_op_[r] = 1;
  }
  stack_.clear();
  const auto reach = [&](int p) {
    if (!reached_[p] && !excluded_prop_[p]) {
      reached_[p] = 1;
      stack_.push_back(p);
    }
  };
  const auto fire = [&](int o) {
    if (excluded_op_[o]) return;
    for (const int* e = relaxed_.eff_begin(ops[o]); e != relaxed_.eff_end(ops[o]); ++e) {
      reach(*e);
    }
  };
  for (int p : init_) reach(p);
  for (int o : relaxed_.unconditioned_ops()) fire(o);
  while (!stack_.empty()) {
    const int p = stack_.back();
    stack_.pop_back();
    for (const int* c = relaxed_.consumers_begin(p); c != relaxed_.consumers_end(p); ++c) {
      if (--unsatisfied_[*c] == 0) fire(*c);
    }
  }
  for (int f : facts) {
    excluded_prop_[f] = 0;
    for (int r : relaxed_.achievers(f)) excluded_op_[r] = 0;
  }
  work_ += static_cast<long long>(ops.size()) + relaxed_.num_props();
  ++stats_->explorations;
}

bool RhwFactory::reached_before(int r) const {
  const LiteralOperator& op = relaxed_.ops()[r];
  for (const int* q = relaxed_.pre_begin(op); q != relaxed_.pre_end(op); ++q) {
    if (!reached_[*q]) return false;
  }
  return true;
}

// What must hold when relaxed operator r achieves the landmark: its operator's precondition
// and, for a conditional effect, the effect's condition (basic facts only: derived facts and
// the "fired" propositions have no operator achievers to back-chain through).
std::vector<int> RhwFactory::greedy_preconditions(int r) const {
  const LiteralOperator& op = relaxed_.ops()[r];
  const LiteralOperator& main = relaxed_.main_op(op.op);
  std::vector<int> out(relaxed_.pre_begin(main), relaxed_.pre_end(main));
  if (op.is_conditional) out.insert(out.end(), relaxed_.pre_begin(op), relaxed_.pre_end(op));
  std::erase_if(out, [&](int p) {
    return !relaxed_.is_literal(p) || (p < task_.num_facts() && task_.facts[p].is_derived);
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void RhwFactory::expand(int n) {
  const std::vector<int> facts = nodes_[n].facts;
  const long long cost = static_cast<long long>(relaxed_.ops().size()) + relaxed_.num_props();
  const bool exact = work_ + cost <= options_.max_work;
  if (exact) {
    explore_without(facts);
  } else {
    stats_->approximate = true;
  }
  std::vector<std::vector<int>> pres;
  std::vector<OperatorId> firsts;
  for (int f : facts) {
    for (int r : relaxed_.achievers(f)) {
      if (relaxed_.ops()[r].op < 0 || (exact && !reached_before(r))) continue;
      firsts.push_back(relaxed_.ops()[r].op);
      pres.push_back(greedy_preconditions(r));
    }
  }
  std::sort(firsts.begin(), firsts.end());
  firsts.erase(std::unique(firsts.begin(), firsts.end()), firsts.end());
  nodes_[n].first_achievers = firsts;
  if (exact) {
    // Facts not reached without n, and no achiever of which also achieves n.
    std::vector<char> achieves_n(task_.num_operators(), 0);
    for (int f : facts) {
      for (int r : relaxed_.achievers(f)) {
        if (relaxed_.ops()[r].op >= 0) achieves_n[relaxed_.ops()[r].op] = 1;
      }
    }
    for (int p = 0; p < task_.num_facts(); ++p) {
      if (reached_[p] || task_.facts[p].is_derived) continue;
      if (std::binary_search(facts.begin(), facts.end(), p)) continue;
      bool shared = false;
      for (int r : relaxed_.achievers(p)) {
        const OperatorId o = relaxed_.ops()[r].op;
        if (o >= 0 && achieves_n[o]) {
          shared = true;
          break;
        }
      }
      if (!shared) nodes_[n].forward.push_back(p);
    }
  }
  if (pres.empty()) {
    // No achiever is reachable in the relaxation over literals: the task is unsolvable.
    stats_->unreachable = stats_->unreachable || exact;
    return;
  }
  std::vector<int> shared = pres[0];
  for (std::size_t i = 1; i < pres.size() && !shared.empty(); ++i) {
    std::vector<int> next;
    std::set_intersection(shared.begin(), shared.end(), pres[i].begin(), pres[i].end(),
                          std::back_inserter(next));
    shared = std::move(next);
  }
  for (int p : shared) {
    simple_landmark(p, n, Order::kGreedyNecessary);
    ++stats_->greedy_necessary;
  }
  if (exact && options_.lookahead && !nodes_[n].disjunctive) lookahead(n);
  if (options_.disjunctive && !nodes_[n].removed) find_disjunctions(n, pres);
}

// Every first achiever needs a fact of predicate P that is no landmark on its own: one of them
// must hold before n is first reached.
void RhwFactory::find_disjunctions(int n, const std::vector<std::vector<int>>& pres) {
  struct Candidate {
    std::vector<int> facts;
    int achievers = 0;
    int last = -1;
  };
  std::map<int, Candidate> by_predicate;
  for (int i = 0; i < static_cast<int>(pres.size()); ++i) {
    for (int f : pres[i]) {
      const int predicate = task_.facts[f % task_.num_facts()].predicate;
      if (predicate < 0 || is_simple(f)) continue;  // "not f" shares f's predicate, as in FD
      Candidate& c = by_predicate[predicate];
      c.facts.push_back(f);
      if (c.last != i) {
        c.last = i;
        ++c.achievers;
      }
    }
  }
  for (auto& [predicate, c] : by_predicate) {
    if (c.achievers != static_cast<int>(pres.size())) continue;
    std::sort(c.facts.begin(), c.facts.end());
    c.facts.erase(std::unique(c.facts.begin(), c.facts.end()), c.facts.end());
    const int size = static_cast<int>(c.facts.size());
    if (size < 2 || size > options_.max_disjunction_size) continue;
    disjunctive_landmark(c.facts, n);
  }
}

// Lookahead: values of n's mutex groups on every transition path to n.
void RhwFactory::lookahead(int n) {
  const int f = nodes_[n].facts[0];
  if (f >= task_.num_facts()) return;  // the groups are of facts, not of their negations
  for (int v : groups_->crucial_values(f, reached_, &work_)) {
    simple_landmark(v, n, Order::kNatural);
    ++stats_->lookahead;
  }
}

}  // namespace

std::vector<Landmark> find_rhw_landmarks(const GroundTask& task, const std::vector<int>& init,
                                         const RhwOptions& options, CostType cost_type,
                                         RhwStatistics* stats) {
  RhwStatistics local;
  const LiteralTask relaxed(task, init);
  RhwFactory factory(task, relaxed, options);
  return factory.run(cost_type, stats != nullptr ? *stats : local);
}

}  // namespace fleetplan::planner
