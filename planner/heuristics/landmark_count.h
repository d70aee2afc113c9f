// The landmark-count heuristic of LAMA (Richter & Westphal 2010), path-dependent, with Fast
// Downward's landmark statuses. Each state has two sets: "past", the landmarks reached on the
// path to it, and "future", those still to reach or to reach again; a state reached by several
// paths keeps the intersection of past and the union of future. From parent to child: a
// landmark true in the child is past and no longer future; then a goal false in the child, a
// greedy-necessary parent false in the child of a landmark not past, and the head of a
// reasonable ordering whose tail is not past become future - and stay so until they hold. At the
// start, a true landmark is future when ordered after one that is not. The estimate sums the
// cost of the future landmarks.
// A disjunctive landmark (LandmarkFactory::kRhw) is reached when any of its facts holds, a
// "not f" landmark when f is false. Dead end (as Fast Downward's lmcount): a needed landmark
// without achievers, or one never reached whose achievers none can reach before it holds.
// Preferred operators (LAMA 2008/2011's "pref=true"; Fast Downward's lama-first has them off):
// the operators applicable in the state that achieve a landmark needed now.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planner/heuristics/heuristic.h"
#include "planner/heuristics/landmark_graph.h"

namespace fleetplan::planner {

class LandmarkCountHeuristic : public Heuristic {
 public:
  LandmarkCountHeuristic(const GroundTask& task, CostType cost_type,
                         bool preferred_operators = false, bool reasonable_orderings = true,
                         bool mutex_orderings = false);
  LandmarkCountHeuristic(const GroundTask& task, const LandmarkGraphOptions& graph_options,
                         bool preferred_operators, bool reasonable_orderings = true);
  int compute(const StateView& state, int state_id, std::vector<OperatorId>* preferred) override;
  std::string name() const override { return "lmcount"; }
  bool offers_preferred() const override { return preferred_operators_; }
  void notify_initial_state(const StateView& state, int state_id) override;
  void notify_transition(int parent_id, OperatorId op, const StateView& child,
                         int child_id) override;

  const LandmarkGraph& graph() const { return graph_; }

 private:
  StateWord* past(int state_id);
  // Progresses the statuses in scratch_ (the parent's) to `state`.
  void progress(const StateView& state);
  bool has_past(int state_id) const {
    return state_id < static_cast<int>(has_past_.size()) && has_past_[state_id];
  }

  // Appends the applicable achievers of landmark `lm` (an add effect whose condition holds).
  void add_applicable_achievers(const Landmark& lm, const StateView& state,
                                std::vector<OperatorId>& out) const;

  const GroundTask* task_;
  bool preferred_operators_ = false;
  bool reasonable_orderings_ = true;
  LandmarkGraph graph_;
  int words_ = 0;
  std::vector<StateWord> past_;  // per state id: words_ of past, then words_ of future
  std::vector<char> has_past_;
  std::vector<StateWord> scratch_;
  std::vector<char> holds_;
};

}  // namespace fleetplan::planner
