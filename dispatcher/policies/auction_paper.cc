// The paper's policy, `auction-paper`: every round is the forward auction of auction_round.h on
// eq. 9 values (docs/allocation.md explains why the default `auction` values time instead).

#include "dispatcher/policies/auction_round.h"
#include "dispatcher/policies/policy.h"

namespace fleetplan::dispatcher {
namespace {

class PaperAuctionPolicy : public Policy {
 public:
  std::string name() const override { return "auction-paper"; }

  RoundAssignment allocate(const RoundProblem& problem) override {
    const Eigen::MatrixXd values = bid_values(problem);
    RoundAssignment answer;
    answer.bidders = count_bidders(values);
    const AuctionRoundResult result = auction_round(values, problem.epsilon);
    answer.robot_of_action = result.robot_of_action;
    answer.iterations = result.bids;
    answer.total_value = assignment_value(values, answer.robot_of_action);
    return answer;
  }

 private:
  static int count_bidders(const Eigen::MatrixXd& values) {
    int bidders = 0;
    for (int i = 0; i < values.rows(); ++i) {
      if ((values.row(i).array() > 0).any()) ++bidders;
    }
    return bidders;
  }
};

}  // namespace

std::unique_ptr<Policy> make_paper_auction_policy() {
  return std::make_unique<PaperAuctionPolicy>();
}

}  // namespace fleetplan::dispatcher
