// The monotone bucket queue of the relaxed explorations: order, ties, the heap above the bucket
// limit, and clear() after an exploration that stopped early.
#include "planner/heuristics/bucket_queue.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace fleetplan::planner {
namespace {

std::vector<std::pair<int, int>> drain(BucketQueue& q) {
  std::vector<std::pair<int, int>> out;
  int cost = 0, value = 0;
  while (q.pop(cost, value)) out.emplace_back(cost, value);
  return out;
}

TEST(BucketQueue, PopsByCostLastInFirstOutWithinACost) {
  BucketQueue q;
  q.push(2, 20);
  q.push(0, 1);
  q.push(0, 2);
  q.push(1, 10);
  EXPECT_EQ(q.size(), 4U);
  EXPECT_EQ(drain(q), (std::vector<std::pair<int, int>>{{0, 2}, {0, 1}, {1, 10}, {2, 20}}));
  EXPECT_TRUE(q.empty());
}

TEST(BucketQueue, PushesDuringPopsStayMonotone) {
  BucketQueue q;
  q.push(0, 0);
  int cost = 0, value = 0;
  ASSERT_TRUE(q.pop(cost, value));
  q.push(0, 5);  // same cost as the last pop: popped next
  q.push(3, 6);
  ASSERT_TRUE(q.pop(cost, value));
  EXPECT_EQ(std::make_pair(cost, value), std::make_pair(0, 5));
  q.push(1, 7);
  EXPECT_EQ(drain(q), (std::vector<std::pair<int, int>>{{1, 7}, {3, 6}}));
}

TEST(BucketQueue, LargeCostsGoToTheHeapAfterTheBuckets) {
  BucketQueue q;
  const int big = BucketQueue::kBucketLimit;
  q.push(big + 5, 1);
  q.push(big, 2);
  q.push(7, 3);
  q.push(big, 0);
  EXPECT_EQ(drain(q), (std::vector<std::pair<int, int>>{{7, 3}, {big, 0}, {big, 2}, {big + 5, 1}}));
}

TEST(BucketQueue, ClearDropsWhatAnEarlyStopLeftBehind) {
  BucketQueue q;
  q.push(1, 1);
  q.push(4, 4);
  q.push(BucketQueue::kBucketLimit + 1, 9);
  int cost = 0, value = 0;
  ASSERT_TRUE(q.pop(cost, value));
  q.clear();
  EXPECT_TRUE(q.empty());
  EXPECT_FALSE(q.pop(cost, value));
  q.push(2, 8);  // below the last pop before clear(): fine after it
  EXPECT_EQ(drain(q), (std::vector<std::pair<int, int>>{{2, 8}}));
}

}  // namespace
}  // namespace fleetplan::planner
