// The Hungarian (Kuhn-Munkres) method for the assignment problem, as the exact reference of
// the optimal-round policy and of the auction's n * epsilon test.
//
// Shortest augmenting paths with row and column potentials (the O(n^3) form): each row is
// added in turn and a Dijkstra-like sweep over the columns finds the cheapest way to fit it.
// A rectangular matrix is padded to a square one with zero entries - implicitly: the shorter
// side is solved against the longer one, and the padding takes what is left at no cost.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace fleetplan::dispatcher {

struct HungarianResult {
  std::vector<int> column_of_row;  // -1: the row got a padding column (more rows than columns)
  double total = 0;                // optimal total weight over real (row, column) pairs
  int augmentations = 0;
};

// Maximum-weight assignment: every row to a distinct column, maximising the sum of weights.
// weights: rows x columns, finite.
HungarianResult hungarian_maximize(const Eigen::MatrixXd& weights);

// The allocation round's optimum on eq. 9 values: -infinity (not allowed) and values <= 0 are
// never worth assigning, so they weigh 0 and such pairs are dropped from the answer.
// Returns per action (column) the robot (row) or -1, and the optimal total value.
std::vector<int> optimal_round(const Eigen::MatrixXd& values, double* total_value = nullptr,
                               int* augmentations = nullptr);

}  // namespace fleetplan::dispatcher
