// Fact landmarks and their orderings, for the landmark-count heuristic (as in LAMA).
//
// Landmarks are the h^m (m=1) landmarks of Keyder, Richter & Helmert (2010), computed by
// Zhu & Givan's label propagation over the delete relaxation from the initial state: the label
// of a proposition is the set of propositions that every relaxed path to it must reach; the
// landmarks are the union of the goals' labels. This finds the fact landmarks RHW's
// back-chaining finds (and some more), without disjunctive landmarks.
// Orderings: q -> p is natural when q is in p's label; greedy-necessary when q is in the
// precondition of every first achiever of p (an achiever applicable in the relaxation before p
// is reached). Greedy-necessary orderings tell which reached landmarks are needed again.
// Reasonable orderings (Hoffmann, Porteous & Sebastia 2004): p -> q when achieving p makes q
// false, so reaching q first wastes it. By default only goals q are ordered, after goals p whose
// every achiever (or that of a greedy-necessary parent of p) deletes q. With
// LandmarkGraphOptions::mutex_orderings (lama-first's choice), as Fast Downward's
// lm_reasonable_orders_hps over its finite-domain variables (planner/ground/variable_order.h): a
// goal q after every landmark p that interferes with it, any other q after the natural and
// greedy-necessary ancestors of the other parents of q's greedy-necessary children that
// interfere with it; p interferes with q when they are mutex (one variable or a mutex group) or
// every achiever of p has one same effect on another variable that is mutex with q.
// LandmarkGraphOptions::factory = kRhw builds the landmarks with RHW's back-chaining instead
// (planner/heuristics/landmark_rhw.h), with disjunctive landmarks: a landmark is then a set of
// facts, reached when any of them holds.
#pragma once

#include <vector>

#include "planner/ground/variable_order.h"
#include "planner/ground_task.h"
#include "planner/heuristics/heuristic.h"

namespace fleetplan::planner {

struct Landmark {
  FactId fact = 0;            // facts[0]
  std::vector<FactId> facts;  // sorted; one unless disjunctive; ~f is "f is false" (RHW only)
  bool disjunctive = false;
  bool is_goal = false;
  bool true_in_initial_state = false;
  std::vector<OperatorId> achievers;        // ground operators with an add effect on fact
  std::vector<OperatorId> first_achievers;  // those applicable before fact is reached
  std::vector<int> natural_parents;         // landmark indices
  std::vector<int> greedy_necessary_parents;
  std::vector<int> greedy_necessary_children;
  std::vector<int> reasonable_parents;  // landmarks to reach before this goal (see above)
  int min_cost = 0;  // cheapest achiever under the graph's CostType (0 if true initially)

  bool holds(const StateView& state) const {
    for (FactId f : facts) {
      if (f >= 0 ? state.test(f) : !state.test(~f)) return true;
    }
    return false;
  }
  // Does this effect make the landmark true?
  bool achieved_by(const GroundEffect& e) const {
    for (FactId f : facts) {
      if (f >= 0 ? (e.is_add && e.fact == f) : (!e.is_add && e.fact == ~f)) return true;
    }
    return false;
  }
};

enum class LandmarkFactory {
  kH1,   // h^m (m=1) label propagation, fact landmarks only
  kRhw,  // Richter, Helmert & Westphal 2008, with disjunctive landmarks (landmark_rhw.h)
};

// Options of the RHW factory (landmark_rhw.h).
struct RhwOptions {
  bool disjunctive = true;       // disjunctive landmarks (facts of one predicate)
  int max_disjunction_size = 4;  // larger disjunctions are too weak to be worth it (as LAMA)
  bool lookahead = true;         // landmarks a mutex group's transition graph must pass through
  // Relaxed explorations cost landmarks x relaxed-task size; above this, every achiever counts
  // as a first achiever (fewer, still sound landmarks).
  long long max_work = 50'000'000;  // about 3 s on a loaded machine
};

struct LandmarkGraphOptions {
  CostType cost_type = CostType::kOne;
  LandmarkFactory factory = LandmarkFactory::kH1;
  // First achievers need one relaxed exploration per landmark; above this many
  // landmarks x relaxed-task size, every achiever counts as a first achiever.
  long long max_first_achiever_work = 200'000'000;
  // Reasonable orderings from every landmark, with the mutex groups (see above).
  bool mutex_orderings = false;
  // Fast Downward's variables for the mutex orderings, if the caller has them (computed if not).
  const TieBreakingOrder* order = nullptr;
  RhwOptions rhw;
};

class LandmarkGraph {
 public:
  LandmarkGraph(const GroundTask& task, const LandmarkGraphOptions& options = {});

  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  int size() const { return static_cast<int>(landmarks_.size()); }
  // Landmark index of a fact (of the disjunctive landmark it is part of), -1 if none.
  int find(FactId fact) const { return landmark_of_fact_[fact]; }
  // False when some goal is unreachable even in the delete relaxation.
  bool goal_reachable() const { return goal_reachable_; }
  int num_orderings() const { return num_orderings_; }
  int num_reasonable_orderings() const { return num_reasonable_; }

 private:
  void build_h1(const GroundTask& task, const LandmarkGraphOptions& options);
  void build_rhw(const GroundTask& task, const LandmarkGraphOptions& options);
  void add_reasonable_orderings(const GroundTask& task, bool mutex_orderings,
                                const TieBreakingOrder* order);
  void add_hps_orderings(const GroundTask& task, const TieBreakingOrder* order);

  std::vector<Landmark> landmarks_;
  std::vector<int> landmark_of_fact_;
  bool goal_reachable_ = true;
  int num_orderings_ = 0;
  int num_reasonable_ = 0;
};

}  // namespace fleetplan::planner
