// Plan instances (task_planner.h) and their pool: the graph a plan becomes
// (capability, location, duration, binding groups), failures reported with their reason while
// the other tasks carry on, and concurrent planning giving the sequential results.
#include <gtest/gtest.h>

#include <future>

#include "dispatcher/decompose/task_plan_pool.h"
#include "dispatcher/decompose/task_planner.h"
#include "planner/pddl/front_end.h"

namespace fleetplan::dispatcher {
namespace {

// Two mobile steps and an arm step; `scan` has no location parameter.
constexpr const char* kDomain = R"(
(define (domain cell)
  (:requirements :strips :typing)
  (:types robot place part - object  mobile arm - robot)
  (:predicates (at ?r - robot ?p - place) (part-at ?x - part ?p - place) (on ?x - part ?r - robot)
               (scanned ?r - robot))
  (:action go :parameters (?r - mobile ?from ?to - place)
    :precondition (at ?r ?from) :effect (and (not (at ?r ?from)) (at ?r ?to)))
  (:action load :parameters (?a - arm ?x - part ?p - place ?r - mobile)
    :precondition (and (part-at ?x ?p) (at ?r ?p)) :effect (and (not (part-at ?x ?p)) (on ?x ?r)))
  (:action unload :parameters (?r - mobile ?x - part ?p - place)
    :precondition (and (on ?x ?r) (at ?r ?p)) :effect (and (not (on ?x ?r)) (part-at ?x ?p)))
  (:action scan :parameters (?r - mobile) :precondition (and) :effect (scanned ?r)))
)";

std::string problem(const std::string& goal) {
  return make_problem_text("cell", "p",
                           "cart_1 - mobile arm_1 - arm bolt - part home bench store - place",
                           "(at cart_1 home) (part-at bolt bench)", goal);
}

DecomposeMapping cell_mapping() {
  DecomposeMapping mapping;
  mapping.location_types = {"place"};
  mapping.schemas["go"] = {"move", "?to", 2.0};
  mapping.schemas["load"] = {"", "", 3.0};  // capability defaults to the schema name
  mapping.places["bench"] = {"bench", {1, 1}, -1};
  mapping.places["store"] = {"store", {5, 0}, -1};
  mapping.default_duration = 0.5;
  return mapping;
}

TaskPlanRequest request(const std::string& id, const std::string& goal) {
  TaskPlanRequest r;
  r.task_id = id;
  r.domain_file = "cell.pddl";
  r.domain_text = kDomain;
  r.problem_text = problem(goal);
  r.planner.config = "astar-blind";  // optimal: the plan below is the only shortest one
  return r;
}

// The domain parsed once for a scenario wins over its text: an instance parses only its problem.
TEST(TaskPlannerTest, TheDomainParsedOnceIsUsedAsItIs) {
  TaskPlanRequest r = request("fetch", "(part-at bolt store)");
  r.domain = std::make_shared<const planner::pddl::ast::Domain>(
      planner::pddl::parse_domain(kDomain, "cell.pddl"));
  r.domain_text = "(define (domain broken";  // would not parse
  const PlannedTask t = plan_task(r, cell_mapping());
  ASSERT_TRUE(t.ok) << t.error;
  EXPECT_EQ(t.plan, plan_task(request("fetch", "(part-at bolt store)"), cell_mapping()).plan);
}

TEST(TaskPlannerTest, PlanBecomesAnActionGraphWithBindingGroup) {
  const PlannedTask t = plan_task(request("fetch", "(part-at bolt store)"), cell_mapping());
  ASSERT_TRUE(t.ok) << t.error;
  ASSERT_EQ(t.plan,
            (std::vector<std::string>{"(go cart_1 home bench)", "(load arm_1 bolt bench cart_1)",
                                      "(go cart_1 bench store)", "(unload cart_1 bolt store)"}));
  const auto& a = t.graph.actions;
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[0].name, "go");
  EXPECT_EQ(a[2].name, "go-2");  // a second step of one schema
  EXPECT_EQ(a[0].capability, "move");
  EXPECT_EQ(a[1].capability, "load");      // default: the schema name
  EXPECT_EQ(a[0].location.name, "bench");  // mapped parameter ?to
  EXPECT_EQ(a[2].location.name, "store");
  EXPECT_EQ(a[1].location.name, "bench");  // first parameter of a location type
  EXPECT_DOUBLE_EQ(a[0].location.point.x, 1);
  EXPECT_DOUBLE_EQ(a[0].duration, 2.0);  // the mapping's
  EXPECT_DOUBLE_EQ(a[3].duration, 0.5);  // the default
  // The cart's three steps bind to one robot; the arm's step (which names the cart too, but
  // not as its actor) does not.
  EXPECT_EQ(a[0].binding_group, "cart_1");
  EXPECT_EQ(a[2].binding_group, "cart_1");
  EXPECT_EQ(a[3].binding_group, "cart_1");
  EXPECT_EQ(a[1].binding_group, "");
  EXPECT_EQ(a[1].robot_type, "arm");
  EXPECT_EQ(t.graph.edges, (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}}));
  EXPECT_EQ(t.graph.topological_order().size(), 4u);
}

