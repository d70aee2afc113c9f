// The search state of the temporal planner and its one transition (see temporal_search.h).
//
// A node carries the facts, the open durative actions, the happenings so far as an STN, and for
// POPF's partial order, per fact the happening that last changed it and those that read it
// since: a new happening is ordered (epsilon later) only after the ones it interacts with.
#pragma once

#include <memory>
#include <unordered_set>
#include <utility>
#include <vector>

#include "planner/heuristics/state_view.h"
#include "planner/temporal/stn.h"
#include "planner/temporal/temporal_plan.h"
#include "planner/temporal/temporal_task.h"

namespace fleetplan::planner::temporal {

using Kind = GroundTemporalTask::Kind;

struct Happening {
  Kind kind = Kind::kInstant;
  int index = -1;       // durative action, operator, or timed literal
  int node = -1;        // in the STN
  int start_node = -1;  // for an end: its start's node
};

struct SearchNode {
  std::vector<StateWord> state;
  int next_til = 0;
  SimpleTemporalNetwork stn;
  std::vector<Happening> happenings;
  std::vector<std::pair<int, int>> open;  // (durative action, STN node of its start)
  // Per fact: the STN node of the happening that last changed it (0: the initial state), and
  // the nodes of the happenings that read it since.
  std::vector<int> last_writer;
  std::vector<std::vector<int>> readers;
  std::vector<OperatorId> helpful;  // sorted: operators the relaxed plan starts with
  bool reached_by_helpful = false;
  bool expanded = false;
  int h = 0;
};

struct WordsHash {
  std::size_t operator()(const std::vector<StateWord>& words) const {
    std::size_t h = words.size();
    for (StateWord w : words) h = (h ^ static_cast<std::size_t>(w)) * 0x100000001b3ULL + (h >> 7);
    return h;
  }
};

using SeenSet = std::unordered_set<std::vector<StateWord>, WordsHash>;

// The duplicate-detection key: the facts and the index of the next timed literal.
std::vector<StateWord> key_of(const SearchNode& node);

struct SuccessorStatistics {
  std::size_t duplicates = 0, inconsistent = 0;
};

// The initial state: no happening yet.
std::unique_ptr<SearchNode> make_root(const GroundTemporalTask& task);

// The node after one more happening - starting durative action `index` (kStart), ending open
// action `index` (kEnd), instantaneous operator `index` (kInstant) or timed literal `index` -
// whose condition the caller checked. nullptr when an over-all invariant breaks, the state is
// in `seen`, or the STN becomes inconsistent.
std::unique_ptr<SearchNode> apply_happening(const GroundTemporalTask& task,
                                            const SearchNode& parent, Kind kind, int index,
                                            double epsilon, const SeenSet& seen,
                                            SuccessorStatistics& stats);

// A lower bound on the makespan of any plan through `node`.
double makespan_bound(const GroundTemporalTask& task, const SearchNode& node);

// The node's happenings as a plan, at the STN's earliest times.
TemporalPlan extract_plan(const GroundTemporalTask& task, const SearchNode& node);

}  // namespace fleetplan::planner::temporal
