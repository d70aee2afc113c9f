// The differential check of the planner's two semantics (issue 20).
//
// Search runs on the grounded task (planner/ground_task.h) through planner/search/state_model.h:
// the successor generator, the axiom evaluator and operator application. The validator runs on
// the lifted task (planner/validate): formulas evaluated as written, axioms by a naive stratified
// fixpoint, effects as VAL applies them. Both must define the same transition system. This check
// walks the ground task's state space - a breadth-first prefix and random walks - carrying the
// lifted state alongside, and in every state compares:
// - the facts: every fact of the ground task has the truth of its atom in the lifted state,
//   derived facts included; with a complete grounding (below) every other atom of the lifted
//   state is one of the atoms the grounder evaluated away as constant, and all of those hold;
// - the goal verdict;
// - the applicable actions, as lifted actions with arguments ("(open sd8)"): an operator the
//   successor generator offers must be applicable on the lifted side, and, with a complete
//   grounding, a lifted action must have an operator unless it changes nothing (the grounder
//   drops operators without effects);
// - the successor of every applicable action (and its cost, with action costs).
// A difference is reported with the action, the facts that differ, the state and the path of
// actions that leads to it from the initial state.
//
// A complete grounding keeps every operator the lifted task can apply: ground with
// GroundOptions::remove_irrelevant = false. The planner's own grounding drops operators,
// axioms and facts that cannot help reach the goal; check it with `complete = false`, which
// compares the facts it keeps and the operators it has, and only counts the lifted actions it
// lacks.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "planner/ground_task.h"
#include "planner/lifted_task.h"

namespace fleetplan::planner::check {

struct SemanticCheckOptions {
  int bfs_states = 500;   // states of the breadth-first prefix (0: none)
  int random_walks = 20;  // walks from the initial state
  int walk_length = 50;   // steps per walk (a walk ends early in a state without successors)
  unsigned seed = 1;
  bool complete = true;            // see above
  std::size_t max_reported = 10;   // differences kept in full; all are counted
  double time_limit_s = 0;         // stop exploring after this much wall time (0: no limit)
  double progress_interval_s = 5;  // an info line this often while exploring (0: never)
};

struct SemanticDifference {
  enum class Kind {
    kFact,                  // a basic fact differs (or a constant atom changed)
    kDerivedFact,           // a derived fact differs
    kGoal,                  // the goal verdicts differ
    kOnlyGroundApplicable,  // the successor generator offers an action the lifted task refuses
    kOnlyLiftedApplicable,  // the lifted task can apply an action (with an effect) ground lacks
    kSuccessor,             // the successor states of one action differ
    kCost,                  // the cost of one action differs
  };
  Kind kind = Kind::kFact;
  std::string action;                // "(open sd8)"; empty for a state's own facts and goal
  std::vector<std::string> details;  // "(closed cb1): ground true, lifted false", ...
  std::string state;                 // the basic facts of the ground state, sorted
  std::vector<std::string> path;     // actions from the initial state to the state
};

const char* to_string(SemanticDifference::Kind kind);

struct SemanticCheckReport {
  std::size_t states = 0;            // distinct states compared
  std::size_t transitions = 0;       // successors compared
  std::size_t lifted_noops = 0;      // lifted actions without an operator that change nothing
  std::size_t lifted_unmatched = 0;  // lifted actions without an operator (complete = false)
  std::size_t differences = 0;       // all differences found
  std::vector<SemanticDifference> reported;  // the first max_reported of them
  bool timed_out = false;
  double seconds = 0;

  bool ok() const { return differences == 0; }
  // A summary line, then every reported difference with its path and state.
  std::string format() const;
};

// The task the check compares for a domain/problem pair: the classical task, or for a domain
// with durative actions its snap-action compilation (planner/temporal/temporal_task.h), whose
// snap actions are classical actions (then *temporal, if given, is true). Throws what the
// front ends throw.
LiftedTask load_checked_task(const std::string& domain_file, const std::string& problem_file,
                             bool strict = false, std::vector<Diagnostic>* warnings = nullptr,
                             bool* temporal = nullptr);

// `ground` must be a grounding of `lifted` (planner/ground/grounder.h).
SemanticCheckReport check_semantics(const LiftedTask& lifted, const GroundTask& ground,
                                    const SemanticCheckOptions& options = {});

}  // namespace fleetplan::planner::check
