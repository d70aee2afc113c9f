#include "dispatcher/policies/scaled_auction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fleetplan::dispatcher {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();
constexpr double kFirstPhase = 4;  // the first epsilon: the largest value / this
constexpr double kShrink = 6;      // epsilon / this per phase

struct Offer {
  int action;
  double value;
};

// The embedded square problem (see the header). Persons: robots 0..n-1, then the unfilled
// person of action j at n + j. Objects: actions 0..m-1, then robot i's idle object at m + i.
class ScaledAuction {
 public:
  ScaledAuction(const Eigen::Ref<const Eigen::MatrixXd>& values, double epsilon)
      : n_(static_cast<int>(values.rows())),
        m_(static_cast<int>(values.cols())),
        target_(epsilon),
        offers_(n_),
        prices_(static_cast<std::size_t>(n_ + m_), 0.0) {
    double largest = 0;
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < m_; ++j) {
        const double v = values(i, j);
        if (v > 0 && std::isfinite(v)) {
          offers_[i].push_back(Offer{j, v});
          largest = std::max(largest, v);
        }
      }
      std::sort(offers_[i].begin(), offers_[i].end(), [](const Offer& a, const Offer& b) {
        return a.value > b.value || (a.value == b.value && a.action < b.action);
      });
    }
    largest_ = largest;
    for (int i = 0; i < n_; ++i) idle_.emplace(0.0, m_ + i);
  }

  AuctionRoundResult solve() {
    AuctionRoundResult result;
    double epsilon = std::max(target_, largest_ / kFirstPhase);
    while (true) {
      phase(epsilon, result);
      ++result.iterations;
      if (epsilon <= target_) break;
      epsilon = std::max(target_, epsilon / kShrink);
    }
    result.robot_of_action.assign(m_, -1);
    result.action_of_robot.assign(n_, -1);
    for (int j = 0; j < m_; ++j) {
      if (owner_[j] >= 0 && owner_[j] < n_) {
        result.robot_of_action[j] = owner_[j];
        result.action_of_robot[owner_[j]] = j;
      }
    }
    result.prices = Eigen::Map<const Eigen::VectorXd>(prices_.data(), m_);
    return result;
  }

 private:
  void set_price(int object, double price) {
    if (object >= m_) {
      idle_.erase({prices_[object], object});
      idle_.emplace(price, object);
    }
    prices_[object] = price;
  }

  // One phase: everybody free, prices as left; Gauss-Seidel bidding until all are assigned.
  void phase(double epsilon, AuctionRoundResult& result) {
    owner_.assign(static_cast<std::size_t>(n_ + m_), -1);
    object_of_.assign(static_cast<std::size_t>(n_ + m_), -1);
    std::vector<int> free_persons;
    for (int p = n_ + m_ - 1; p >= 0; --p) free_persons.push_back(p);
    while (!free_persons.empty()) {
      const int person = free_persons.back();
      free_persons.pop_back();
      double best = kNone, second = kNone;
      int best_object = -1;
      const auto consider = [&](int object, double net) {
        if (net > best || (net == best && object < best_object)) {
          second = best;
          best = net;
          best_object = object;
        } else if (net > second) {
          second = net;
        }
      };
      if (person < n_) {
        consider(m_ + person, -prices_[m_ + person]);  // stay idle
        for (const Offer& offer : offers_[person]) {
          // Prices are >= 0: a value no more than the second best cannot change the bid.
          if (offer.value <= second) break;
          consider(offer.action, offer.value - prices_[offer.action]);
        }
      } else {
        const int action = person - n_;
        consider(action, -prices_[action]);  // the action stays unfilled
        auto it = idle_.begin();
        for (int k = 0; k < 2 && it != idle_.end(); ++k, ++it) consider(it->second, -it->first);
      }
      if (second == kNone) second = best;  // a single option: the smallest raise
      set_price(best_object, prices_[best_object] + (best - second) + epsilon);
      ++result.bids;
      const int previous = owner_[best_object];
      if (previous >= 0) {
        object_of_[previous] = -1;
        free_persons.push_back(previous);
      }
      owner_[best_object] = person;
      object_of_[person] = best_object;
    }
  }

  int n_;
  int m_;
  double target_;
  double largest_ = 0;
  std::vector<std::vector<Offer>> offers_;
  std::vector<double> prices_;
  std::set<std::pair<double, int>> idle_;  // idle objects by price
  std::vector<int> owner_;                 // per object: its person, or -1
  std::vector<int> object_of_;             // per person: its object, or -1
};

}  // namespace

AuctionRoundResult scaled_auction_round(const Eigen::Ref<const Eigen::MatrixXd>& values,
                                        double epsilon) {
  if (!(epsilon > 0)) throw std::invalid_argument("scaled_auction_round: epsilon must be positive");
  return ScaledAuction(values, epsilon).solve();
}

}  // namespace fleetplan::dispatcher
