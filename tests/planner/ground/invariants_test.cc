// Invariant synthesis (planner/ground/invariants.h) and mutex groups (mutex_groups.h) on
// hand-made tasks whose invariants are worked out by hand: Blocksworld, a logistics-like task,
// Peg Solitaire, and tasks where no invariant with a counted position holds.
#include "planner/ground/invariants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "planner/ground/grounder.h"
#include "planner/ground/mutex_groups.h"
#include "planner/normalize/normalize.h"
#include "tests/planner/ground/ground_test_util.h"
#include "tests/planner/ground/plan_replay.h"
#include "tests/planner/ground/sample_tasks.h"
#include "tests/planner/task_builder.h"

namespace fleetplan::planner {
namespace {

using testing::blocks;
using testing::conj;
using testing::TaskBuilder;
using testing::v;
using Names = std::set<std::string>;

Names invariants_of(const LiftedTask& task) {
  const NormalizedTask normalized = normalize(task);
  Names out;
  for (const auto& inv : find_invariants(normalized)) out.insert(to_string(normalized, inv));
  return out;
}

// Invariants with a counted position: the ones that say something beyond "one atom is one".
Names counting(const Names& all) {
  Names out;
  for (const auto& s : all) {
    if (s.find('*') != std::string::npos) out.insert(s);
  }
  return out;
}

std::vector<std::vector<std::string>> group_names(const GroundTask& task,
                                                  const GroundStatistics& stats) {
  std::vector<std::vector<std::string>> out;
  for (const auto& group : stats.mutex_groups) {
    out.emplace_back();
    for (FactId f : group) out.back().push_back(task.facts[f].name);
    std::sort(out.back().begin(), out.back().end());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Invariants, Blocksworld) {
  TaskBuilder b = blocks({"a", "b"});
  b.goal(b.atom("on", {b.obj("a"), b.obj("b")}));
  // The hand holds at most one block; a block is held, on the table or on one block; a block
  // is clear, held, or has one block on it. Refining {(clear ?0)} reaches the last one only
  // through (holding ?0), which rules out (stack ?x ?x) and (unstack ?x ?x).
  EXPECT_EQ(counting(invariants_of(b.build())),
            (Names{"{(holding *) (handempty)}", "{(holding ?0) (ontable ?0) (on ?0 *)}",
                   "{(holding ?0) (clear ?0) (on * ?0)}"}));

  GroundStatistics stats;
  const GroundTask task = ground(b.build(), &stats);
  // Instantiated on the facts left after relevance pruning (on the goal's side of the causal
  // graph): per block, and the hand.
  const auto groups = group_names(task, stats);
  EXPECT_NE(std::find(groups.begin(), groups.end(),
                      std::vector<std::string>{"(clear b)", "(holding b)", "(on a b)"}),
            groups.end());
  EXPECT_NE(std::find(groups.begin(), groups.end(),
                      std::vector<std::string>{"(handempty)", "(holding a)", "(holding b)"}),
            groups.end());
  // (stack a a), (stack b b), (unstack a a), (unstack b b).
  EXPECT_EQ(stats.operators_dropped_mutex, 4u);
  EXPECT_EQ(testing::find_operator(task, "(stack a a)"), nullptr);
  EXPECT_NE(testing::find_operator(task, "(stack a b)"), nullptr);
}

TEST(Invariants, LogisticsLike) {
  TaskBuilder b;
  b.type("location");
  b.type("locatable");
  b.type("truck", "locatable");
  b.type("package", "locatable");
  b.objects("location", {"l1", "l2"});
  b.objects("truck", {"t"});
  b.objects("package", {"p", "q"});
  b.predicate("at", {"locatable", "location"});
  b.predicate("in", {"package", "truck"});
  auto t = b.var("?t", 0, "truck");
  auto from = b.var("?from", 1, "location");
  auto to = b.var("?to", 2, "location");
  b.action("drive", {t, from, to}, b.atom("at", {v(t), v(from)}),
           {b.del("at", {v(t), v(from)}), b.add("at", {v(t), v(to)})});
  auto p = b.var("?p", 0, "package");
  auto tr = b.var("?t", 1, "truck");
  auto l = b.var("?l", 2, "location");
  b.action("load", {p, tr, l}, conj({b.atom("at", {v(tr), v(l)}), b.atom("at", {v(p), v(l)})}),
           {b.del("at", {v(p), v(l)}), b.add("in", {v(p), v(tr)})});
  b.action("unload", {p, tr, l}, conj({b.atom("at", {v(tr), v(l)}), b.atom("in", {v(p), v(tr)})}),
           {b.del("in", {v(p), v(tr)}), b.add("at", {v(p), v(l)})});
  b.init("at", {"t", "l1"});
  b.init("at", {"p", "l1"});
  b.goal(conj({b.atom("at", {b.obj("p"), b.obj("l2")})}));
  // A package is at one place or in one truck. {(at * ?0)} fails: drive adds a truck at a
  // place without taking anything away from it.
  EXPECT_EQ(counting(invariants_of(b.build())), (Names{"{(at ?0 *) (in ?0 *)}"}));

  GroundOptions all;
  all.remove_irrelevant = false;
  GroundStatistics stats;
  const GroundTask task = ground(b.build(), &stats, all);
  // q is nowhere initially: its group is not used (Fast Downward wants exactly one true fact).
  EXPECT_EQ(group_names(task, stats),
            (std::vector<std::vector<std::string>>{{"(at p l1)", "(at p l2)", "(in p t)"},
                                                   {"(at t l1)", "(at t l2)"}}));
  EXPECT_EQ(stats.operators_dropped_mutex, 0u);

  // The random-walk check of the suite test catches a group that is not a mutex: the truck and
  // the package start at the same place.
  testing::PlanReplayer walker(task);
  walker.check_mutex_groups(&stats.mutex_groups);
  EXPECT_TRUE(walker.walk(20, 1).ok);
  std::vector<std::vector<FactId>> wrong = {{}};
  for (FactId f = 0; f < task.num_facts(); ++f) {
    if (task.facts[f].name == "(at t l1)" || task.facts[f].name == "(at p l1)") {
      wrong[0].push_back(f);
    }
  }
  walker.check_mutex_groups(&wrong);
  const auto w = walker.walk(20, 1);
  EXPECT_FALSE(w.ok);
  EXPECT_NE(w.error.find("mutex group violated"), std::string::npos) << w.error;
}

TEST(Invariants, NoneWhenAnAddIsUnbalanced) {
  TaskBuilder b;
  b.objects("object", {"a", "b", "c"});
  b.predicate("token", {"object"});
  b.predicate("marked", {"object"});
  auto x = b.var("?x", 0), y = b.var("?y", 1), z = b.var("?z", 2);
  // Copies a token without giving up the old one: no delete balances the add.
  b.action("copy", {x, y}, b.atom("token", {v(x)}), {b.add("token", {v(y)})});
  // Moves a token but marks two places at once: a delete, but too heavy for {(marked *)}.
  b.action("mark", {x, y, z}, b.atom("marked", {v(x)}),
           {b.del("marked", {v(x)}), b.add("marked", {v(y)}), b.add("marked", {v(z)})});
  b.init("token", {"a"});
  b.init("marked", {"a"});
  b.goal(conj({b.atom("token", {b.obj("c")})}));
  EXPECT_EQ(counting(invariants_of(b.build())), Names{});
  GroundStatistics stats;
  ground(b.build(), &stats);
  EXPECT_TRUE(stats.mutex_groups.empty());
}

TEST(Invariants, ADeleteThatAnAddUndoesDoesNotBalance) {
  // Rovers' communicate actions delete and re-add (available ?r): the add wins, so the delete
  // cannot pay for (sent ?d). An invariant {(available *) (sent *)} would be wrong.
  TaskBuilder b;
  b.objects("object", {"r", "d1", "d2"});
  b.predicate("available", {"object"});
  b.predicate("sent", {"object"});
  auto r = b.var("?r", 0), d = b.var("?d", 1);
  b.action("send", {r, d}, b.atom("available", {v(r)}),
           {b.del("available", {v(r)}), b.add("available", {v(r)}), b.add("sent", {v(d)})});
  b.init("available", {"r"});
  b.goal(conj({b.atom("sent", {b.obj("d1")}), b.atom("sent", {b.obj("d2")})}));
  const Names found = invariants_of(b.build());
  EXPECT_EQ(found.count("{(available *) (sent *)}"), 0u);
  EXPECT_EQ(found.count("{(available *)}"), 1u);  // send keeps it: the add re-adds a true atom
}

// Peg Solitaire's jump: a location is free or occupied, never both. {(free ?0)} is refined by
// (not (occupied ?from)), which balances (free ?from) only if the add (occupied ?to) cannot undo
// it, that is if ?to = ?from is ruled out - and it is only by the refined candidate itself, as
// the jump requires both (occupied ?from) and (free ?to). The refinement must judge the delete
// in the larger candidate, or {(occupied ?0) (free ?0)} is never generated.
TaskBuilder pegsol_like() {
  TaskBuilder b;
  b.type("location");
  b.objects("location", {"l1", "l2", "l3"});
  b.predicate("in-line", {"location", "location", "location"});
  b.predicate("occupied", {"location"});
  b.predicate("free", {"location"});
  auto from = b.var("?from", 0, "location"), over = b.var("?over", 1, "location"),
       to = b.var("?to", 2, "location");
  b.action("jump", {from, over, to},
           conj({b.atom("in-line", {v(from), v(over), v(to)}), b.atom("occupied", {v(from)}),
                 b.atom("occupied", {v(over)}), b.atom("free", {v(to)})}),
           {b.del("occupied", {v(from)}), b.del("occupied", {v(over)}), b.del("free", {v(to)}),
            b.add("free", {v(from)}), b.add("free", {v(over)}), b.add("occupied", {v(to)})});
  b.init("in-line", {"l1", "l2", "l3"});
  b.init("in-line", {"l3", "l2", "l1"});
  b.init("occupied", {"l1"});
  b.init("occupied", {"l2"});
  b.init("free", {"l3"});
  b.goal(conj({b.atom("occupied", {b.obj("l3")})}));
  return b;
}

TEST(Invariants, PegSolitaireFreeOrOccupied) {
  TaskBuilder b = pegsol_like();
  const Names found = invariants_of(b.build());
  EXPECT_EQ(found.count("{(occupied ?0) (free ?0)}"), 1u);
  // The number of pegs never grows (vacuous here: two are on the board).
  EXPECT_EQ(found.count("{(occupied *)}"), 1u);

  GroundOptions all;
  all.remove_irrelevant = false;
  GroundStatistics stats;
  const GroundTask task = ground(b.build(), &stats, all);
  EXPECT_EQ(group_names(task, stats),
            (std::vector<std::vector<std::string>>{{"(free l1)", "(occupied l1)"},
                                                   {"(free l2)", "(occupied l2)"},
                                                   {"(free l3)", "(occupied l3)"}}));
  testing::PlanReplayer walker(task);
  walker.check_mutex_groups(&stats.mutex_groups);
  EXPECT_TRUE(walker.walk(20, 1).ok);
}

TEST(Invariants, PegSolitaireNearMisses) {
  {
    // A move that puts a peg on ?b and frees ?a without taking either away: (free l1) and
    // (occupied l1) end up true together.
    TaskBuilder b = pegsol_like();
    auto a = b.var("?a", 0, "location"), c = b.var("?b", 1, "location");
    b.action("conjure", {a, c}, conj({b.atom("occupied", {v(a)}), b.atom("free", {v(c)})}),
             {b.add("free", {v(a)}), b.add("occupied", {v(c)})});
    EXPECT_EQ(invariants_of(b.build()).count("{(occupied ?0) (free ?0)}"), 0u);
    GroundOptions all;
    all.remove_irrelevant = false;
    GroundStatistics stats;
    const GroundTask task = ground(b.build(), &stats, all);
    EXPECT_TRUE(stats.mutex_groups.empty());
  }
  {
    // A slide that does not require ?to to be free: with ?to = ?from the add (occupied ?to)
    // wins over (not (occupied ?from)) and (free ?from) is added next to it. Nothing in the
    // precondition rules that binding out, so the delete does not balance (free ?from).
    TaskBuilder b = pegsol_like();
    auto from = b.var("?from", 0, "location"), to = b.var("?to", 1, "location");
    b.action("slide", {from, to}, b.atom("occupied", {v(from)}),
             {b.del("occupied", {v(from)}), b.del("free", {v(to)}), b.add("free", {v(from)}),
              b.add("occupied", {v(to)})});
    EXPECT_EQ(invariants_of(b.build()).count("{(occupied ?0) (free ?0)}"), 0u);
  }
}

TEST(Invariants, CandidateLimitKeepsWhatWasProved) {
  TaskBuilder b = blocks({"a"});
  b.goal(b.atom("holding", {b.obj("a")}));
  const NormalizedTask normalized = normalize(b.build());
  InvariantOptions options;
  options.max_candidates = 3;
  InvariantStatistics stats;
  const auto found = find_invariants(normalized, options, &stats);
  EXPECT_TRUE(stats.candidate_limit_reached);
  EXPECT_LE(stats.candidates, 3u);
  EXPECT_EQ(stats.proved, found.size());
}

}  // namespace
}  // namespace fleetplan::planner
