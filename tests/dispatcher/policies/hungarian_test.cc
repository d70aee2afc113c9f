#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "dispatcher/policies/hungarian.h"

namespace fleetplan::dispatcher {
namespace {

// The best total over all ways of giving each row a distinct column (or, when rows outnumber
// columns, each column a distinct row), by enumeration.
double brute_force(const Eigen::MatrixXd& w) {
  const int rows = static_cast<int>(w.rows());
  const int cols = static_cast<int>(w.cols());
  const int n = std::max(rows, cols);
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  double best = -std::numeric_limits<double>::infinity();
  do {
    double total = 0;
    for (int r = 0; r < rows; ++r) {
      if (perm[r] < cols) total += w(r, perm[r]);
    }
    best = std::max(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(HungarianTest, HandMadeSquare) {
  Eigen::MatrixXd w(3, 3);
  w << 7, 5, 1,  //
      6, 2, 4,   //
      1, 8, 3;
  // 7 + 4 + 8 = 19 is the best (row 0 -> col 0, row 1 -> col 2, row 2 -> col 1).
  const HungarianResult result = hungarian_maximize(w);
  EXPECT_DOUBLE_EQ(result.total, 19.0);
  EXPECT_EQ(result.column_of_row, (std::vector<int>{0, 2, 1}));
}

TEST(HungarianTest, MatchesBruteForceOnRandomRectangles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-5, 20);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + trial % 6;
    const int cols = 1 + (trial / 6) % 6;
    Eigen::MatrixXd w(rows, cols);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) w(r, c) = value(rng);
    const HungarianResult result = hungarian_maximize(w);
    EXPECT_NEAR(result.total, brute_force(w), 1e-9) << rows << "x" << cols;
    std::vector<int> seen;
    for (int c : result.column_of_row) {
      if (c >= 0) seen.push_back(c);
    }
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(std::adjacent_find(seen.begin(), seen.end()), seen.end()) << "column used twice";
  }
}

TEST(OptimalRoundTest, DropsPairsNotWorthAssigning) {
  constexpr double kNo = -std::numeric_limits<double>::infinity();
  Eigen::MatrixXd v(2, 3);
  v << 5, kNo, -1,  //
      kNo, -2, kNo;
  double total = 0;
  const std::vector<int> robot_of_action = optimal_round(v, &total);
  EXPECT_EQ(robot_of_action, (std::vector<int>{0, -1, -1}));
  EXPECT_DOUBLE_EQ(total, 5.0);
}

}  // namespace
}  // namespace fleetplan::dispatcher
