// Reference policy: every round solved exactly (Hungarian method, hungarian.h) on the same
// eq. 9 values and bidder rules as the auction, so the two differ only in how a round is solved.
#include "dispatcher/policies/hungarian.h"
#include "dispatcher/policies/policy.h"

namespace fleetplan::dispatcher {
namespace {

class OptimalRoundPolicy : public Policy {
 public:
  std::string name() const override { return "optimal-round"; }

  RoundAssignment allocate(const RoundProblem& problem) override {
    const Eigen::MatrixXd values = bid_values(problem);
    RoundAssignment answer;
    for (int i = 0; i < values.rows(); ++i) {
      if ((values.row(i).array() > 0).any()) ++answer.bidders;
    }
    answer.robot_of_action = optimal_round(values, &answer.total_value, &answer.iterations);
    return answer;
  }
};

}  // namespace

std::unique_ptr<Policy> make_optimal_round_policy() {
  return std::make_unique<OptimalRoundPolicy>();
}

}  // namespace fleetplan::dispatcher
