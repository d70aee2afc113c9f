#include "planner/temporal/temporal_search.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <queue>
#include <tuple>

#include "planner/heuristics/relaxation_heuristic.h"
#include "planner/temporal/search_node.h"

namespace fleetplan::planner::temporal {

namespace {

// The classical task minus the operators search never applies (unusable instances); timed
// literal stand-ins stay so that positive timed literals count as reachable. `original[i]` is
// the operator of the temporal task that relaxed operator i stands for (the same in both
// relaxations).
//
// With `invariants`, a start snap also needs its action's over-all condition, as in POPF's
// relaxed planning graph (the invariant must hold as the action starts; search checks it
// there). Without it the relaxed plan of turn-and-open turns a doorknob with any robot from any
// room, and its helpful starts are ones search rejects: hill climbing fails at once and
// best-first search is blind to where the robots are.
GroundTask relaxation_task(const GroundTemporalTask& t, bool invariants,
                           std::vector<OperatorId>* original) {
  GroundTask relaxed = t.task;
  relaxed.operators.clear();
  for (OperatorId op = 0; op < t.task.num_operators(); ++op) {
    if (t.kind[op] == Kind::kUnusable) continue;
    relaxed.operators.push_back(t.task.operators[op]);
    if (original != nullptr) original->push_back(op);
    if (!invariants || t.kind[op] != Kind::kStart) continue;
    std::vector<FactId>& pre = relaxed.operators.back().precondition.pos;
    const std::vector<FactId>& invariant = t.actions[t.durative_of[op]].invariant.pos;
    pre.insert(pre.end(), invariant.begin(), invariant.end());
    std::sort(pre.begin(), pre.end());
    pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
  }
  return relaxed;
}

class TemporalSearch {
 public:
  TemporalSearch(const GroundTemporalTask& task, const TemporalSearchOptions& options,
                 TemporalSearchStatistics& stats)
      : t_(task),
        task_(task.task),
        options_(options),
        stats_(stats),
        relaxed_plain_(relaxation_task(task, false, &original_)),
        relaxed_invariant_(relaxation_task(task, true, nullptr)),
        // The task's own tie-breaking order: the temporal search was tuned with it (with Fast
        // Downward's, floor-tile instance 1 needs 309,216 expansions and a longer makespan).
        ff_plain_(relaxed_plain_, CostType::kOne, RelaxedOrder::task()),
        ff_invariant_(relaxed_invariant_, CostType::kOne, RelaxedOrder::task()) {}

  TemporalPlan run();

 private:
  bool holds(const std::vector<StateWord>& s, const Condition& c) const {
    return StateView(s).satisfies(c);
  }
  // The children of `node` not in `seen`; with helpful_only, those reached by a helpful action,
  // an end or the next timed literal (POPF's helpful actions).
  std::vector<std::unique_ptr<SearchNode>> expand(const SearchNode& node, bool helpful_only,
                                                  const SeenSet& seen);
  // h^FF and the helpful actions; kDeadEnd when the relaxation cannot reach the goal.
  int evaluate(SearchNode& node);
  void check_limits();
  // Enforced hill climbing: nullptr (and no throw) when it gets stuck or has expanded `budget`
  // nodes.
  std::unique_ptr<SearchNode> hill_climb(std::unique_ptr<SearchNode> root,
                                         std::size_t budget = std::size_t(-1));
  // Greedy best-first search; with a finite `bound`, nodes whose makespan cannot beat it are
  // pruned and at most `budget` nodes expanded (then nullptr).
  std::unique_ptr<SearchNode> best_first(std::unique_ptr<SearchNode> root,
                                         double bound = kUnbounded,
                                         std::size_t budget = std::size_t(-1));

  void push(std::unique_ptr<SearchNode> node);
  SearchNode* pop();
  // No action open, and every timed literal happened: a plan is checked with all of them.
  bool is_goal(const SearchNode& node) const {
    return node.open.empty() && node.next_til == static_cast<int>(t_.timed_literals.size()) &&
           holds(node.state, task_.goal);
  }

