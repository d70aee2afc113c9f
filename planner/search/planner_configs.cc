#include "planner/search/planner_configs.h"

#include <spdlog/spdlog.h>

#include <iterator>
#include <memory>

#include "planner/errors.h"
#include "planner/ground/variable_order.h"
#include "planner/heuristics/landmark_count.h"
#include "planner/heuristics/lm_cut.h"
#include "planner/heuristics/relaxation_heuristic.h"
#include "planner/heuristics/simple_heuristics.h"
#include "planner/search/eager_search.h"
#include "planner/search/lazy_search.h"
#include "planner/search/search_control.h"
#include "planner/search/state_model.h"

namespace fleetplan::planner {

Heuristic* SearchPhase::add(std::unique_ptr<Heuristic> h, bool preferred) {
  owned.push_back(std::move(h));
  options.heuristics.push_back(owned.back().get());
  if (preferred) options.preferred.push_back(owned.back().get());
  return owned.back().get();
}

std::unique_ptr<SearchAlgorithm> SearchPhase::make(const GroundTask& task) const {
  if (lazy) return std::make_unique<LazySearch>(task, options);
  return std::make_unique<EagerSearch>(task, options);
}

namespace {

// How a LAMA phase differs from Fast Downward's lama-first (the defaults are its choices:
// RHW landmarks with reasonable orderings from mutex groups, no preferred operators from the
// landmarks, its successor order).
struct LamaVariant {
  bool landmark_preferred = false;
  LandmarkFactory factory = LandmarkFactory::kRhw;
  bool mutex_orderings = true;
  bool reasonable_orderings = true;
  SearchOptions::SuccessorOrder successor_order = SearchOptions::SuccessorOrder::kFastDownward;
};

// LAMA's pair of heuristics: h^FF (preferred operators) and landmark count.
SearchPhase lama_phase(const GroundTask& task, CostType heuristic_costs, CostType search_costs,
                       bool greedy, int weight, const LamaVariant& variant = {}) {
  SearchPhase p;
  p.lazy = true;
  p.order = std::make_unique<TieBreakingOrder>(fast_downward_order(task));
  p.add(std::make_unique<FFHeuristic>(task, heuristic_costs, RelaxedOrder::of(*p.order)), true);
  LandmarkGraphOptions graph;
  graph.order = p.order.get();
  graph.cost_type = heuristic_costs;
  graph.factory = variant.factory;
  graph.mutex_orderings = variant.mutex_orderings;
  p.add(std::make_unique<LandmarkCountHeuristic>(task, graph, variant.landmark_preferred,
                                                 variant.reasonable_orderings),
        true);
  p.options.cost_type = search_costs;
  p.options.greedy = greedy;
  p.options.weight = weight;
  p.options.reopen_closed = !greedy;
  p.options.successor_order = variant.successor_order;
  p.options.order = p.order.get();
  return p;
}

struct ConfigInfo {
  const char* name;
  const char* help;
  bool optimal;
  // Phase number i of the configuration (anytime ones have several); false when there is none.
  bool (*phase)(const GroundTask&, int, SearchPhase&);
};

bool lama_first(const GroundTask& task, int i, SearchPhase& p) {
  if (i > 0) return false;
  p = lama_phase(task, CostType::kOne, CostType::kOne, true, 1);
  return true;
}

// lama-first with one difference from Fast Downward's, for comparison.
template <LamaVariant (*kVariant)()>
bool lama_first_variant(const GroundTask& task, int i, SearchPhase& p) {
  if (i > 0) return false;
  p = lama_phase(task, CostType::kOne, CostType::kOne, true, 1, kVariant());
  return true;
}

using Order = SearchOptions::SuccessorOrder;
LamaVariant successors_by_id() {
  return {.successor_order = Order::kOperatorId};
}
LamaVariant successors_by_trie() {
  return {.successor_order = Order::kTrie};
}
LamaVariant successors_by_name() {
  return {.successor_order = Order::kName};
}
// LAMA as published (2008/2011): the landmark heuristic marks preferred operators too.
LamaVariant landmark_preferred() {
  return {.landmark_preferred = true};
}
LamaVariant unordered_landmarks() {
  return {.reasonable_orderings = false};
}
LamaVariant no_mutex_orderings() {
  return {.mutex_orderings = false};
}
// The h^1 landmarks (no disjunctive ones) with reasonable orderings of the goals only, and
// successors by operator id: lama-first's choices up to 14 Dec 2026 (the relaxation's order
// aside).
LamaVariant h1_landmarks() {
  return {.factory = LandmarkFactory::kH1,
          .mutex_orderings = false,
          .successor_order = Order::kOperatorId};
}

bool lama(const GroundTask& task, int i, SearchPhase& p) {
  // As Fast Downward's lama alias: unit costs first, then cost+1, weights falling to 1 (the
  // last phase repeats while it keeps finding better plans).
  static constexpr int kWeights[] = {5, 3, 2, 1};
  static constexpr int kLast = static_cast<int>(std::size(kWeights)) - 1;
  if (!task.has_action_costs) {
    if (i == 0) {
      p = lama_phase(task, CostType::kNormal, CostType::kNormal, true, 1);
    } else {
      p = lama_phase(task, CostType::kNormal, CostType::kNormal, false,
                     kWeights[std::min(i - 1, kLast)]);
      p.repeats = i - 1 >= kLast;
    }
    return true;
  }
  if (i == 0) {
    p = lama_phase(task, CostType::kOne, CostType::kOne, true, 1);
  } else if (i == 1) {
    p = lama_phase(task, CostType::kPlusOne, CostType::kPlusOne, true, 1);
  } else {
    p = lama_phase(task, CostType::kPlusOne, CostType::kPlusOne, false,
                   kWeights[std::min(i - 2, kLast)]);
    p.repeats = i - 2 >= kLast;
  }
  return true;
}

template <typename H, bool kEager, bool kPreferred>
bool greedy_with(const GroundTask& task, int i, SearchPhase& p) {
  if (i > 0) return false;
  p.lazy = !kEager;
  p.add(std::make_unique<H>(task, CostType::kNormal), kPreferred);
  return true;
}

bool gbfs_goalcount(const GroundTask& task, int i, SearchPhase& p) {
  if (i > 0) return false;
  p.add(std::make_unique<GoalCountHeuristic>(task), false);
  return true;
}

template <typename H>
bool astar_with(const GroundTask& task, int i, SearchPhase& p) {
  if (i > 0) return false;
  p.add(std::make_unique<H>(task, CostType::kNormal), false);
  p.options.greedy = false;
  p.options.reopen_closed = true;
  return true;
}

bool wastar_ff(const GroundTask& task, int i, SearchPhase& p) {
  if (i > 0) return false;
  p.add(std::make_unique<FFHeuristic>(task, CostType::kNormal), true);
  p.options.greedy = false;
  p.options.weight = 3;
  p.options.reopen_closed = true;
  return true;
}

constexpr ConfigInfo kConfigs[] = {
    {"lama-first",
     "lazy GBFS, h^FF + landmark count (RHW), preferred operators, unit costs (default)", false,
     lama_first},
    {"lama-first-lmpref", "lama-first with preferred operators from landmark count as well", false,
     lama_first_variant<landmark_preferred>},
    {"lama-first-unordered", "lama-first without reasonable orderings", false,
     lama_first_variant<unordered_landmarks>},
    {"lama-first-nomutex", "lama-first with reasonable orderings of the goals only (no mutexes)",
     false, lama_first_variant<no_mutex_orderings>},
    {"lama-first-id", "lama-first, successors in operator id order", false,
     lama_first_variant<successors_by_id>},
    {"lama-first-trie", "lama-first, successors in successor-generator (trie) order", false,
     lama_first_variant<successors_by_trie>},
    {"lama-first-name", "lama-first, successors in operator-name order", false,
     lama_first_variant<successors_by_name>},
    {"lama-first-h1", "lama-first with h^1 landmarks, goal orderings only, successors by id", false,
     lama_first_variant<h1_landmarks>},
    {"lama",
     "anytime LAMA: lama-first, then lazy weighted A* w=5,3,2,1, better plans until the "
     "time limit",
     false, lama},
    {"gbfs-ff", "eager GBFS with h^FF and preferred operators", false,
     greedy_with<FFHeuristic, true, true>},
    {"astar-lmcut", "A* with LM-cut (optimal)", true, astar_with<LmCutHeuristic>},
    {"astar-blind", "A* with the blind heuristic (optimal; small tasks only)", true,
     astar_with<BlindHeuristic>},
    {"astar-hmax", "A* with h^max (optimal)", true, astar_with<MaxHeuristic>},
    {"lazy-gbfs-ff", "lazy GBFS with h^FF and preferred operators", false,
     greedy_with<FFHeuristic, false, true>},
    {"gbfs-add", "eager GBFS with h^add", false, greedy_with<AdditiveHeuristic, true, false>},
    {"gbfs-goalcount", "eager GBFS with the goal-count heuristic", false, gbfs_goalcount},
    {"wastar-ff", "eager weighted A* (w=3) with h^FF and preferred operators", false, wastar_ff},
};

const ConfigInfo* find_config(const std::string& name) {
  for (const ConfigInfo& c : kConfigs) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

const ConfigInfo& known_config(const std::string& name) {
  const ConfigInfo* config = find_config(name);
  if (config == nullptr) {
    throw InputError(
        {}, "unknown search configuration '" + name + "'; known configurations:\n" + config_help());
  }
  return *config;
}

// Why search found no plan. Only the heuristics' dead ends prune states, and every heuristic
// that declares them (h^FF, h^add, h^max, landmark count, LM-cut) does so in the delete
// relaxation: say so, since a bug there would prune states that have plans.
std::string exhausted_message(const SearchStatistics& statistics) {
  std::string message = "proved unsolvable: search space exhausted";
  if (statistics.dead_ends == 1) {
    message += " (1 state pruned as a dead end of the delete relaxation)";
  } else if (statistics.dead_ends > 1) {
    message += fmt::format(" ({} states pruned as dead ends of the delete relaxation)",
                           statistics.dead_ends);
  }
  return message;
}

}  // namespace

std::vector<std::string> config_names() {
  std::vector<std::string> names;
  for (const ConfigInfo& c : kConfigs) names.emplace_back(c.name);
  return names;
}

std::string config_help() {
  std::string out;
  for (const ConfigInfo& c : kConfigs) {
    out += fmt::format("  {:<21} {}\n", c.name, c.help);
  }
  return out;
}

bool is_config(const std::string& name) {
  return find_config(name) != nullptr;
}

bool config_phase(const GroundTask& task, const std::string& name, int i, SearchPhase& phase) {
  return known_config(name).phase(task, i, phase);
}

PlannerResult run_planner(const GroundTask& task, const PlannerOptions& options) {
  const ConfigInfo& config = known_config(options.config);
  SearchLimits limits = SearchLimits::from(options.time_limit_s, options.memory_limit_mb);
  limits.progress_interval_s = options.progress_interval_s;

  {
    // Reachability only: no ties to break, so no need for Fast Downward's orders.
    RelaxationExploration exploration(task, CostType::kOne, RelaxedOrder::task());
    StateModel model(task);
    const std::vector<StateWord> init = model.initial_state();
    if (!exploration.goal_reachable(StateView(init))) {
      throw Unsolvable("proved unsolvable: the goal is unreachable even in the delete relaxation");
    }
  }

  PlannerResult result;
  long long bound = std::numeric_limits<int>::max();
  for (int i = 0;; ++i) {
    SearchPhase phase;
    if (!config.phase(task, i, phase)) break;
    phase.options.limits = limits;
    phase.options.bound = static_cast<int>(bound);
    if (i > 0) spdlog::info("Anytime phase {} (bound {})", i + 1, bound);
    SearchResult r;
    try {
      r = phase.make(task)->search();
    } catch (const LimitReached&) {
      if (result.plans_found == 0) throw;
      spdlog::info("Limit reached; keeping the best plan (cost {})", result.cost);
      return result;
    }
    result.statistics.expanded += r.statistics.expanded;
    result.statistics.evaluated += r.statistics.evaluated;
    result.statistics.generated += r.statistics.generated;
    result.statistics.reopened += r.statistics.reopened;
    result.statistics.dead_ends += r.statistics.dead_ends;
    result.statistics.registered_states += r.statistics.registered_states;
    result.statistics.seconds += r.statistics.seconds;
    if (r.solved) {
      spdlog::info("Plan found: length {}, cost {}", r.plan.size(), r.cost);
      result.plan = r.plan;
      result.cost = r.cost;
      ++result.plans_found;
      bound = r.cost;
      result.proved_optimal = config.optimal;
      if (options.on_plan) options.on_plan(r.plan, r.cost);
      if (r.cost == 0) break;
      continue;
    }
    if (result.plans_found == 0) {
      throw Unsolvable(exhausted_message(result.statistics));
    }
    // A bounded phase that exhausts with weight 1 proves the best plan optimal.
    if (!phase.options.greedy && phase.options.weight == 1) {
      result.proved_optimal = true;
      break;
    }
  }
  return result;
}

}  // namespace fleetplan::planner
