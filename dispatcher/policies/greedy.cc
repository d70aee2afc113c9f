// The paper's baseline (algorithm 2): actions in release order, each to the nearest capable
// robot that holds no action at all. A robot that holds an action - even one it merely waits
// for - is locked, and it is free again only when it has finished everything it holds. Greedy
// ignores priorities and values: no preemption, no bidding, no positive-value rule.
#include <limits>

#include "dispatcher/policies/policy.h"

namespace fleetplan::dispatcher {
namespace {

class GreedyPolicy : public Policy {
 public:
  std::string name() const override { return "greedy"; }
  bool considers(const Candidate& robot, bool) const override { return !robot.holds_any; }

  RoundAssignment allocate(const RoundProblem& problem) override {
    const int n = static_cast<int>(problem.robots.size());
    const int m = static_cast<int>(problem.actions.size());
    RoundAssignment answer;
    answer.robot_of_action.assign(m, -1);
    std::vector<bool> taken(n, false);
    for (int i = 0; i < n; ++i) {
      if (!problem.robots[i].holds_any) ++answer.bidders;
    }
    for (int j = 0; j < m; ++j) {
      int nearest = -1;
      double nearest_distance = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) {
        if (taken[i] || problem.robots[i].holds_any || problem.suitability(i, j) <= 0) continue;
        if (problem.distance(i, j) < nearest_distance) {  // ties: the lower index
          nearest = i;
          nearest_distance = problem.distance(i, j);
        }
      }
      ++answer.iterations;
      if (nearest < 0) continue;
      answer.robot_of_action[j] = nearest;
      taken[nearest] = true;
      answer.total_value += problem.suitability(nearest, j) * problem.actions[j].price_base *
                                problem.actions[j].priority -
                            nearest_distance;
    }
    return answer;
  }
};

}  // namespace

std::unique_ptr<Policy> make_greedy_policy() {
  return std::make_unique<GreedyPolicy>();
}

}  // namespace fleetplan::dispatcher
