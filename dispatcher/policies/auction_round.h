// One round of the paper's auction (section 5.3-5.4, algorithm 1): Bertsekas' forward auction.
//
// Robots (rows) bid for actions (columns). Every robot that holds nothing in this round looks
// at its net values v_ij - price_j, bids for the best one and raises its price by
// r_i = best - second_best + epsilon (eq. 12); then every action that received bids goes to its
// highest bidder (ties: the lower robot index), whose previous holder is free to bid again
// (algorithm 1 is this Jacobi form: all free robots bid, then winners are decided).
//
// Decisions the paper leaves open, needed for rectangular rounds to terminate and for the
// n * epsilon guarantee to hold:
// - a robot bids only while its best net value is positive; staying out is an option worth 0,
//   so second_best is max(second best net value, 0) - with one action left, the bid is then
//   the whole net value plus epsilon, not infinite;
// - prices only rise and a robot's net values only fall, so a robot that has nothing positive
//   left never bids again in the round.
// Then at the end every action with a positive price is held, free robots have no positive
// net value, and the held pairs satisfy epsilon-complementary slackness: the total value is
// within n * epsilon of the optimal assignment (n = robots), whatever the shape.
//
// Speed: a robot only ever looks at actions it values positively, kept with its best few in
// descending order; a scan stops at the first value that cannot beat the second-best net value
// found so far (prices are never negative), which on large rounds is a handful of entries.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace fleetplan::dispatcher {

struct AuctionRoundResult {
  std::vector<int> robot_of_action;  // -1: unassigned
  std::vector<int> action_of_robot;  // -1: unassigned
  Eigen::VectorXd prices;
  int bids = 0;
  int iterations = 0;  // Jacobi iterations (all free robots bid once)
  bool complete = true;  // false: stopped at max_bids, the assignment is not a solution
};

// values: robots x actions, v_ij; -infinity where robot i may not bid on action j.
// epsilon > 0. max_bids >= 0: give up after that many bids (complete = false) - the default
// auction tries this single phase first and solves with epsilon-scaling (scaled_auction.h) the
// rounds that turn into price wars.
AuctionRoundResult auction_round(const Eigen::Ref<const Eigen::MatrixXd>& values, double epsilon,
                                 long long max_bids = -1);

}  // namespace fleetplan::dispatcher