  const GroundTemporalTask& t_;
  const GroundTask& task_;
  const TemporalSearchOptions& options_;
  TemporalSearchStatistics& stats_;
  std::vector<OperatorId> original_;
  GroundTask relaxed_plain_, relaxed_invariant_;
  // The heuristic of the current phase: first the plain snap relaxation (start snaps without
  // their over-all conditions), and when hill climbing on it fails, the one with them (see
  // run()). `ff_` points at one of the two.
  FFHeuristic ff_plain_, ff_invariant_;
  FFHeuristic* ff_ = &ff_plain_;
  // Two queues as in Fast Downward's lazy/eager search with preferred operators: every node, and
  // the nodes reached by a helpful action of the relaxed plan; popped alternately, the
  // preferred one `boost_` more times after every improvement of the best h.
  using Entry = std::tuple<int, std::size_t, SearchNode*>;
  using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;
  Queue all_, preferred_;
  int boost_ = 0, best_h_ = kDeadEnd;
  std::vector<std::unique_ptr<SearchNode>> nodes_;
  SeenSet seen_;
  SuccessorStatistics transitions_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::size_t counter_ = 0;
};

int TemporalSearch::evaluate(SearchNode& node) {
  ++stats_.generated;
  std::vector<OperatorId> helpful;
  node.h = ff_->compute(StateView(node.state), -1, &helpful);
  if (node.h == kDeadEnd) {
    ++stats_.dead_ends;
    return kDeadEnd;
  }
  for (OperatorId& op : helpful) op = original_[op];
  std::sort(helpful.begin(), helpful.end());
  helpful.erase(std::unique(helpful.begin(), helpful.end()), helpful.end());
  node.helpful = std::move(helpful);
  return node.h;
}

void TemporalSearch::push(std::unique_ptr<SearchNode> node) {
  if (!seen_.insert(key_of(*node)).second) {
    ++stats_.duplicates;
    return;
  }
  const int h = evaluate(*node);
  if (h == kDeadEnd) return;
  if (h < best_h_) {
    if (best_h_ != kDeadEnd) boost_ += 1000;
    best_h_ = h;
  }
  const std::size_t tie = counter_++;
  all_.emplace(h, tie, node.get());
  if (node->reached_by_helpful) preferred_.emplace(h, tie, node.get());
  nodes_.push_back(std::move(node));
}

// A node can sit in both queues; the second pop of it finds it expanded and skips it.
SearchNode* TemporalSearch::pop() {
  while (!all_.empty() || !preferred_.empty()) {
    const bool use_preferred =
        !preferred_.empty() && (all_.empty() || boost_ > 0 || counter_ % 2 == 0);
    Queue& queue = use_preferred ? preferred_ : all_;
    if (use_preferred && boost_ > 0) --boost_;
    ++counter_;
    SearchNode* node = std::get<2>(queue.top());
    queue.pop();
    if (node->expanded) continue;
    return node;
  }
  return nullptr;
}

void TemporalSearch::check_limits() {
  ++stats_.expanded;
  if (stats_.expanded > options_.max_expansions) {
    throw LimitReached("temporal search: expansion limit");
  }
  if (options_.time_limit_seconds > 0 && stats_.expanded % 16 == 0 &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() >
          options_.time_limit_seconds) {
    throw LimitReached("temporal search: time limit");
  }
}

std::vector<std::unique_ptr<SearchNode>> TemporalSearch::expand(const SearchNode& node,
                                                                bool helpful_only,
                                                                const SeenSet& seen) {
  std::vector<std::unique_ptr<SearchNode>> children;
  const auto is_helpful = [&](OperatorId op) {
    return std::binary_search(node.helpful.begin(), node.helpful.end(), op);
  };
  const auto consider = [&](Kind kind, int index, OperatorId op) {
    const bool helpful = op >= 0 && is_helpful(op);
    if (helpful_only && kind != Kind::kEnd && kind != Kind::kTimedLiteral && !helpful) return;
    auto child = apply_happening(t_, node, kind, index, options_.epsilon, seen, transitions_);
    if (!child) return;
    child->reached_by_helpful = helpful;
    children.push_back(std::move(child));
  };
  const StateView state(node.state);
  for (const auto& [d, s] : node.open) {
    const OperatorId end = t_.actions[d].end;
    if (state.satisfies(task_.operators[end].precondition)) consider(Kind::kEnd, d, end);
  }
  for (int d = 0; d < static_cast<int>(t_.actions.size()); ++d) {
    const GroundDurativeAction& a = t_.actions[d];
    if (!state.test(a.running) && state.satisfies(task_.operators[a.start].precondition)) {
      consider(Kind::kStart, d, a.start);
    }
  }
  for (OperatorId op : t_.instant) {
    if (state.satisfies(task_.operators[op].precondition)) consider(Kind::kInstant, op, op);
  }
  if (node.next_til < static_cast<int>(t_.timed_literals.size())) {
    consider(Kind::kTimedLiteral, node.next_til, -1);
  }
  return children;
}

std::unique_ptr<SearchNode> TemporalSearch::hill_climb(std::unique_ptr<SearchNode> root,
                                                       std::size_t budget) {
  if (evaluate(*root) == kDeadEnd) return nullptr;
  const std::size_t limit = stats_.expanded + std::min(budget, std::size_t(-1) - stats_.expanded);
  int best = root->h;
  SeenSet seen{key_of(*root)};
  std::deque<std::unique_ptr<SearchNode>> frontier;
  frontier.push_back(std::move(root));
  while (!frontier.empty()) {
    std::unique_ptr<SearchNode> node = std::move(frontier.front());
    frontier.pop_front();
    if (stats_.expanded >= limit) return nullptr;
    check_limits();
    for (auto& child : expand(*node, true, seen)) {
      if (is_goal(*child)) return std::move(child);
      if (!seen.insert(key_of(*child)).second) continue;
      if (evaluate(*child) == kDeadEnd) continue;
      if (child->h < best) {
        // Commit to the better state: breadth-first search starts again from it.
        best = child->h;
        frontier.clear();
        seen = {key_of(*child)};
        frontier.push_back(std::move(child));
        break;
      }
      frontier.push_back(std::move(child));
    }
  }
  return nullptr;
}

std::unique_ptr<SearchNode> TemporalSearch::best_first(std::unique_ptr<SearchNode> root,
                                                       double bound, std::size_t budget) {
  all_ = {};
  preferred_ = {};
  seen_.clear();
  nodes_.clear();
  best_h_ = kDeadEnd;
  boost_ = 0;
  const auto prune = [&](const SearchNode& n) { return makespan_bound(t_, n) >= bound - 1e-6; };
  push(std::move(root));
  for (std::size_t expanded = 0; expanded < budget; ++expanded) {
    SearchNode* node = pop();
    if (node == nullptr) break;
    check_limits();
    for (auto& child : expand(*node, false, seen_)) {
      if (prune(*child)) continue;
      if (is_goal(*child)) return std::move(child);
      push(std::move(child));
    }
    // Only the queues point at it now: keep the flag, free the rest.
    *node = SearchNode();
    node->expanded = true;
  }
  return nullptr;
}

TemporalPlan TemporalSearch::run() {
  std::unique_ptr<SearchNode> root = make_root(t_);
  stats_.initial_h = ff_->compute(StateView(root->state), -1, nullptr);
  if (is_goal(*root)) return {};
  // POPF's scheme: enforced hill climbing on helpful actions, then complete best-first search.
  // Hill climbing runs on the plain relaxation first (it leads floor-tile and the IROS delivery
  // straight to their plans), then restarts on the one with invariants at the starts, which
  // best-first search keeps: on turn-and-open the plain one's helpful actions are ones search
  // rejects, and its estimates ignore where the robots are.
  std::unique_ptr<SearchNode> goal;
  if (options_.hill_climbing) {
    goal = hill_climb(std::make_unique<SearchNode>(*root), options_.plain_climb_expansions);
    if (!goal) {
      spdlog::debug("temporal search: hill climbing failed ({} expanded), again with invariants",
                    stats_.expanded);
      ff_ = &ff_invariant_;
      goal = hill_climb(std::make_unique<SearchNode>(*root));
    }
    if (!goal) {
      spdlog::debug("temporal search: hill climbing failed ({} expanded), best-first search",
                    stats_.expanded);
    }
  }
  if (!goal) {
    ff_ = &ff_invariant_;
    goal = best_first(std::make_unique<SearchNode>(*root));
  }
  // The improvement searches keep the heuristic that found the first plan.
  if (!goal) throw Unsolvable("temporal search: no plan (search space exhausted)");
  spdlog::debug("temporal search: first plan, makespan {:.3f} ({} expanded)",
                makespan_bound(t_, *goal), stats_.expanded);
  // Anytime improvement of the makespan, within a budget of expansions.
  std::size_t budget = options_.improvement_expansions;
  try {
    while (budget > 0) {
      const double bound = makespan_bound(t_, *goal);
      const std::size_t before = stats_.expanded;
      auto better = best_first(std::make_unique<SearchNode>(*root), bound, budget);
      budget -= std::min(budget, stats_.expanded - before);
      if (!better) break;
      spdlog::debug("temporal search: makespan {:.3f} -> {:.3f}", bound,
                    makespan_bound(t_, *better));
      goal = std::move(better);
      ++stats_.improvements;
    }
  } catch (const LimitReached&) {
    // Out of time while improving: the best plan so far is the answer.
  }
  stats_.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  stats_.duplicates += transitions_.duplicates;
  stats_.inconsistent = transitions_.inconsistent;
  return extract_plan(t_, *goal);
}

}  // namespace

TemporalPlan solve_temporal(const GroundTemporalTask& task, const TemporalSearchOptions& options,
                            TemporalSearchStatistics* statistics) {
  TemporalSearchStatistics local;
  TemporalSearchStatistics& stats = statistics != nullptr ? *statistics : local;
  TemporalPlan plan = TemporalSearch(task, options, stats).run();
  stats.makespan = plan.makespan();
  spdlog::info(
      "temporal search: {} steps, makespan {:.3f}; {} expanded, {} generated, "
      "{} duplicates, {} inconsistent, {} dead ends, initial h {}, {} improvements",
      plan.steps.size(), stats.makespan, stats.expanded, stats.generated, stats.duplicates,
      stats.inconsistent, stats.dead_ends, stats.initial_h, stats.improvements);
  return plan;
}

}  // namespace fleetplan::planner::temporal
