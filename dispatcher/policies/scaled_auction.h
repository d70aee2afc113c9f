// The default auction's round solver: Bertsekas' forward auction with epsilon-scaling.
//
// The same assignment problem as auction_round.h - rows (robots) and columns (actions), each
// used at most once, a row may stay out (worth 0), maximise the sum of the values - but solved
// in phases of shrinking epsilon, each starting from the prices the last one left. On rounds
// where every robot values every action (the default auction's time values are of that kind:
// every allowed pair is worth taking), the single-phase auction fights long price wars, raising
// a contested price by little more than epsilon at a time; a first phase with a large epsilon
// settles the prices roughly, and the later ones only refine them.
//
// Keeping prices between phases is sound only when every person and every object ends
// assigned (a forward auction from arbitrary prices needs that for its optimality). The problem
// is therefore embedded in a square one: one "unfilled" person per action (worth 0 on its
// action) and one "idle" object per robot (worth 0 to its robot), and every unfilled person may
// take any idle object (worth 0) - so a perfect assignment always exists, and its value is
// that of the real pairs in it. The dense block of unfilled-idle pairs is never stored: an
// unfilled person looks only at the two cheapest idle objects.
//
// Each phase is the Gauss-Seidel form (one free person bids at a time, with the increment
// best - second + epsilon of eq. 12); it ends with every person assigned and
// epsilon-complementary slackness, so the result is within (robots + actions) * epsilon of the
// optimum. Epsilon starts at the largest value / 4 and shrinks by 6 per phase to the target.
#pragma once

#include <Eigen/Core>

#include "dispatcher/policies/auction_round.h"

namespace fleetplan::dispatcher {

// values: robots x actions, v_ij; -infinity where robot i may not take action j (pairs with
// v_ij <= 0 are never worth taking and are left out too). epsilon > 0: the last phase's.
// AuctionRoundResult::iterations counts the phases.
AuctionRoundResult scaled_auction_round(const Eigen::Ref<const Eigen::MatrixXd>& values,
                                        double epsilon);

}  // namespace fleetplan::dispatcher
