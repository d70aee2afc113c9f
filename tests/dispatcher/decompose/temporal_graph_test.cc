// The temporal branch of plan instances (temporal_task_planner.h, temporal_graph_builder.h): a
// task of a temporal domain is planned by the temporal planner; its graph carries the plan's
// durations and orderings, and any schedule that keeps the graph's edges is a valid temporal
// plan; required concurrency comes out as timed orderings.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "dispatcher/decompose/task_planner.h"
#include "planner/pddl/front_end.h"
#include "planner/temporal/temporal_task.h"
#include "planner/temporal/temporal_validator.h"

namespace fleetplan::dispatcher {
namespace {

namespace temporal = planner::temporal;

std::string repo(const std::string& relative) {
  return std::string(FLEETPLAN_SOURCE_DIR) + "/" + relative;
}

const std::string kIrosDomain = repo("domains/rosplan-iros/domain.pddl");

DecomposeMapping iros_mapping() {
  DecomposeMapping mapping;
  for (const char* place : {"wp0", "wp3", "machine0"}) mapping.places[place] = {place, {}, -1};
  mapping.schemas["goto_waypoint"].location_parameter = "?to";
  return mapping;
}

TaskPlanRequest request(const std::string& problem) {
  TaskPlanRequest r;
  r.task_id = "t";
  r.domain_file = kIrosDomain;
  r.problem_file = repo("problems/e2e/iros/" + problem);
  return r;
}

const Action* find(const ActionGraph& graph, const std::string& name) {
  for (const Action& a : graph.actions) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

bool has_edge(const ActionGraph& graph, const std::string& from, const std::string& to) {
  for (const auto& [a, b] : graph.edges) {
    if (graph.actions[a].name == from && graph.actions[b].name == to) return true;
  }
  return false;
}

// A schedule that keeps every edge, each action `separation` plus a random delay after its last
// predecessor's end, as the plan's steps: what a dispatcher may do with the graph.
temporal::TemporalPlan schedule(const ActionGraph& graph, const std::vector<std::string>& steps,
                                std::mt19937& rng, double max_delay) {
  std::uniform_real_distribution<double> delay(0, max_delay);
  const auto predecessors = graph.predecessors();
  std::vector<double> start(graph.actions.size(), 0);
  std::string text;
  for (int i : graph.topological_order()) {
    double earliest = 0;
    for (int p : predecessors[i]) {
      earliest = std::max(earliest, start[p] + graph.actions[p].duration + 0.01);
    }
    start[i] = earliest + std::round(delay(rng) * 100) / 100;
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    text += fmt::format("{:.3f}: {}  [{:.3f}]\n", start[i], steps[i], graph.actions[i].duration);
  }
  return temporal::read_temporal_plan(text, "schedule");
}

TEST(TemporalPlanInstance, GraphCarriesThePlansDurationsAndOrderings) {
  const PlannedTask planned = plan_task(request("deliver.pddl"), iros_mapping());
  ASSERT_TRUE(planned.ok) << planned.error;
  const ActionGraph& g = planned.graph;
  ASSERT_EQ(g.actions.size(), planned.plan.size());
  // The plan's durations: fixed ones, and (distance machine0 wp3) = 13 for the drive.
  ASSERT_NE(find(g, "switch_machine_on"), nullptr);
  EXPECT_DOUBLE_EQ(find(g, "switch_machine_on")->duration, 5);
  EXPECT_DOUBLE_EQ(find(g, "wait_load_at_machine")->duration, 15);
  EXPECT_DOUBLE_EQ(find(g, "wait_unload")->duration, 15);
  EXPECT_EQ(find(g, "wait_unload")->location.name, "wp3");
  // Loading needs the machine on and both robots there; unloading needs the drive to wp3.
  EXPECT_TRUE(has_edge(g, "switch_machine_on", "wait_load_at_machine"));
  const Action* last_drive = nullptr;
  for (const auto& [a, b] : g.edges) {
    if (g.actions[b].name == "wait_unload") last_drive = &g.actions[a];
  }
  ASSERT_NE(last_drive, nullptr);
  EXPECT_EQ(last_drive->location.name, "wp3");
  EXPECT_TRUE(g.timed_orderings.empty());  // no step must overlap another here
  EXPECT_EQ(find(g, "wait_load_at_machine")->binding_group, "robot_1");
}

// A scenario's domain is parsed once (PlanningScenario::domain): a plan instance given it reads
// no domain file - temporal domains too.
TEST(TemporalPlanInstance, TheDomainParsedOnceIsNotReadAgain) {
  TaskPlanRequest r = request("deliver.pddl");
  r.domain = std::make_shared<const planner::pddl::ast::Domain>(
      planner::pddl::parse_domain(planner::read_text_file(kIrosDomain), kIrosDomain));
  r.domain_file = "/nonexistent/domain.pddl";  // names it in messages only
  const PlannedTask planned = plan_task(r, iros_mapping());
  ASSERT_TRUE(planned.ok) << planned.error;
  EXPECT_EQ(planned.plan, plan_task(request("deliver.pddl"), iros_mapping()).plan);
}

TEST(TemporalPlanInstance, EverySchedulerThatKeepsTheEdgesGivesAValidPlan) {
  const TaskPlanRequest r = request("deliver.pddl");
  const PlannedTask planned = plan_task(r, iros_mapping());
  ASSERT_TRUE(planned.ok) << planned.error;
  const temporal::LiftedTemporalTask lifted =
      temporal::load_temporal_task(kIrosDomain, r.problem_file);
  std::mt19937 rng(7);
  for (int round = 0; round < 20; ++round) {
    const temporal::TemporalPlan plan =
        schedule(planned.graph, planned.plan, rng, round == 0 ? 0.0 : 30.0);
    const auto report = temporal::validate_temporal_plan(lifted, plan);
    EXPECT_TRUE(report.valid) << report.format() << "\n" << temporal::format_temporal_plan(plan);
  }
}

TEST(TemporalPlanInstance, TaskAndScenarioDurationsWinOverThePlans) {
  TaskPlanRequest r = request("dock.pddl");
  r.durations["localise"] = 2;
  DecomposeMapping mapping = iros_mapping();
  mapping.schemas["dock"].duration = 1;
  const PlannedTask planned = plan_task(r, mapping);
  ASSERT_TRUE(planned.ok) << planned.error;
  ASSERT_EQ(planned.plan.size(), 3u);
  EXPECT_DOUBLE_EQ(find(planned.graph, "localise")->duration, 2);
  EXPECT_DOUBLE_EQ(find(planned.graph, "dock")->duration, 1);
  EXPECT_DOUBLE_EQ(find(planned.graph, "goto_waypoint")->duration, 12);  // the plan's
  // localise names no place: it happens where robot_1's next step is.
  EXPECT_EQ(find(planned.graph, "localise")->location.name, "wp0");
  EXPECT_TRUE(has_edge(planned.graph, "localise", "goto_waypoint"));
  EXPECT_TRUE(has_edge(planned.graph, "goto_waypoint", "dock"));
}

// Match-cellar in small: mend_fuse must run while light_match burns. The edges cannot say that;
// the graph gives it as timed orderings (mend starts after light starts, light ends after mend
// ends) and has no edge between the two.
TEST(TemporalPlanInstance, RequiredConcurrencyBecomesTimedOrderings) {
  TaskPlanRequest r;
  r.task_id = "cellar";
  r.domain_file = "cellar.pddl";
  r.domain_text = R"(
(define (domain cellar) (:requirements :typing :durative-actions)
  (:types match fuse place)
  (:predicates (handfree) (unused ?m - match) (mended ?f - fuse) (light ?m - match))
  (:durative-action light_match :parameters (?m - match ?p - place)
    :duration (= ?duration 5)
    :condition (at start (unused ?m))
    :effect (and (at start (not (unused ?m))) (at start (light ?m)) (at end (not (light ?m)))))
  (:durative-action mend_fuse :parameters (?f - fuse ?m - match ?p - place)
    :duration (= ?duration 2)
    :condition (and (at start (handfree)) (over all (light ?m)))
    :effect (and (at start (not (handfree))) (at end (mended ?f)) (at end (handfree)))))
)";
  r.problem_text = make_problem_text("cellar", "c1", "m1 - match f1 - fuse cellar - place",
                                     "(handfree) (unused m1)", "(mended f1)");
  DecomposeMapping mapping;
  mapping.location_types = {"place"};
  mapping.places["cellar"] = {"cellar", {}, -1};
  const PlannedTask planned = plan_task(r, mapping);
  ASSERT_TRUE(planned.ok) << planned.error;
  const ActionGraph& g = planned.graph;
  ASSERT_EQ(g.actions.size(), 2u);
  EXPECT_TRUE(g.edges.empty());
  const int light = g.actions[0].name == "light_match" ? 0 : 1;
  const int mend = 1 - light;
  bool start_start = false, end_end = false;
  for (const TimedOrdering& o : g.timed_orderings) {
    start_start |= o.from == light && !o.from_end && o.to == mend && !o.to_end;
    end_end |= o.from == mend && o.from_end && o.to == light && o.to_end;
  }
  EXPECT_TRUE(start_start);
  EXPECT_TRUE(end_end);
}

TEST(TemporalPlanInstance, FailuresKeepTheirReasons) {
  TaskPlanRequest r = request("deliver.pddl");
  r.problem_text = make_problem_text("robot_delivery", "x", "wp0 - waypoint robot_1 - robot",
                                     "(robot_at robot_1 wp0)", "(docked robot_1)");
  EXPECT_EQ(plan_task(r, iros_mapping()).failure, PlanFailure::kUnsolvable);
  r.problem_text = "(define (problem x) (:domain robot_delivery) (:objects wp0 - nosuchtype))";
  EXPECT_EQ(plan_task(r, iros_mapping()).failure, PlanFailure::kInputError);
}

}  // namespace
}  // namespace fleetplan::dispatcher
