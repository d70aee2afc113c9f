#include "dispatcher/policies/scaled_auction.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

// The idle objects ordered by (price, object): the two cheapest are read at every bid of an
// unfilled person, and a price rises at every bid on an idle object. A binary heap that knows
// where each object is: std::set did the same with a node allocation and two searches per rise,
// and Boost.Heap's mutable heaps give their top only, not the second.
class IdleHeap {
 public:
  // Objects first .. first + count - 1, all at price 0: in index order they are a heap.
  IdleHeap(int first, int count) : first_(first), heap_(count), where_(count) {
    for (int k = 0; k < count; ++k) {
      heap_[k] = first + k;
      where_[k] = k;
    }
  }

  // The object's price changed (prices[object] holds the new one).
  void changed(int object, const std::vector<double>& prices) {
    const int at = where_[object - first_];
    if (!sift_up(at, prices)) sift_down(at, prices);
  }

  // The cheapest, then the second cheapest (if there are two).
  template <class Consider>
  void cheapest_two(const std::vector<double>& prices, Consider consider) const {
    const int size = static_cast<int>(heap_.size());
    if (size == 0) return;
    consider(heap_[0], prices[heap_[0]]);
    if (size == 1) return;
    const int second = size == 2 || less(heap_[1], heap_[2], prices) ? heap_[1] : heap_[2];
    consider(second, prices[second]);
  }

 private:
  static bool less(int a, int b, const std::vector<double>& prices) {
    return prices[a] < prices[b] || (prices[a] == prices[b] && a < b);
  }
  void place(int at, int object) {
    heap_[at] = object;
    where_[object - first_] = at;
  }
  bool sift_up(int at, const std::vector<double>& prices) {
    const int object = heap_[at];
    const int start = at;
    while (at > 0 && less(object, heap_[(at - 1) / 2], prices)) {
      place(at, heap_[(at - 1) / 2]);
      at = (at - 1) / 2;
    }
    place(at, object);
    return at != start;
  }
  void sift_down(int at, const std::vector<double>& prices) {
    const int object = heap_[at];
    const int size = static_cast<int>(heap_.size());
    while (true) {
      int child = 2 * at + 1;
      if (child >= size) break;
      if (child + 1 < size && less(heap_[child + 1], heap_[child], prices)) ++child;
      if (!less(heap_[child], object, prices)) break;
      place(at, heap_[child]);
      at = child;
    }
    place(at, object);
  }

  int first_;
  std::vector<int> heap_;   // objects
  std::vector<int> where_;  // per object - first_: its place in heap_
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
        prices_(static_cast<std::size_t>(n_ + m_), 0.0),
        idle_(m_, n_) {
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
    prices_[object] = price;
    if (object >= m_) idle_.changed(object, prices_);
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
        idle_.cheapest_two(prices_, [&](int object, double price) { consider(object, -price); });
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
  IdleHeap idle_;               // idle objects by price
  std::vector<int> owner_;      // per object: its person, or -1
  std::vector<int> object_of_;  // per person: its object, or -1
};

}  // namespace

AuctionRoundResult scaled_auction_round(const Eigen::Ref<const Eigen::MatrixXd>& values,
                                        double epsilon) {
  if (!(epsilon > 0)) throw std::invalid_argument("scaled_auction_round: epsilon must be positive");
  return ScaledAuction(values, epsilon).solve();
}

}  // namespace fleetplan::dispatcher
