#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dispatcher/model/task.h"

namespace fleetplan::dispatcher {
namespace {

ActionGraph graph_of(std::vector<std::string> names, std::vector<std::pair<int, int>> edges) {
  ActionGraph graph;
  for (auto& name : names) {
    Action action;
    action.name = name;
    action.capability = "move";
    graph.actions.push_back(action);
  }
  graph.edges = std::move(edges);
  return graph;
}

int position(const std::vector<int>& order, int action) {
  return static_cast<int>(std::find(order.begin(), order.end(), action) - order.begin());
}

TEST(ActionGraphTest, TopologicalOrderRespectsEdges) {
  // pick -> carry -> drop, and pick -> report
  const ActionGraph graph = graph_of({"drop", "carry", "pick", "report"}, {{2, 1}, {1, 0}, {2, 3}});
  const std::vector<int> order = graph.topological_order();
  ASSERT_EQ(order.size(), 4u);
  for (const auto& [pred, succ] : graph.edges) {
    EXPECT_LT(position(order, pred), position(order, succ)) << pred << " -> " << succ;
  }
  const auto preds = graph.predecessors();
  EXPECT_EQ(preds[0], std::vector<int>{1});
  EXPECT_TRUE(preds[2].empty());
}

TEST(ActionGraphTest, CycleIsRejectedNamingItsActions) {
  // start -> a -> b -> c -> a
  const ActionGraph graph = graph_of({"start", "a", "b", "c"}, {{0, 1}, {1, 2}, {2, 3}, {3, 1}});
  try {
    graph.validate();
    FAIL() << "a cycle was accepted";
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("cycle"), std::string::npos) << what;
    EXPECT_NE(what.find("a -> b -> c -> a"), std::string::npos) << what;
    EXPECT_EQ(what.find("start"), std::string::npos) << what;  // not on the cycle
  }
  EXPECT_THROW(graph.topological_order(), std::invalid_argument);
}

TEST(ActionGraphTest, SelfLoopIsACycle) {
  EXPECT_THROW(graph_of({"x"}, {{0, 0}}).validate(), std::invalid_argument);
}

TEST(ActionGraphTest, BadEdgeIndexIsRejected) {
  EXPECT_THROW(graph_of({"x"}, {{0, 1}}).validate(), std::invalid_argument);
  EXPECT_THROW(graph_of({"x"}, {{0, 1}}).predecessors(), std::invalid_argument);
}

}  // namespace
}  // namespace fleetplan::dispatcher
