// Grounds the instances of the shared benchmark suite (../shared/baselines/suite.tsv) and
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

// Instances where our count is knowingly more than 10% off Fast Downward's.
const std::map<std::string, std::string> kExceptions = {
    // Fast Downward's mutex invariants prove (holding x) and (clear x) exclusive and drop
    // (stack x x) and, with (on x x) then unreachable, (unstack x x): 2n operators for n
    // blocks. We do no mutex reasoning; the share falls below 10% from 11 blocks on.
    {"blocks/probBLOCKS-4-1.pddl", "mutex"},
    {"blocks/probBLOCKS-6-2.pddl", "mutex"},
    {"blocks/probBLOCKS-7-2.pddl", "mutex"},
    {"blocks/probBLOCKS-9-0.pddl", "mutex"},
    {"blocks/probBLOCKS-10-1.pddl", "mutex"},
    // The same for a hoist lifting a crate from itself / dropping it onto itself.
    {"depot/p01.pddl", "mutex"},
    // Barman: operators whose precondition is mutex for Fast Downward's invariants.
    {"barman-sat11-strips/pfile06-022.pddl", "mutex"},
    {"barman-sat11-strips/pfile06-024.pddl", "mutex"},
    {"barman-sat11-strips/pfile07-028.pddl", "mutex"},
    {"barman-sat11-strips/pfile08-030.pddl", "mutex"},
    {"barman-sat11-strips/pfile08-032.pddl", "mutex"},
    {"barman-sat11-strips/pfile09-035.pddl", "mutex"},
    {"barman-sat11-strips/pfile10-040.pddl", "mutex"},
    {"barman-sat11-strips/pfile10-039.pddl", "mutex"},
    // Fast Downward keeps identical copies of (stop f) from the disjunctive precondition's
    // split (4 per floor here); we merge duplicates.
    {"miconic-fulladl/f1-0.pddl", "duplicates"},
    // Fast Downward has 7 operators fewer (31 of our 38; h^2 finds none of them never
    // applicable); not explained yet. Exact on the 7 larger rovers instances.
    {"rovers/p02.pddl", "unexplained"},
};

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

class Suite : public ::testing::Test {
 protected:
  void SetUp() override {
    shared_ = FLEETPLAN_SHARED_DIR;
    if (!fs::exists(shared_ / "baselines" / "suite.tsv")) {
      GTEST_SKIP() << "no shared benchmark data at " << shared_;
    }
    for (const auto& r : read_tsv(shared_ / "baselines" / "fd-lama.tsv")) {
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
    for (const auto& row : read_tsv(shared_ / "baselines" / "suite.tsv")) {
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
    } else if (exception->second == "mutex") {
      // Without mutex pruning we can only have more; with h^2 pruning (stronger than Fast
      // Downward's invariants) no more than Fast Downward.
      EXPECT_GE(ratio, 1.0) << task.num_operators() << " vs " << ref.ops;
      EXPECT_LE(ratio, 1.3) << task.num_operators() << " vs " << ref.ops;
      GroundOptions h2;
      h2.h2_pruning = true;
      EXPECT_LE(ground(lifted, nullptr, h2).num_operators(), ref.ops);
    } else if (exception->second == "unexplained") {
      EXPECT_LE(ratio, 1.25) << task.num_operators() << " vs " << ref.ops;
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
    const GroundTask full = ground(lifted, nullptr, all);
    const auto r = testing::PlanReplayer(full).run(plan, false);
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

}  // namespace
}  // namespace fleetplan::planner
