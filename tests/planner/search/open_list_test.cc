// The alternation open list: FIFO ties within a key, key order, the sublists' alternation, and
// the cached bucket of the last inserted key surviving the erasure of that bucket.
#include "planner/search/open_list.h"

#include <gtest/gtest.h>

#include <vector>

namespace fleetplan::planner {
namespace {

std::vector<OpenKey> keys(long long h) {
  return {OpenKey{h, 0, false}};
}

TEST(OpenList, OrdersByKeyThenFirstInFirstOut) {
  AlternationOpenList<int> open(1, false, 1000);
  open.insert(1, keys(5), false);
  open.insert(2, keys(3), false);
  open.insert(3, keys(5), false);
  open.insert(4, keys(3), false);
  std::vector<int> popped;
  while (!open.empty()) popped.push_back(open.pop());
  EXPECT_EQ(popped, (std::vector<int>{2, 4, 1, 3}));
}

// Inserting with the key whose bucket was just emptied (and erased) must not reuse it.
TEST(OpenList, ReinsertAfterTheLastKeysBucketWasErased) {
  AlternationOpenList<int> open(1, false, 1000);
  open.insert(1, keys(2), false);
  EXPECT_EQ(open.pop(), 1);
  EXPECT_TRUE(open.empty());
  open.insert(2, keys(2), false);
  open.insert(3, keys(1), false);
  open.insert(4, keys(2), false);
  EXPECT_EQ(open.size(), 3U);
  EXPECT_EQ(open.pop(), 3);
  EXPECT_EQ(open.pop(), 2);
  EXPECT_EQ(open.pop(), 4);
  EXPECT_TRUE(open.empty());
}

// Two heuristics: pops alternate between their sublists; preferred entries go to the preferred
// sublists too, which boosting puts first.
TEST(OpenList, AlternatesAndBoostsPreferred) {
  AlternationOpenList<int> open(2, true, 1000);
  open.insert(1, {OpenKey{1, 0, false}, OpenKey{9, 0, false}}, false);
  open.insert(2, {OpenKey{9, 0, false}, OpenKey{1, 0, false}}, false);
  open.insert(3, {OpenKey{5, 0, false}, OpenKey{5, 0, false}}, true);
  EXPECT_EQ(open.size(), 8U);  // two standard sublists each; preferred ones get entry 3
  open.boost_preferred();
  EXPECT_EQ(open.pop(), 3);  // the first preferred sublist, boosted
  EXPECT_EQ(open.pop(), 3);  // the second preferred sublist
  EXPECT_EQ(open.pop(), 1);  // then the standard sublists in turn
  EXPECT_EQ(open.pop(), 2);
}

}  // namespace
}  // namespace fleetplan::planner
