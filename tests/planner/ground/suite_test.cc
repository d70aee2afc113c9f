// Grounds the instances of the benchmark suite (bench/baselines/suite.tsv, ../shared's files) and
// checks them against Fast Downward's results (fd-lama.tsv): operator counts within 10%, and
// every plan Fast Downward found (VAL-validated) replays on our ground task with its cost.
//
// Only instances whose Fast Downward task has at most kMaxOperators operators are grounded, to
// keep the test at a few seconds; bench/ground covers the whole suite.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "planner/ground/grounder.h"
#include "planner/pddl/front_end.h"
#include "tests/planner/ground/plan_replay.h"

namespace fleetplan::planner {
namespace {

namespace fs = std::filesystem;
constexpr double kMaxOperators = 5000;

// Instances where our count is knowingly more than 10% off Fast Downward's. The mutex cases
// (blocks, depot p01, barman) are gone with invariant synthesis (mutex_groups.h); rovers p02
// (38 vs 31) was relevance: Fast Downward's causal graph has pre->eff arcs only, so taking an
// image with a camera whose mode no goal asks for is irrelevant to it (relevance.h).
const std::map<std::string, std::string> kExceptions = {
    // Fast Downward keeps identical copies of (stop f) from the disjunctive precondition's
    // split (4 per floor here); we merge duplicates.
    {"miconic-fulladl/f1-0.pddl", "duplicates"},
};

// Random walks that check the mutex groups on instances up to this size.
constexpr double kMaxWalkOperators = 2000;

std::vector<std::vector<std::string>> read_tsv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) cells.push_back(cell);
    if (cells.size() >= 3) rows.push_back(cells);
  }
  return rows;
}

struct Reference {
  std::string status;
  double ops = -1, cost = -1;
};

// The reference figures are the repository's copy; the instances are ../shared's.
const fs::path kBaselines = fs::path(FLEETPLAN_SOURCE_DIR) / "bench" / "baselines";

class Suite : public ::testing::Test {
 protected:
  void SetUp() override {
    shared_ = FLEETPLAN_SHARED_DIR;
    if (!fs::exists(shared_ / "benchmarks")) {
      GTEST_SKIP() << "no shared benchmark data at " << shared_;
    }
    for (const auto& r : read_tsv(kBaselines / "fd-lama.tsv")) {
      if (r.size() < 10) continue;
      auto number = [](const std::string& s) {
        return s.empty() || s == "-" ? -1.0 : std::stod(s);
      };
      reference_[r[1]] = {r[3], number(r[9]), number(r[8])};
    }
  }

  template <typename F>
  void for_each_instance(F&& check) {
    int grounded = 0;
    for (const auto& row : read_tsv(kBaselines / "suite.tsv")) {
      const auto it = reference_.find(row[2]);
      if (it == reference_.end() || it->second.ops < 0 || it->second.ops > kMaxOperators) continue;
      SCOPED_TRACE(row[2]);
      const fs::path bench = shared_ / "benchmarks";
      const LiftedTask lifted =
          pddl::load_task((bench / row[1]).string(), (bench / row[2]).string(), {}, nullptr);
      check(row, it->second, lifted);
      ++grounded;
    }
    EXPECT_GT(grounded, 200);
  }

  fs::path shared_;
  std::map<std::string, Reference> reference_;
};

TEST_F(Suite, OperatorCountsMatchFastDownward) {
  for_each_instance([&](const auto& row, const Reference& ref, const LiftedTask& lifted) {
    const GroundTask task = ground(lifted);
    const double ratio = task.num_operators() / ref.ops;
    const auto exception = kExceptions.find(row[2]);
    if (exception == kExceptions.end()) {
      EXPECT_LE(std::abs(ratio - 1), 0.10) << task.num_operators() << " vs " << ref.ops;
    } else {
      EXPECT_LT(ratio, 1.0) << task.num_operators() << " vs " << ref.ops;
    }
  });
}

TEST_F(Suite, FastDownwardPlansReplay) {
  for_each_instance([&](const auto& row, const Reference& ref, const LiftedTask& lifted) {
    if (ref.status != "solved") return;
    const std::string name = fs::path(row[2]).stem().string();
    const fs::path plan_file = shared_ / "baselines" / "plans" / row[0] / (name + ".plan");
    if (!fs::exists(plan_file)) return;
    const auto plan = testing::read_plan(plan_file.string());
    ASSERT_FALSE(plan.empty());

    // Without relevance pruning every step must exist and apply, at Fast Downward's cost.
    GroundOptions all;
    all.remove_irrelevant = false;
    GroundStatistics stats;
    const GroundTask full = ground(lifted, &stats, all);
    // Fast Downward's plan visits reachable states only: no mutex group may break on it.
    testing::PlanReplayer replayer(full);
    replayer.check_mutex_groups(&stats.mutex_groups);
    const auto r = replayer.run(plan, false);
    EXPECT_TRUE(r.ok) << r.error;
    if (r.ok && ref.cost >= 0) {
      EXPECT_EQ(r.cost, static_cast<long>(ref.cost));
    }

    // Pruned: steps of removed operators are skipped, and the goal must still be reached.
    const GroundTask pruned = ground(lifted);
    const auto p = testing::PlanReplayer(pruned).run(plan, true);
    EXPECT_TRUE(p.ok) << p.error << " (" << p.skipped << " steps skipped)";

    // The same for the stronger, polarity-aware relevance analysis.
    GroundOptions polarity;
    polarity.polarity_relevance = true;
    const GroundTask strong = ground(lifted, nullptr, polarity);
    EXPECT_LE(strong.num_operators(), pruned.num_operators());
    const auto q = testing::PlanReplayer(strong).run(plan, true);
    EXPECT_TRUE(q.ok) << q.error << " (" << q.skipped << " steps skipped)";
  });
}

// The mutex groups are sound: random walks (delete effects included) never make two facts of
// one group true together. Mutex pruning must not remove an operator a walk could apply, which
// the walk on the unpruned task checks too.
TEST_F(Suite, MutexGroupsHoldOnRandomWalks) {
  std::size_t groups = 0;
  for_each_instance([&](const auto& /*row*/, const Reference& ref, const LiftedTask& lifted) {
    if (ref.ops > kMaxWalkOperators) return;
    GroundOptions all;
    all.remove_irrelevant = false;
    all.mutex_pruning = false;
    GroundTask unpruned = ground(lifted, nullptr, all);
    all.mutex_pruning = true;
    GroundStatistics stats;
    const GroundTask full = ground(lifted, &stats, all);
    groups += stats.mutex_groups.size();
    // The unpruned task has every fact of the pruned one (it has more operators): carry the
    // groups over by name.
    std::map<std::string, FactId> id_of;
    for (FactId f = 0; f < unpruned.num_facts(); ++f) id_of[unpruned.facts[f].name] = f;
    std::vector<std::vector<FactId>> carried;
    for (const auto& group : stats.mutex_groups) {
      carried.emplace_back();
      for (FactId f : group) {
        const auto it = id_of.find(full.facts[f].name);
        ASSERT_NE(it, id_of.end()) << full.facts[f].name;
        carried.back().push_back(it->second);
      }
    }
    testing::PlanReplayer walker(unpruned);
    walker.check_mutex_groups(&carried);
    for (unsigned seed = 1; seed <= 2; ++seed) {
      const auto w = walker.walk(60, seed);
      EXPECT_TRUE(w.ok) << w.error;
    }
  });
  EXPECT_GT(groups, 1000u);
}

}  // namespace
}  // namespace fleetplan::planner
