#include "dispatcher/policies/auction_round.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fleetplan::dispatcher {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// Prices never fall below 0, so only pairs with v_ij > 0 can ever have a positive net value:
// each robot scans just those (on a large map, the actions within its reach of value).
struct Offer {
  int action;
  double value;
};
// Every robot's offers in one array: robot i's are [first[i], first[i + 1]).
struct Offers {
  std::vector<int> first;
  std::vector<Offer> all;
  int robots() const { return static_cast<int>(first.size()) - 1; }
  bool empty(int i) const { return first[i] == first[i + 1]; }
  Offer* begin(int i) { return all.data() + first[i]; }
  const Offer* begin(int i) const { return all.data() + first[i]; }
  int size(int i) const { return first[i + 1] - first[i]; }
};

// How many of a robot's best offers are kept sorted: bids rarely look further.
constexpr int kSorted = 32;

// The auction from an empty assignment at the given prices (algorithm 1, Jacobi form).
void run_phase(const Offers& offers, double epsilon, long long max_bids,
               AuctionRoundResult& result) {
  const int n = offers.robots();
  const int m = static_cast<int>(result.prices.size());
  Eigen::VectorXd& prices = result.prices;
  result.robot_of_action.assign(m, -1);
  result.action_of_robot.assign(n, -1);
  std::vector<int> free_robots;
  for (int i = 0; i < n; ++i) {
    if (!offers.empty(i)) free_robots.push_back(i);
  }
  std::vector<double> best_bid(m, kNone);
  std::vector<int> best_bidder(m, -1);
  std::vector<int> touched;
  std::vector<int> still_free;
  std::vector<char> won(n, 0);

  while (!free_robots.empty()) {
    if (max_bids >= 0 && result.bids > max_bids) {
      result.complete = false;
      return;
    }
    ++result.iterations;
    touched.clear();
    still_free.clear();
    for (int i : free_robots) {
      double best = kNone;
      double second = kNone;
      int best_j = -1;
      // offers[i] starts with its kSorted best values in descending order (see below): once a
      // value is no more than max(second, 0), no action after it can change the bid (prices
      // are >= 0, so net <= value), and the scan stops.
      const Offer* list = offers.begin(i);
      const int size = offers.size(i);
      const int sorted = std::min<int>(kSorted, size);
      for (int k = 0; k < size; ++k) {
        const double limit = std::max(second, 0.0);
        if ((k < sorted && list[k].value <= limit) ||
            (k == sorted && list[sorted - 1].value <= limit)) {
          break;
        }
        const double net = list[k].value - prices[list[k].action];
        if (net > best || (net == best && list[k].action < best_j)) {
          second = best;
          best = net;
          best_j = list[k].action;
        } else if (net > second) {
          second = net;
        }
      }
      if (best_j < 0 || !(best > 0)) continue;  // nothing worth more than staying out: done
      second = std::max(second, 0.0);
      const double bid = prices[best_j] + (best - second) + epsilon;  // eqs. 10 and 12
      ++result.bids;
      if (best_bidder[best_j] < 0) touched.push_back(best_j);
      if (bid > best_bid[best_j]) {  // ties keep the lower robot index (robots bid in order)
        best_bid[best_j] = bid;
        best_bidder[best_j] = i;
      }
      still_free.push_back(i);
    }
    if (touched.empty()) break;
    // Winners: each action that received bids goes to its highest bidder.
    for (int j : touched) {
      const int winner = best_bidder[j];
      const int previous = result.robot_of_action[j];
      if (previous >= 0) {
        result.action_of_robot[previous] = -1;
        still_free.push_back(previous);
      }
      result.robot_of_action[j] = winner;
      result.action_of_robot[winner] = j;
      won[winner] = 1;
      prices[j] = best_bid[j];
      best_bid[j] = kNone;
      best_bidder[j] = -1;
    }
    free_robots.clear();
    for (int i : still_free) {
      if (!won[i]) free_robots.push_back(i);
      won[i] = 0;
    }
    for (int j : touched) won[result.robot_of_action[j]] = 0;
    std::sort(free_robots.begin(), free_robots.end());
  }
}

}  // namespace

AuctionRoundResult auction_round(const Eigen::Ref<const Eigen::MatrixXd>& values, double epsilon,
                                 long long max_bids) {
  if (!(epsilon > 0)) throw std::invalid_argument("auction_round: epsilon must be positive");
  const int n = static_cast<int>(values.rows());
  const int m = static_cast<int>(values.cols());
  // The positive values, column by column as they are laid out, into each robot's offers.
  Offers offers;
  offers.first.assign(n + 1, 0);
  for (int j = 0; j < m; ++j) {
    const double* column = values.col(j).data();
    for (int i = 0; i < n; ++i) offers.first[i + 1] += column[i] > 0;
  }
  for (int i = 0; i < n; ++i) offers.first[i + 1] += offers.first[i];
  offers.all.resize(offers.first[n]);
  std::vector<int> fill(offers.first.begin(), offers.first.end() - 1);
  for (int j = 0; j < m; ++j) {  // each robot's in increasing action order
    const double* column = values.col(j).data();
    for (int i = 0; i < n; ++i) {
      if (column[i] > 0) offers.all[fill[i]++] = Offer{j, column[i]};
    }
  }
  const auto by_value = [](const Offer& a, const Offer& b) {
    return a.value > b.value || (a.value == b.value && a.action < b.action);
  };
  for (int i = 0; i < n; ++i) {
    const int sorted = std::min<int>(kSorted, offers.size(i));
    if (sorted == 0) continue;
    Offer* list = offers.begin(i);
    std::nth_element(list, list + (sorted - 1), list + offers.size(i), by_value);
    std::sort(list, list + sorted, by_value);
  }
  AuctionRoundResult result;
  result.prices = Eigen::VectorXd::Zero(m);
  run_phase(offers, epsilon, max_bids, result);
  return result;
}

}  // namespace fleetplan::dispatcher
