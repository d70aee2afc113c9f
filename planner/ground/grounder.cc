#include "planner/ground/grounder.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <utility>

#include "planner/ground/constant_facts.h"
#include "planner/ground/h2_pruning.h"
#include "planner/ground/instantiate.h"
#include "planner/ground/invariants.h"
#include "planner/ground/join.h"
#include "planner/ground/mutex_groups.h"
#include "planner/ground/relaxed_exploration.h"
#include "planner/ground/relevance.h"
#include "planner/normalize/normalize.h"

namespace fleetplan::planner {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}
// The groups on the renumbered facts, without the facts that are gone; groups left with fewer
// than two facts are dropped.
std::vector<std::vector<FactId>> renumber_groups(const std::vector<std::vector<FactId>>& groups,
                                                 const std::vector<FactId>& new_id) {
  std::vector<std::vector<FactId>> out;
  for (const auto& old_group : groups) {
    std::vector<FactId> group;
    for (FactId f : old_group) {
      if (new_id[f] >= 0) group.push_back(new_id[f]);
    }
    if (group.size() < 2) continue;
    std::sort(group.begin(), group.end());
    out.push_back(std::move(group));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}
}  // namespace

GroundTask ground(const LiftedTask& task, GroundStatistics* stats, const GroundOptions& options) {
  GroundStatistics local;
  GroundStatistics& s = stats ? *stats : local;
  s = GroundStatistics{};

  // Tasks built in memory may not have their type index yet; grounding needs it.
  std::optional<LiftedTask> indexed;
  if (task.objects_of_type.size() != task.types.size()) {
    indexed = task;
    indexed->index_objects_by_type();
  }
  const LiftedTask& lifted = indexed ? *indexed : task;

  const auto t0 = Clock::now();
  NormalizeOptions normalize_options;
  normalize_options.max_clauses = options.max_clauses;
  const NormalizedTask normalized = normalize(lifted, normalize_options);
  s.normalize_seconds = seconds_since(t0);

  const auto t1 = Clock::now();
  TypeDomains domains(lifted);
  ExplorationResult explored = explore(lifted, normalized, domains);
  s.datalog_rules = explored.num_rules;
  s.queue_pushes = explored.queue_pushes;
  GroundTask result = instantiate(lifted, normalized, explored, domains, options, s);
  std::vector<Invariant> invariants;
  std::vector<std::vector<FactId>> groups, variables;
  if (options.mutex_pruning) {
    InvariantStatistics is;
    invariants = find_invariants(normalized, {}, &is);
    s.invariant_candidates = is.candidates;
    s.invariants = is.proved;
    groups = instantiate_mutex_groups(invariants, result);
    s.operators_dropped_mutex = remove_mutex_operators(result, groups).operators_removed;
    if (options.variable_relevance) variables = choose_variables(groups, result.num_facts());
  }
  if (options.remove_constant_facts) {
    const ConstantFactStatistics c = remove_constant_facts(result);
    s.facts_constant = c.facts;
    s.operators_dropped_constant = c.operators_removed;
  }
  if (options.h2_pruning) s.operators_dropped_h2 = remove_h2_unreachable(result).operators_removed;
  if (options.remove_irrelevant) {
    const bool by_variables = options.mutex_pruning && options.variable_relevance;
    const RelevanceStatistics r = remove_irrelevant(
        result, options.polarity_relevance ? Relevance::kPolarity : Relevance::kCausal,
        by_variables ? &variables : nullptr);
    s.operators_dropped_irrelevant = r.operators_removed;
    s.axioms_dropped_irrelevant = r.axioms_removed;
  }
  // Fact ids change in compact(): carry the groups over rather than instantiating the invariants
  // again on the final facts. An instance is only a mutex when at most one of all
  // its atoms is true initially, and pruning may have removed one of two that are (in
  // optical-telegraphs, {(queue-tail ?0 *) (advance-head ?0) (settled ?0) (queue-tail-msg ?0 *)}
  // has (queue-tail q qs-0) and (settled q); without the irrelevant (queue-tail q qs-0) the rest
  // would pass, yet (settled q) and (queue-tail-msg q m) are true together after a write).
  // A group restricted to the facts that are left is still a mutex.
  const std::vector<FactId> new_id = compact(result);
  if (options.mutex_pruning) s.mutex_groups = renumber_groups(groups, new_id);
  result.mutex_groups = s.mutex_groups;
  s.ground_seconds = seconds_since(t1);

  for (const auto& w : s.warnings) spdlog::warn("{}", w.format());
  if (!s.goal_relaxed_reachable) {
    spdlog::info("the goal is not reachable even when deletes are ignored: the task is unsolvable");
  }
  spdlog::debug(
      "grounded {}/{}: {} rules, {} reachable atoms, {} action instances -> {} operators "
      "({} contradictory, {} no-op, {} duplicate, {} mutex, {} constant, {} irrelevant dropped), "
      "{} facts ({} constant removed), {} "
      "axioms; "
      "normalise {:.3f} s, ground {:.3f} s",
      lifted.domain_name, lifted.problem_name, s.datalog_rules, s.reachable_atoms,
      s.reachable_actions, result.num_operators(), s.operators_dropped_contradictory,
      s.operators_dropped_noop, s.operators_dropped_duplicate, s.operators_dropped_mutex,
      s.operators_dropped_constant, s.operators_dropped_irrelevant, result.num_facts(),
      s.facts_constant, result.axioms.size(), s.normalize_seconds, s.ground_seconds);
  return result;
}

}  // namespace fleetplan::planner
