// Every search algorithm and named configuration on hand-made tasks: plans execute (checked by
// an independent simulator), optimal configurations find the optimal cost.
#include <gtest/gtest.h>

#include "planner/errors.h"
#include "planner/heuristics/relaxation_heuristic.h"
#include "planner/heuristics/simple_heuristics.h"
#include "planner/search/eager_search.h"
#include "planner/search/lazy_search.h"
#include "planner/search/planner_configs.h"
#include "tests/planner/heuristics/test_tasks.h"

namespace fleetplan::planner {
namespace {

using testing::TaskBuilder;

// Two ways to g: one expensive step (cost 10), or three steps of cost 1.
GroundTask shortcut_task() {
  TaskBuilder b;
  const FactId s = b.fact("s"), p = b.fact("p"), q = b.fact("q"), g = b.fact("g");
  b.op("direct", {s}, {g}, {}, 10);
  b.op("step1", {s}, {p}, {}, 1);
  b.op("step2", {p}, {q}, {}, 1);
  b.op("step3", {q}, {g}, {}, 1);
  b.set_action_costs(true);
  b.init({s});
  b.goal({g});
  return b.build();
}

// Relaxed-reachable but unsolvable: using a destroys a, and g needs a and b together.
GroundTask trap_task() {
  TaskBuilder b;
  const FactId a = b.fact("a"), bb = b.fact("b"), g = b.fact("g");
  b.op("make-b", {a}, {bb}, {a});
  b.op("finish", {a, bb}, {g});
  b.init({a});
  b.goal({g});
  return b.build();
}

PlannerResult run(const GroundTask& task, const std::string& config, double time_limit = 0) {
  PlannerOptions options;
  options.config = config;
  options.time_limit_s = time_limit;
  return run_planner(task, options);
}

class EveryConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryConfig, SolvesTransportWithAValidPlan) {
  const GroundTask task = testing::transport_task(3);
  const PlannerResult r = run(task, GetParam(), 20);
  ASSERT_GE(r.plans_found, 1);
  EXPECT_TRUE(testing::simulate(task, r.plan));
  EXPECT_EQ(r.cost, static_cast<long long>(r.plan.size()));
  EXPECT_GE(r.cost, 11);
}

TEST_P(EveryConfig, SolvesDiamondAndShortcut) {
  for (const GroundTask& task : {testing::diamond_task(), shortcut_task()}) {
    const PlannerResult r = run(task, GetParam(), 20);
    EXPECT_TRUE(testing::simulate(task, r.plan));
    EXPECT_EQ(r.cost, plan_cost(task, r.plan));
  }
}

TEST_P(EveryConfig, ProvesTrapUnsolvable) {
  EXPECT_THROW(run(trap_task(), GetParam()), Unsolvable);
}

INSTANTIATE_TEST_SUITE_P(Search, EveryConfig, ::testing::ValuesIn(config_names()),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(OptimalSearch, AStarFindsOptimalCosts) {
  for (const std::string config : {"astar-lmcut", "astar-blind", "astar-hmax"}) {
    SCOPED_TRACE(config);
    EXPECT_EQ(run(testing::transport_task(3), config).cost, 11);
    EXPECT_EQ(run(testing::diamond_task(), config).cost, 7);
    EXPECT_EQ(run(shortcut_task(), config).cost, 3);
    EXPECT_TRUE(run(shortcut_task(), config).proved_optimal);
  }
}

// lama-first ignores costs (unit cost) and takes the one-step route; anytime lama then finds
// the cheap route and proves it optimal with the w=1 phase.
TEST(AnytimeSearch, LamaImprovesOnLamaFirst) {
  const GroundTask task = shortcut_task();
  EXPECT_EQ(run(task, "lama-first").cost, 10);
  std::vector<long long> costs;
  PlannerOptions options;
  options.config = "lama";
  options.time_limit_s = 20;
  options.on_plan = [&](const std::vector<OperatorId>&, long long cost) { costs.push_back(cost); };
  const PlannerResult r = run_planner(task, options);
  EXPECT_EQ(r.cost, 3);
  EXPECT_TRUE(r.proved_optimal);
  ASSERT_EQ(costs.size(), 2u);
  EXPECT_EQ(costs.front(), 10);
  EXPECT_EQ(costs.back(), 3);
}

TEST(Unsolvable, RelaxedUnreachableGoalDetectedBeforeSearch) {
  TaskBuilder b;
  const FactId a = b.fact("a"), g = b.fact("g");
  b.op("o", {a}, {a});
  b.init({a});
  b.goal({g});
  try {
    run(b.build(), "lama-first");
    FAIL() << "expected Unsolvable";
  } catch (const Unsolvable& e) {
    EXPECT_NE(std::string(e.what()).find("delete relaxation"), std::string::npos);
  }
}

TEST(Configs, UnknownNameIsAnInputError) {
  EXPECT_THROW(run(testing::diamond_task(), "no-such-config"), InputError);
  EXPECT_TRUE(is_config("lama-first"));
  EXPECT_EQ(config_names().front(), "lama-first");
  EXPECT_NE(config_help().find("astar-lmcut"), std::string::npos);
}

// A limit already passed when search starts: LimitReached, not a crash or a wrong answer.
TEST(Limits, ExpiredTimeLimitThrowsLimitReached) {
  const GroundTask task = testing::transport_task(6);
  SearchOptions options;
  options.limits.deadline = SearchClock::now();
  std::unique_ptr<Heuristic> blind = std::make_unique<BlindHeuristic>(task, CostType::kNormal);
  options.heuristics = {blind.get()};
  options.greedy = false;
  EagerSearch search(task, options);
  EXPECT_THROW(search.search(), LimitReached);
}

TEST(Limits, MemoryLimitThrowsLimitReached) {
  const GroundTask task = testing::transport_task(9);
  std::unique_ptr<Heuristic> blind = std::make_unique<BlindHeuristic>(task, CostType::kNormal);
  SearchOptions options;
  options.heuristics = {blind.get()};
  options.greedy = false;
  options.limits.memory_limit_bytes = 1;  // any process is above one byte
  LazySearch search(task, options);
  EXPECT_THROW(search.search(), LimitReached);
}

// Axioms and conditional effects in search: the goal is a derived fact.
TEST(Search, DerivedGoalAndConditionalEffects) {
  TaskBuilder b;
  const FactId x = b.fact("x"), y = b.fact("y"), z = b.fact("z"), d = b.fact("d", true);
  b.op("set-x", {}, {x});
  const OperatorId cy = b.op("copy", {}, {}, {x});
  b.conditional_effect(cy, {x}, y, true);
  b.op("block", {}, {z});
  b.axiom(d, {y}, {z}, 0);
  b.init({});
  b.goal({d});
  const GroundTask task = b.build();
  for (const std::string& config : config_names()) {
    SCOPED_TRACE(config);
    const PlannerResult r = run(task, config, 20);
    EXPECT_TRUE(testing::simulate(task, r.plan));
    if (config.rfind("astar", 0) == 0) {
      EXPECT_EQ(r.cost, 2);
    }
  }
}

}  // namespace
}  // namespace fleetplan::planner
