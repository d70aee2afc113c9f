// The rows of a round worth valuing, for a policy that values each action by its best `keep`
// rows only (Policy::candidates_per_action; the estimates call it, estimates.h).
//
// A plain row - no held work, and it may bid on anything: a robot free now, or a busy robot's
// prospective row - is valued by its times alone, v = -f(C) - wait_weight * waiting, with f
// rising in the start S and the completion C (policies/timed_values.h). So on one action, of
// two plain rows
// - both arriving once it is ready (no waiting): the one that starts and finishes sooner is
//   worth more;
// - both arriving before it is ready (S is its ready time): the one that waits less and
//   finishes no later is worth more.
// A row that `keep` plain rows beat so cannot be among the action's best, and is not listed
// for it. Listed are the others, in order: rows with held work (or absurd times), rows not
// beaten so, and the early rows the policy's deferral row may stand on (of the robots free now
// that arrive early, the first in order finishing soonest among those that could leave later
// than some moment - for every such moment). Beaten means by a margin, so that rounding never
// makes a tie of it. The round's answer is then the one all rows give.
//
// Off a road map the plain mobile rows are found from a grid of their positions, nearest cells
// first, until every row farther away is beaten for sure (its straight-line travel at the
// fleet's top speed is a bound): a round of a large fleet costs what the few robots near each
// action cost, not the whole fleet. On a road map every row is looked at (travel is the
// graph's).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "dispatcher/model/geometry.h"

namespace fleetplan::dispatcher::sim_detail {

struct SelectionRow {
  Point from;          // where its trip to an action starts
  double leave = 0;    // when it can set off (after a road map trip it must finish)
  double free_at = 0;  // Candidate::free_at (the deferral's moment to leave counts from it)
  double speed = 0;    // 0: a fixed robot (no travel)
  bool plain = false;
  bool prospective = false;
};

struct SelectionAction {
  Point at;
  double ready = 0;
  double duration = 0;  // of its binding group
  double distance = 0;  // travelled within its binding group
  double tail = 0;
};

// From the start of an action until a robot at `speed` (0: fixed) has done its binding group:
// the group's work and its travel. The one formula of the estimates and of the selection, so
// that their times agree to the last bit.
inline double group_span(double duration, double distance, double speed) {
  return duration + (speed > 0 ? distance / speed : 0);
}

// Travel minutes of row i to action j (the road map's); null: the straight line at the row's
// speed.
using RowTravel = std::function<double(int row, int action)>;

// Per action, the rows to value it for (suitability > 0 only), in increasing order.
std::vector<std::vector<int>> select_rows(const std::vector<SelectionRow>& rows,
                                          const std::vector<SelectionAction>& actions,
                                          const Eigen::MatrixXd& suitability, int keep,
                                          const RowTravel& road_travel);

}  // namespace fleetplan::dispatcher::sim_detail
