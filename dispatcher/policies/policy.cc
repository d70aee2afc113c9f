#include "dispatcher/policies/policy.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fleetplan::dispatcher {

Eigen::MatrixXd bid_values(const RoundProblem& problem) {
  const int n = static_cast<int>(problem.robots.size());
  const int m = static_cast<int>(problem.actions.size());
  Eigen::MatrixXd values(n, m);
  values.setConstant(-std::numeric_limits<double>::infinity());
  for (int i = 0; i < n; ++i) {
    const Availability a = problem.robots[i].availability;
    if (a == Availability::kInEmergency) continue;
    for (int j = 0; j < m; ++j) {
      const OfferedAction& action = problem.actions[j];
      if (a == Availability::kInNormal && !action.emergency) continue;
      const double c = problem.suitability(i, j);
      if (c <= 0) continue;
      values(i, j) = c * action.price_base * action.priority - problem.distance(i, j);
    }
  }
  // The last round of a quiet fleet (nothing would follow it): eq. 9 would leave an action
  // nobody values positively undone for good while a capable robot idles. There every allowed
  // pair is shifted by one constant so that the least valued is worth 1: the order of the
  // values is eq. 9's, and nothing changes in any round that has a next one.
  if (!problem.may_defer) {
    double lowest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < m; ++j) {
        if (std::isfinite(values(i, j))) lowest = std::min(lowest, values(i, j));
      }
    }
    if (lowest <= 0 && std::isfinite(lowest)) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < m; ++j) {
          if (std::isfinite(values(i, j))) values(i, j) += 1 - lowest;
        }
      }
    }
  }
  return values;
}

bool Policy::considers(const Candidate& robot, bool emergency_offered) const {
  return robot.availability == Availability::kAvailable ||
         (robot.availability == Availability::kInNormal && emergency_offered);
}

double assignment_value(const Eigen::Ref<const Eigen::MatrixXd>& values,
                        const std::vector<int>& robot_of_action) {
  double total = 0;
  for (int j = 0; j < static_cast<int>(robot_of_action.size()); ++j) {
    if (robot_of_action[j] >= 0) total += values(robot_of_action[j], j);
  }
  return total;
}

std::unique_ptr<Policy> make_policy(const std::string& name) {
  if (name == "auction") return make_auction_policy();
  if (name == "auction-paper") return make_paper_auction_policy();
  if (name == "greedy") return make_greedy_policy();
  if (name == "optimal-round") return make_optimal_round_policy();
  throw std::invalid_argument(
      fmt::format("unknown policy '{}' (known: {})", name, fmt::join(policy_names(), ", ")));
}

std::vector<std::string> policy_names() {
  return {"auction", "auction-paper", "greedy", "optimal-round"};
}

}  // namespace fleetplan::dispatcher
