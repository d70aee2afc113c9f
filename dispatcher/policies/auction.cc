// The default policy, `auction`: every round is a forward auction (auction_round.h, or with
// epsilon-scaling, scaled_auction.h, when the plain one turns into a price war) on the values
// of timed_values.h (minutes of task completion saved), with prospective rows for busy robots
// and deferral rows for actions that are not ready. Only real robots' wins are assignments; a
// prospective robot's or a deferral row's win leaves the action on offer.
#include <algorithm>
#include <vector>

#include "dispatcher/policies/auction_round.h"
#include "dispatcher/policies/scaled_auction.h"
#include "dispatcher/policies/timed_values.h"

namespace fleetplan::dispatcher {
namespace {

class AuctionPolicy : public Policy {
 public:
  explicit AuctionPolicy(const TimedValueOptions& options) : options_(options) {}
  std::string name() const override { return "auction"; }
  bool plans_ahead() const override { return options_.plan_ahead; }
  bool values_time() const override { return true; }
  int candidates_per_action() const override {
    // The simulator's selection needs values strictly falling in start, completion and waiting
    // (a weight of 0, or one so small that rounding loses it, would tie rows it takes as beaten).
    constexpr double kLeast = 1e-3;
    if (!options_.select_rows || !(options_.emergency_weight >= kLeast) || !options_.waiting_cost ||
        !(options_.wait_weight >= kLeast)) {
      return 0;
    }
    return static_cast<int>(options_.candidates_per_action);
  }

  RoundAssignment allocate(const RoundProblem& problem) override {
    timed_values(problem, options_, timed_);
    const TimedValues& timed = timed_;
    double epsilon = problem.epsilon;
    if (options_.epsilon_minutes > 0) epsilon = std::min(epsilon, options_.epsilon_minutes);
    // Only the rows with something to bid on take part (a large fleet's far robots have
    // nothing, and the rows the simulator left out would have had nothing: the auction is the
    // same without them). Column by column, as the matrix is laid out.
    std::vector<char> bids(timed.rows, 0);
    for (int j = 0; j < timed.cols; ++j) {
      const double* column = timed.values().col(j).data();
      for (int i = 0; i < timed.rows; ++i) bids[i] |= column[i] > 0;
    }
    std::vector<int> bidders;
    for (int i = 0; i < timed.rows; ++i) {
      if (bids[i]) bidders.push_back(i);
    }
    const bool all = static_cast<int>(bidders.size()) == timed.rows;
    if (!all) bidding_ = timed.values()(bidders, Eigen::all);
    const Eigen::Ref<const Eigen::MatrixXd> values =
        all ? timed.values() : Eigen::Ref<const Eigen::MatrixXd>(bidding_);
    // The plain forward auction first; a round that turns into a price war (more bids than a
    // few per row and action) is solved again with epsilon-scaling.
    const long long budget = kPlainAuctionBidsPerEntry * (values.rows() + values.cols());
    AuctionRoundResult result = auction_round(values, epsilon, budget);
    if (!result.complete) result = scaled_auction_round(values, epsilon);
    if (!all) {
      for (int& i : result.robot_of_action) {
        if (i >= 0) i = bidders[i];
      }
    }
    const int n = static_cast<int>(problem.robots.size());
    RoundAssignment answer;
    answer.robot_of_action.assign(problem.actions.size(), -1);
    for (int j = 0; j < static_cast<int>(problem.actions.size()); ++j) {
      const int i = result.robot_of_action[j];
      if (i >= 0 && i < n && !problem.robots[i].prospective) answer.robot_of_action[j] = i;
      if (i >= n) answer.wake_at = std::min(answer.wake_at, timed.wake[i - n]);  // put off
    }
    for (int i = 0; i < n; ++i) answer.bidders += !problem.robots[i].prospective && bids[i];
    answer.iterations = result.bids;
    answer.total_value = assignment_value(timed.values(), answer.robot_of_action);
    return answer;
  }

 private:
  TimedValueOptions options_;
  TimedValues timed_;  // its storage is reused from round to round
  Eigen::MatrixXd bidding_;  // the rows of timed_'s values with something to bid on
};

}  // namespace

std::unique_ptr<Policy> make_auction_policy(const TimedValueOptions& options) {
  return std::make_unique<AuctionPolicy>(options);
}

std::unique_ptr<Policy> make_auction_policy() {
  return make_auction_policy(TimedValueOptions{});
}

}  // namespace fleetplan::dispatcher
