#include "dispatcher/policies/hungarian.h"

#include <algorithm>
#include <limits>

namespace fleetplan::dispatcher {

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// rows <= cols. Minimises the cost of giving every row its own column: the rectangular form of
// shortest augmenting paths, which is padding the matrix with zero rows without paying for them
// (a zero row takes whichever column is left, at no cost). Returns column_of_row.
std::vector<int> solve_wide(const RowMajor& cost, int* augmentations) {
  const int n = static_cast<int>(cost.rows());
  const int m = static_cast<int>(cost.cols());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // 1-based columns; column 0 is the virtual start of each augmenting path.
  std::vector<double> u(n + 1, 0), v(m + 1, 0), min_slack(m + 1);
  std::vector<int> row_of_col(m + 1, 0), way(m + 1, 0);
  std::vector<char> used(m + 1);
  for (int row = 1; row <= n; ++row) {
    row_of_col[0] = row;
    int col0 = 0;
    std::fill(min_slack.begin(), min_slack.end(), kInf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[col0] = 1;
      const int r = row_of_col[col0];
      const double* cost_row = cost.row(r - 1).data();
      double delta = kInf;
      int col1 = 0;
      for (int c = 1; c <= m; ++c) {
        if (used[c]) continue;
        const double slack = cost_row[c - 1] - u[r] - v[c];
        if (slack < min_slack[c]) {
          min_slack[c] = slack;
          way[c] = col0;
        }
        if (min_slack[c] < delta) {
          delta = min_slack[c];
          col1 = c;
        }
      }
      for (int c = 0; c <= m; ++c) {
        if (used[c]) {
          u[row_of_col[c]] += delta;
          v[c] -= delta;
        } else {
          min_slack[c] -= delta;
        }
      }
      col0 = col1;
    } while (row_of_col[col0] != 0);
    do {  // flip the augmenting path
      const int col1 = way[col0];
      row_of_col[col0] = row_of_col[col1];
      col0 = col1;
    } while (col0 != 0);
    ++*augmentations;
  }
  std::vector<int> column_of_row(n, -1);
  for (int c = 1; c <= m; ++c) {
    if (row_of_col[c] > 0) column_of_row[row_of_col[c] - 1] = c - 1;
  }
  return column_of_row;
}

}  // namespace

HungarianResult hungarian_maximize(const Eigen::MatrixXd& weights) {
  const int rows = static_cast<int>(weights.rows());
  const int cols = static_cast<int>(weights.cols());
  HungarianResult result;
  result.column_of_row.assign(rows, -1);
  if (rows == 0 || cols == 0) return result;
  // Maximise weight = minimise -weight; solve with the shorter side as rows.
  if (rows <= cols) {
    const RowMajor cost = -weights;
    result.column_of_row = solve_wide(cost, &result.augmentations);
  } else {
    const RowMajor cost = -weights.transpose();
    const std::vector<int> row_of_column = solve_wide(cost, &result.augmentations);
    for (int c = 0; c < cols; ++c) result.column_of_row[row_of_column[c]] = c;
  }
  for (int r = 0; r < rows; ++r) {
    if (result.column_of_row[r] >= 0) result.total += weights(r, result.column_of_row[r]);
  }
  return result;
}

std::vector<int> optimal_round(const Eigen::MatrixXd& values, double* total_value,
                               int* augmentations) {
  const Eigen::MatrixXd weights =
      values.unaryExpr([](double v) { return v > 0 ? v : 0.0; });  // -inf > 0 is false
  const HungarianResult solved = hungarian_maximize(weights);
  std::vector<int> robot_of_action(values.cols(), -1);
  double total = 0;
  for (int i = 0; i < static_cast<int>(values.rows()); ++i) {
    const int j = solved.column_of_row[i];
    if (j >= 0 && values(i, j) > 0) {
      robot_of_action[j] = i;
      total += values(i, j);
    }
  }
  if (total_value) *total_value = total;
  if (augmentations) *augmentations = solved.augmentations;
  return robot_of_action;
}

}  // namespace fleetplan::dispatcher
