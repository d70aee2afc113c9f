#include "planner/heuristics/landmark_graph.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <deque>
#include <iterator>
#include <set>
#include <utility>

#include "planner/ground/variable_order.h"
#include "planner/heuristics/landmark_rhw.h"
#include "planner/heuristics/relaxed_task.h"

namespace fleetplan::planner {
namespace {

using Label = std::vector<PropId>;  // sorted

Label intersect(const Label& a, const Label& b) {
  Label out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

Label unite(const Label& a, const Label& b) {
  Label out;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

// Zhu & Givan label propagation to a fixpoint. reached[p] false: unreachable in the relaxation.
void propagate_labels(const RelaxedTask& relaxed, const std::vector<PropId>& init,
                      std::vector<Label>& label, std::vector<char>& reached) {
  const auto& ops = relaxed.ops();
  label.assign(relaxed.num_props(), {});
  reached.assign(relaxed.num_props(), 0);
  std::vector<char> queued(ops.size(), 0);
  std::deque<int> queue;
  const auto enqueue = [&](int o) {
    if (!queued[o]) {
      queued[o] = 1;
      queue.push_back(o);
    }
  };
  for (FactId f : init) {
    reached[f] = 1;
    label[f] = {f};
  }
  for (FactId f : init) {
    for (const int* c = relaxed.consumers_begin(f); c != relaxed.consumers_end(f); ++c) enqueue(*c);
  }
  for (int o : relaxed.unconditioned_ops()) enqueue(o);
  while (!queue.empty()) {
    const int o = queue.front();
    queue.pop_front();
    queued[o] = 0;
    const RelaxedOperator& op = ops[o];
    Label op_label;
    bool applicable = true;
    for (const PropId* q = relaxed.pre_begin(op); q != relaxed.pre_end(op); ++q) {
      if (!reached[*q]) {
        applicable = false;
        break;
      }
      op_label = unite(op_label, label[*q]);
    }
    if (!applicable) continue;
    for (const PropId* e = relaxed.eff_begin(op); e != relaxed.eff_end(op); ++e) {
      Label updated;
      if (!reached[*e]) {
        updated = op_label;
      } else {
        updated = intersect(label[*e], op_label);
      }
      const auto pos = std::lower_bound(updated.begin(), updated.end(), *e);
      if (pos == updated.end() || *pos != *e) updated.insert(pos, *e);
      if (reached[*e] && updated == label[*e]) continue;
      reached[*e] = 1;
      label[*e] = std::move(updated);
      for (const int* c = relaxed.consumers_begin(*e); c != relaxed.consumers_end(*e); ++c) {
        enqueue(*c);
      }
    }
  }
}

// Relaxed operators applicable before `excluded` is reached (relaxed reachability without it).
std::vector<char> reachable_without(const RelaxedTask& relaxed, const std::vector<PropId>& init,
                                    PropId excluded) {
  const auto& ops = relaxed.ops();
  std::vector<char> prop_reached(relaxed.num_props(), 0), op_fired(ops.size(), 0);
  std::vector<int> unsatisfied(ops.size());
  for (std::size_t i = 0; i < ops.size(); ++i) unsatisfied[i] = ops[i].num_pre();
  std::vector<PropId> stack;
  const auto fire = [&](int o) {
    op_fired[o] = 1;
    for (const PropId* e = relaxed.eff_begin(ops[o]); e != relaxed.eff_end(ops[o]); ++e) {
      if (*e != excluded && !prop_reached[*e]) {
        prop_reached[*e] = 1;
        stack.push_back(*e);
      }
    }
  };
  for (FactId f : init) {
    if (f != excluded && !prop_reached[f]) {
      prop_reached[f] = 1;
      stack.push_back(f);
    }
  }
  for (int o : relaxed.unconditioned_ops()) fire(o);
  while (!stack.empty()) {
    const PropId p = stack.back();
    stack.pop_back();
    for (const int* c = relaxed.consumers_begin(p); c != relaxed.consumers_end(p); ++c) {
      if (--unsatisfied[*c] == 0) fire(*c);
    }
  }
  return op_fired;
}

// Facts every application of `op` deletes when they hold: deletes that `op` does not re-add,
// whose condition is implied by the precondition and the deleted fact itself.
Label sure_deletes(const GroundOperator& op) {
  Label out;
  for (const GroundEffect& e : op.effects) {
    if (e.is_add || !e.condition.neg.empty()) continue;
    bool implied = true;
    for (FactId c : e.condition.pos) {
      implied = implied && (c == e.fact || std::binary_search(op.precondition.pos.begin(),
                                                              op.precondition.pos.end(), c));
    }
    bool readded = false;
    for (const GroundEffect& a : op.effects) readded = readded || (a.is_add && a.fact == e.fact);
    if (implied && !readded) out.push_back(e.fact);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Facts that every achiever of `lm` surely deletes.
Label deleted_by_all_achievers(const GroundTask& task, const Landmark& lm) {
  Label out;
  bool first = true;
  for (OperatorId o : lm.achievers) {
    const Label d = sure_deletes(task.operators[o]);
    out = first ? d : intersect(out, d);
    first = false;
    if (out.empty()) break;
  }
  return out;
}

}  // namespace

LandmarkGraph::LandmarkGraph(const GroundTask& task, const LandmarkGraphOptions& options)
    : landmark_of_fact_(task.num_facts(), -1) {
  if (options.factory == LandmarkFactory::kRhw) {
    build_rhw(task, options);
  } else {
    build_h1(task, options);
  }
}

void LandmarkGraph::build_rhw(const GroundTask& task, const LandmarkGraphOptions& options) {
  // Reachability only: the order of the relaxation does not matter here.
  const RelaxedTask relaxed(task, options.cost_type, RelaxedOrder::task());
  const std::vector<PropId> init = relaxed.initial_props();
  {
    // The goal must be relaxed-reachable: back-chaining assumes every landmark has an achiever.
    const std::vector<char> reached = reachable_without(relaxed, init, -1);
    std::vector<char> prop(relaxed.num_props(), 0);
    for (PropId p : init) prop[p] = 1;
    for (std::size_t r = 0; r < reached.size(); ++r) {
      if (!reached[r]) continue;
      const RelaxedOperator& op = relaxed.ops()[r];
      for (const PropId* e = relaxed.eff_begin(op); e != relaxed.eff_end(op); ++e) prop[*e] = 1;
    }
    for (PropId g : relaxed.goal()) goal_reachable_ = goal_reachable_ && prop[g];
    if (!goal_reachable_) return;
  }
  std::vector<FactId> init_facts;
  for (PropId p : init) {
    if (p < task.num_facts()) init_facts.push_back(p);
  }
  RhwStatistics stats;
  landmarks_ = find_rhw_landmarks(task, init_facts, options.rhw, options.cost_type, &stats);
  if (stats.unreachable) {
    spdlog::info("RHW landmarks: a landmark is unreachable, the task is unsolvable");
    goal_reachable_ = false;
  }
  for (int i = 0; i < size(); ++i) {
    for (FactId f : landmarks_[i].facts) {
      if (f >= 0) landmark_of_fact_[f] = i;
    }
  }
  for (int i = 0; i < size(); ++i) {
    num_orderings_ += static_cast<int>(landmarks_[i].natural_parents.size() +
                                       landmarks_[i].greedy_necessary_parents.size());
    for (int parent : landmarks_[i].greedy_necessary_parents) {
      landmarks_[parent].greedy_necessary_children.push_back(i);
    }
  }
  add_reasonable_orderings(task, options.mutex_orderings, options.order);
  spdlog::info(
      "RHW landmarks: {} ({} disjunctive), {} orderings ({} greedy-necessary, {} from "
      "lookahead), {} reasonable; {} explorations, {} mutex groups{}",
      size(), stats.disjunctive, num_orderings_, stats.greedy_necessary, stats.lookahead,
      num_reasonable_, stats.explorations, task.mutex_groups.size(),
      stats.approximate ? " (budget exhausted: approximate first achievers)" : "");
  if (spdlog::should_log(spdlog::level::debug)) {
    for (const Landmark& lm : landmarks_) {
      std::string names;
      for (FactId f : lm.facts) {
        names += (names.empty() ? "" : " | ") +
                 (f >= 0 ? task.facts[f].name : "not " + task.facts[~f].name);
      }
      spdlog::debug("landmark {}{}{}: {} first achievers, {} greedy-necessary parents", names,
                    lm.is_goal ? " (goal)" : "", lm.true_in_initial_state ? " (initial)" : "",
                    lm.first_achievers.size(), lm.greedy_necessary_parents.size());
    }
  }
}

void LandmarkGraph::build_h1(const GroundTask& task, const LandmarkGraphOptions& options) {
  // Labels, reachability and sorted achiever sets: the order of the relaxation does not matter.
  const RelaxedTask relaxed(task, options.cost_type, RelaxedOrder::task());
  std::vector<Label> label;
  std::vector<char> reached;
  const std::vector<PropId> init = relaxed.initial_props();
  propagate_labels(relaxed, init, label, reached);
  for (PropId g : relaxed.goal()) goal_reachable_ = goal_reachable_ && reached[g];
  if (!goal_reachable_) return;

  std::vector<char> in_init(task.num_facts(), 0);
  for (PropId p : init) {
    if (p < task.num_facts()) in_init[p] = 1;
  }
  // Landmarks: the goals' labels, restricted to real, non-derived facts.
  Label all;
  for (PropId g : relaxed.goal()) all = unite(all, label[g]);
  for (PropId p : all) {
    if (p >= task.num_facts() || task.facts[p].is_derived) continue;
    landmark_of_fact_[p] = static_cast<int>(landmarks_.size());
    Landmark lm;
    lm.fact = p;
    lm.facts = {p};
    lm.true_in_initial_state = in_init[p] != 0;
    landmarks_.push_back(std::move(lm));
  }
  for (FactId g : task.goal.pos) {
    if (landmark_of_fact_[g] >= 0) landmarks_[landmark_of_fact_[g]].is_goal = true;
  }

  const long long work = static_cast<long long>(landmarks_.size()) *
                         static_cast<long long>(relaxed.ops().size() + relaxed.num_props());
  const bool exact_first_achievers = work <= options.max_first_achiever_work;
  for (int i = 0; i < size(); ++i) {
    Landmark& lm = landmarks_[i];
    for (PropId q : label[lm.fact]) {
      const int parent = q < task.num_facts() ? landmark_of_fact_[q] : -1;
      if (parent >= 0 && parent != i) lm.natural_parents.push_back(parent);
    }
    std::vector<char> before;
    if (exact_first_achievers && !lm.true_in_initial_state) {
      before = reachable_without(relaxed, init, lm.fact);
    }
    std::vector<PropId> shared_pre;
    bool first = true;
    lm.min_cost = lm.true_in_initial_state ? 0 : kDeadEnd;
    for (int r : relaxed.achievers(lm.fact)) {
      const RelaxedOperator& op = relaxed.ops()[r];
      if (op.op < 0) continue;
      lm.achievers.push_back(op.op);
      if (!before.empty() && !before[r]) continue;
      lm.first_achievers.push_back(op.op);
      // For a conditional effect, the operator's precondition is what is necessary.
      const Condition& pre = task.operators[op.op].precondition;
      Label pre_label(pre.pos.begin(), pre.pos.end());
      if (op.is_conditional) {
        for (const PropId* q = relaxed.pre_begin(op); q != relaxed.pre_end(op); ++q) {
          if (*q < task.num_facts()) pre_label.push_back(*q);
        }
        std::sort(pre_label.begin(), pre_label.end());
        pre_label.erase(std::unique(pre_label.begin(), pre_label.end()), pre_label.end());
      }
      shared_pre = first ? pre_label : intersect(shared_pre, pre_label);
      first = false;
      if (!lm.true_in_initial_state) {
        lm.min_cost =
            std::min(lm.min_cost, adjusted_cost(task, task.operators[op.op], options.cost_type));
      }
    }
    std::sort(lm.achievers.begin(), lm.achievers.end());
    lm.achievers.erase(std::unique(lm.achievers.begin(), lm.achievers.end()), lm.achievers.end());
    if (lm.true_in_initial_state) continue;
    for (PropId q : shared_pre) {
      const int parent = landmark_of_fact_[q];
      if (parent >= 0 && parent != i) lm.greedy_necessary_parents.push_back(parent);
    }
  }
  for (int i = 0; i < size(); ++i) {
    num_orderings_ += static_cast<int>(landmarks_[i].natural_parents.size());
    for (int parent : landmarks_[i].greedy_necessary_parents) {
      landmarks_[parent].greedy_necessary_children.push_back(i);
    }
  }
  add_reasonable_orderings(task, options.mutex_orderings, options.order);
  spdlog::debug(
      "landmarks: {} fact landmarks, {} natural, {} reasonable orderings ({} mutex groups){}",
      size(), num_orderings_, num_reasonable_, task.mutex_groups.size(),
      exact_first_achievers ? "" : " (approximate first achievers)");
}

// Hoffmann, Porteous & Sebastia's reasonable orderings as Fast Downward's
// lm_reasonable_orders_hps approximates them, over its finite-domain variables
// (planner/ground/variable_order.h): a goal landmark q gets p -> q from every landmark p that
// interferes with q; another landmark q, from the natural ancestors of the other parents of
// q's greedy-necessary children that interfere with it. p interferes with q when p and q are
// mutex (one variable, or a mutex group), or every achiever of p has one same effect e on
// another variable than p's, e mutex with q (a delete-only effect sets a "none of those"
// value). An ordering already there (natural or greedy-necessary) is not weakened.
void LandmarkGraph::add_hps_orderings(const GroundTask& task, const TieBreakingOrder* order) {
  const std::vector<int> var =
      order != nullptr ? order->fact_rank : fast_downward_order(task).fact_rank;
  std::vector<std::vector<int>> groups_of(task.num_facts());
  for (int g = 0; g < static_cast<int>(task.mutex_groups.size()); ++g) {
    for (FactId f : task.mutex_groups[g]) {
      if (f >= 0 && f < task.num_facts()) groups_of[f].push_back(g);
    }
  }
  for (auto& gs : groups_of) {
    std::sort(gs.begin(), gs.end());
    gs.erase(std::unique(gs.begin(), gs.end()), gs.end());
  }
  std::vector<int> var_size(task.num_facts() + 1, 0);
  for (FactId f = 0; f < task.num_facts(); ++f) ++var_size[var[f]];
  constexpr int kNone = -1;  // a variable's "none of those" value (or a binary one's negation)
  using Value = std::pair<int, int>;  // (variable, fact or kNone)
  const auto mutex = [&](const Value& e, FactId b) {
    if (e.first == var[b]) return e.second != b;
    if (e.second == kNone) return false;
    const auto& x = groups_of[e.second];
    const auto& y = groups_of[b];
    std::vector<int> common;
    std::set_intersection(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(common));
    return !common.empty();
  };
  // Shared unconditional effects (other variables than a's) of the operators adding a.
  std::vector<std::vector<Value>> shared_cache(task.num_facts());
  std::vector<char> shared_done(task.num_facts(), 0);
  std::vector<std::vector<OperatorId>> adders(task.num_facts());
  for (OperatorId o = 0; o < task.num_operators(); ++o) {
    for (const GroundEffect& e : task.operators[o].effects) {
      if (e.is_add && (adders[e.fact].empty() || adders[e.fact].back() != o)) {
        adders[e.fact].push_back(o);
      }
    }
  }
  const auto shared_effects = [&](FactId a) -> const std::vector<Value>& {
    if (shared_done[a]) return shared_cache[a];
    shared_done[a] = 1;
    std::vector<Value> shared;
    bool first = true;
    for (OperatorId o : adders[a]) {
      const GroundOperator& op = task.operators[o];
      std::vector<Value> effs;
      std::set<int> assigned;
      for (const GroundEffect& e : op.effects) {
        if (e.is_add && e.condition.empty() && var[e.fact] != var[a]) {
          effs.push_back({var[e.fact], e.fact});
          assigned.insert(var[e.fact]);
        }
      }
      for (const GroundEffect& e : op.effects) {
        if (e.is_add || !e.condition.empty() || var[e.fact] == var[a]) continue;
        if (assigned.count(var[e.fact])) continue;
        const bool binary = var_size[var[e.fact]] == 1;
        const bool required = std::binary_search(op.precondition.pos.begin(),
                                                 op.precondition.pos.end(), e.fact);
        if (binary || required) {
          effs.push_back({var[e.fact], kNone});
          assigned.insert(var[e.fact]);
        }
      }
      std::sort(effs.begin(), effs.end());
      effs.erase(std::unique(effs.begin(), effs.end()), effs.end());
      if (first) {
        shared = std::move(effs);
        first = false;
      } else {
        std::vector<Value> next;
        std::set_intersection(shared.begin(), shared.end(), effs.begin(), effs.end(),
                              std::back_inserter(next));
        shared = std::move(next);
      }
      if (shared.empty()) break;
    }
    shared_cache[a] = std::move(shared);
    return shared_cache[a];
  };
  const auto simple = [&](int i) {
    return !landmarks_[i].disjunctive && landmarks_[i].facts.size() == 1 && landmarks_[i].fact >= 0;
  };
  // Does achieving landmark pa make landmark pb false?
  const auto interferes = [&](int pa, int pb) {
    const FactId a = landmarks_[pa].fact, b = landmarks_[pb].fact;
    if (a == b) return false;
    if (mutex({var[a], a}, b)) return true;
    for (const Value& e : shared_effects(a)) {
      if (e.second != b && mutex(e, b)) return true;
    }
    return false;
  };
  const auto has_edge = [&](int from, int to) {
    const Landmark& lm = landmarks_[to];
    return std::find(lm.natural_parents.begin(), lm.natural_parents.end(), from) !=
               lm.natural_parents.end() ||
           std::find(lm.greedy_necessary_parents.begin(), lm.greedy_necessary_parents.end(),
                     from) != lm.greedy_necessary_parents.end();
  };
  const auto add = [&](int from, int to) {
    if (from == to || has_edge(from, to)) return;
    auto& rp = landmarks_[to].reasonable_parents;
    if (std::find(rp.begin(), rp.end(), from) != rp.end()) return;
    rp.push_back(from);
    ++num_reasonable_;
  };
  const auto parents_of = [&](int i, auto&& visit) {
    for (int p : landmarks_[i].natural_parents) visit(p);
    for (int p : landmarks_[i].greedy_necessary_parents) visit(p);
  };
  for (int q = 0; q < size(); ++q) {
    if (!simple(q)) continue;
    if (landmarks_[q].is_goal) {
      for (int p = 0; p < size(); ++p) {
        if (p != q && simple(p) && interferes(p, q)) add(p, q);
      }
      continue;
    }
    std::vector<char> candidate(size(), 0);
    for (int child : landmarks_[q].greedy_necessary_children) {
      parents_of(child, [&](int parent) {
        if (parent == q || landmarks_[parent].disjunctive) return;
        candidate[parent] = 1;
        // Ancestors through natural and greedy-necessary orderings.
        std::vector<int> stack = {parent};
        std::vector<char> seen(size(), 0);
        while (!stack.empty()) {
          const int n = stack.back();
          stack.pop_back();
          parents_of(n, [&](int a) {
            if (seen[a]) return;
            seen[a] = 1;
            candidate[a] = 1;
            stack.push_back(a);
          });
        }
      });
    }
    for (int p = 0; p < size(); ++p) {
      if (candidate[p] && p != q && simple(p) && interferes(p, q)) add(p, q);
    }
  }
}

void LandmarkGraph::add_reasonable_orderings(const GroundTask& task, bool mutex_orderings,
                                             const TieBreakingOrder* order) {
  if (mutex_orderings) {
    add_hps_orderings(task, order);
    return;
  }
  // Without mutex orderings: goals only, with the delete test.
  std::vector<char> is_goal(task.num_facts(), 0);
  for (const Landmark& lm : landmarks_) {
    if (lm.is_goal && !lm.disjunctive && lm.fact >= 0) is_goal[lm.fact] = 1;
  }
  std::vector<std::vector<int>> before(size());  // before[q]: landmarks p with p -> q
  for (int p = 0; p < size(); ++p) {
    const Landmark& lm = landmarks_[p];
    if (lm.true_in_initial_state) continue;       // reached from the start: would never hold q back
    if (lm.disjunctive || lm.fact < 0) continue;  // disjunctions and "not f": no test here
    if (!lm.is_goal) continue;
    // Facts made false whenever p is achieved: what every achiever of p, or of a
    // greedy-necessary parent of p, deletes.
    Label interfering = deleted_by_all_achievers(task, lm);
    for (int x : lm.greedy_necessary_parents) {
      if (landmarks_[x].disjunctive || landmarks_[x].fact < 0) continue;
      interfering = unite(interfering, deleted_by_all_achievers(task, landmarks_[x]));
    }
    for (FactId q : interfering) {
      const int qi = q < task.num_facts() ? landmark_of_fact_[q] : -1;
      if (qi >= 0 && qi != p && is_goal[q]) before[qi].push_back(p);
    }
  }
  // Two goals that each falsify the other give no useful order: drop both orderings.
  for (int q = 0; q < size(); ++q) {
    std::sort(before[q].begin(), before[q].end());
    before[q].erase(std::unique(before[q].begin(), before[q].end()), before[q].end());
  }
  for (int q = 0; q < size(); ++q) {
    for (int p : before[q]) {
      if (std::binary_search(before[p].begin(), before[p].end(), q)) continue;
      landmarks_[q].reasonable_parents.push_back(p);
      ++num_reasonable_;
    }
  }
}

}  // namespace fleetplan::planner