// A humanoid is both a mobile robot and a manipulator (`either` types in the service domain):
// a problem with only a humanoid placeholder binds the pick and the carry to one robot.
TEST(TaskPlannerTest, HumanoidDoesBothStepsAsOneBindingGroup) {
  TaskPlanRequest r;
  r.task_id = "solo";
  r.domain_file = std::string(FLEETPLAN_SOURCE_DIR) + "/domains/service/domain.pddl";
  r.problem_text =
      "(define (problem solo) (:domain service)"
      " (:objects humanoid_1 - humanoid cup - item shelf table - location)"
      " (:init (item-at cup shelf) (handover shelf shelf)) (:goal (delivered cup table)))";
  DecomposeMapping mapping;
  mapping.places["shelf"] = {"shelf", {2, 3}, -1};
  mapping.schemas["carry"].capability = "move";
  const PlannedTask t = plan_task(r, mapping);
  ASSERT_TRUE(t.ok) << t.error;
  EXPECT_EQ(t.plan, (std::vector<std::string>{"(pick humanoid_1 cup shelf shelf)",
                                              "(carry humanoid_1 cup shelf table)"}));
  ASSERT_EQ(t.graph.actions.size(), 2u);
  for (const Action& a : t.graph.actions) {
    EXPECT_EQ(a.binding_group, "humanoid_1");
    EXPECT_EQ(a.robot_type, "humanoid");
    EXPECT_EQ(a.location.name, "shelf");
  }
  EXPECT_EQ(t.graph.actions[0].capability, "pick");
  EXPECT_EQ(t.graph.actions[1].capability, "move");
  EXPECT_EQ(t.graph.edges, (std::vector<std::pair<int, int>>{{0, 1}}));
}

TEST(TaskPlannerTest, TaskDurationsWinOverTheMapping) {
  TaskPlanRequest r = request("fetch", "(part-at bolt store)");
  r.durations["go"] = 7;
  const PlannedTask t = plan_task(r, cell_mapping());
  ASSERT_TRUE(t.ok) << t.error;
  EXPECT_DOUBLE_EQ(t.graph.actions[0].duration, 7);
  EXPECT_DOUBLE_EQ(t.graph.actions[1].duration, 3);
}

TEST(TaskPlannerTest, UnsolvableTaskIsReportedWithItsReason) {
  // Nothing ever puts a robot on the bench's part twice: the bolt cannot be in two places.
  const PlannedTask t = plan_task(
      request("impossible", "(and (part-at bolt store) (part-at bolt home) (on bolt cart_1))"),
      cell_mapping());
  EXPECT_FALSE(t.ok);
  EXPECT_EQ(t.failure, PlanFailure::kUnsolvable) << t.error;
  EXPECT_FALSE(t.error.empty());
  EXPECT_TRUE(t.graph.actions.empty());
}

TEST(TaskPlannerTest, StepWithoutLocationOrPlaceIsAnInputError) {
  const PlannedTask scan = plan_task(request("scan", "(scanned cart_1)"), cell_mapping());
  EXPECT_FALSE(scan.ok);
  EXPECT_EQ(scan.failure, PlanFailure::kInputError);
  EXPECT_NE(scan.error.find("no parameter of a location type"), std::string::npos) << scan.error;

  DecomposeMapping no_store = cell_mapping();
  no_store.places.erase("store");
  const PlannedTask fetch = plan_task(request("fetch", "(part-at bolt store)"), no_store);
  EXPECT_EQ(fetch.failure, PlanFailure::kInputError);
  EXPECT_NE(fetch.error.find("'store' has no place"), std::string::npos) << fetch.error;
}

TEST(TaskPlannerTest, MalformedProblemIsAnInputErrorWithPosition) {
  TaskPlanRequest r = request("bad", "(part-at bolt store)");
  r.problem_text =
      "(define (problem p) (:domain cell) (:objects x - nosuchtype) (:init) (:goal (and)))";
  const PlannedTask t = plan_task(r, cell_mapping());
  EXPECT_EQ(t.failure, PlanFailure::kInputError);
  EXPECT_NE(t.error.find(":1:"), std::string::npos) << t.error;  // file:line:col diagnostic
}

TEST(TaskPlanPoolTest, ConcurrentInstancesGiveTheSequentialResults) {
  std::vector<TaskPlanRequest> requests;
  for (int i = 0; i < 8; ++i) {
    requests.push_back(
        request(std::to_string(i), i % 2 ? "(part-at bolt store)" : "(on bolt cart_1)"));
  }
  std::vector<PlannedTask> sequential;
  for (const auto& r : requests) sequential.push_back(plan_task(r, cell_mapping()));

  TaskPlanPool pool(cell_mapping(), TaskPlanPool::Options{2});
  EXPECT_EQ(pool.threads(), 2);
  std::vector<std::shared_future<PlannedTask>> futures;
  for (const auto& r : requests) futures.push_back(pool.submit(r));
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const PlannedTask& t = futures[i].get();
    ASSERT_TRUE(t.ok) << t.error;
    EXPECT_EQ(t.task_id, requests[i].task_id);
    EXPECT_EQ(t.plan, sequential[i].plan);
    EXPECT_EQ(t.graph.edges, sequential[i].graph.edges);
  }
}

}  // namespace
}  // namespace fleetplan::dispatcher
