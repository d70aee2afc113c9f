// No configuration may call a task with a known plan unsolvable. Search proves unsolvability
// only through the heuristics' dead ends (and the relaxed reachability check before search), so
// for every instance with a plan and every configuration of planner_configs.h:
// - the plan replays through StateModel, the transition system search explores, on the
//   grounding the planner searches (and, every step kept, on the unpruned grounding);
// - no heuristic the configuration builds, evaluated as its search evaluates it, calls a state
//   along the plan a dead end: a plan leads from it to the goal, so a safe heuristic cannot;
// - on the smallest repository instance of each domain, run_planner() itself finds a valid plan
//   or hits the time limit, never Unsolvable.
// Instances: problems/DOMAIN/NAME.plan beside NAME.pddl, and Fast Downward's plans of the
// shared suite (../shared/baselines/plans, skipped when absent). One test per domain.
#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <limits>
#include <set>
#include <unordered_set>

#include "planner/check/instances.h"
#include "planner/errors.h"
#include "planner/ground/grounder.h"
#include "planner/heuristics/relaxation_heuristic.h"
#include "planner/pddl/front_end.h"
#include "planner/search/heuristic_set.h"
#include "planner/search/plan_output.h"
#include "planner/search/planner_configs.h"
#include "planner/search/state_model.h"
#include "planner/search/state_registry.h"
#include "planner/validate/validator.h"
#include "tests/planner/ground/plan_replay.h"
#include "tests/planner/heuristics/test_tasks.h"
#include "tests/planner/validate/corpus_check.h"

namespace fleetplan::planner::testing {
namespace {

namespace fs = std::filesystem;

// Per configuration on the repository's instances (anytime lama runs to it unless it proves its
// plan optimal first; A* runs out of it on the larger psr-middle tasks).
constexpr double kSearchSeconds = 1;

// Under AddressSanitizer (.ci/sanitize) the run is after memory errors, and building and
// evaluating the heuristics is ten times slower there: smaller budgets below.
#if defined(__SANITIZE_ADDRESS__)
#define FLEETPLAN_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FLEETPLAN_ASAN 1
#endif
#endif
#ifdef FLEETPLAN_ASAN
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// On the shared suite, only tasks with at most this many operators (as the grounder's suite test)
// have their configurations checked, and in a domain without any, its smallest task: building
// the heuristics of all configurations (14 landmark graphs) on the largest tasks takes minutes.
constexpr int kMaxOperators = kSanitized ? 1000 : 5000;

// Operators times plan states evaluated per configuration phase, at most: every heuristic of
// every configuration at every state of the longest plans on the largest tasks of the shared
// suite takes over ten minutes (LM-cut mostly). Beyond it only every k-th state is evaluated.
constexpr std::size_t kEvaluationBudget = kSanitized ? 10000 : 50000;

std::string label(const SuiteInstance& instance) {
  return instance.domain + "/" + fs::path(instance.problem_file).stem().string();
}

// The repository's problems (planner/check/instances.h) that have a NAME.plan beside them.
std::vector<SuiteInstance> repo_instances() {
  std::vector<SuiteInstance> out;
  for (const check::BenchmarkInstance& i :
       check::find_instances(FLEETPLAN_SOURCE_DIR, std::numeric_limits<int>::max())) {
    fs::path plan_file = i.problem_file;
    plan_file.replace_extension(".plan");
    if (!fs::exists(plan_file)) continue;
    out.push_back({i.domain, i.domain_file.string(), i.problem_file.string(), plan_file.string()});
  }
  return out;
}

const std::vector<SuiteInstance>& repo() {
  static const std::vector<SuiteInstance> instances = repo_instances();
  return instances;
}

const std::vector<SuiteInstance>& suite() {
  static const std::vector<SuiteInstance> instances = suite_with_plans(FLEETPLAN_SHARED_DIR);
  return instances;
}

// A known plan replayed through StateModel.
struct Replay {
  std::vector<std::vector<StateWord>> states;  // the initial state, then one per step taken
  std::vector<OperatorId> operators;           // the operators of the steps taken
  std::vector<std::size_t> steps;              // their positions in the plan (from 0)
  int skipped = 0;
  std::string error;  // empty: every step taken applied and the goal holds at the end
};

std::string step_text(const std::vector<std::string>& plan, std::size_t k) {
  return "step " + std::to_string(k + 1) + " " + plan[k];
}

// Each step must name an applicable operator (names as read_plan gives them: lower case, single
// blanks, as the grounder prints them). With skip_missing, a step that names no operator of the
// task at all is skipped.
Replay replay(const GroundTask& task, const std::vector<std::string>& plan, bool skip_missing) {
  StateModel model(task);
  std::unordered_set<std::string> names;
  for (const GroundOperator& op : task.operators) names.insert(op.name);
  Replay r;
  r.states.push_back(model.initial_state());
  std::vector<OperatorId> applicable;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    if (!names.contains(plan[k])) {
      if (skip_missing) {
        ++r.skipped;
        continue;
      }
      r.error = step_text(plan, k) + ": no operator of that name";
      return r;
    }
    const StateView state(r.states.back());
    applicable.clear();
    model.applicable_operators(state, applicable);
    const auto op = std::find_if(applicable.begin(), applicable.end(),
                                 [&](OperatorId o) { return task.operators[o].name == plan[k]; });
    if (op == applicable.end()) {
      r.error = step_text(plan, k) + ": not applicable";
      return r;
    }
    std::vector<StateWord> next(model.words_per_state());
    model.apply(state, *op, next);
    r.states.push_back(std::move(next));
    r.operators.push_back(*op);
    r.steps.push_back(k);
  }
  if (!model.is_goal(StateView(r.states.back()))) {
    r.error = "the goal does not hold at the end (" + std::to_string(r.skipped) +
              " steps naming no operator skipped)";
  }
  return r;
}

// What evaluating heuristics along a replay found.
struct DeadEndCheck {
  std::string dead_end;  // the first state one of them calls a dead end, described; empty: none
  int evaluated = 0;     // states evaluated
};

// Evaluates `heuristics` on the states of `replay` as search does: through a HeuristicSet, with
// preferred operators when the search asks for them, state ids from a StateRegistry and every
// transition notified (landmark count is path-dependent). Only every `stride`-th state is
// evaluated, and the last one; the transitions are all notified.
DeadEndCheck check_heuristics(const GroundTask& task, const std::vector<Heuristic*>& heuristics,
                              const std::vector<Heuristic*>& preferred, const Replay& replay,
                              const std::vector<std::string>& plan, std::size_t stride = 1) {
  DeadEndCheck check;
  HeuristicSet set(heuristics, preferred, task.num_operators());
  StateRegistry registry(task.num_facts());
  StateId parent = kNoState;
  for (std::size_t i = 0; i < replay.states.size(); ++i) {
    const StateId id = registry.insert(replay.states[i]).first;
    if (i == 0) {
      set.notify_initial_state(registry.get(id), id);
    } else {
      set.notify_transition(parent, replay.operators[i - 1], registry.get(id), id);
    }
    parent = id;
    if (i % stride != 0 && i + 1 != replay.states.size()) continue;
    ++check.evaluated;
    if (set.evaluate(registry.get(id), id, set.uses_preferred())) continue;
    const std::string where = i == 0 ? std::string("the initial state")
                                     : "the state after " + step_text(plan, replay.steps[i - 1]);
    check.dead_end = set.dead_end_names(registry.get(id), id) + " calls " + where + " a dead end";
    break;
  }
  return check;
}

struct Coverage {
  int replayed = 0;           // instances whose plan replayed on the planner's grounding
  int instances = 0;          // of those, whose configurations were checked
  int too_large = 0;          // of those, not checked: more than max_operators operators
  int phases = 0;             // configuration phases built, summed over the instances
  long long states = 0;       // plan states, summed over the phases
  long long evaluated = 0;    // of those, evaluated by the phase's heuristics
  int skipped = 0;            // plan steps of operators the grounder removed as irrelevant
  int plans = 0, limits = 0;  // run_planner: plans found, time limits reached
};

// The heuristics of every configuration along the replay `own` of `plan` on `task`.
void check_configurations(const std::string& name, const GroundTask& task, const Replay& own,
                          const std::vector<std::string>& plan, Coverage& coverage) {
  ++coverage.instances;
  const std::size_t work = std::size_t(task.num_operators()) * own.states.size();
  const std::size_t stride = work / kEvaluationBudget + 1;
  for (const std::string& config : config_names()) {
    for (int i = 0;; ++i) {
      SearchPhase phase;
      if (!config_phase(task, config, i, phase)) break;
      const DeadEndCheck check = check_heuristics(task, phase.options.heuristics,
                                                  phase.options.preferred, own, plan, stride);
      EXPECT_EQ(check.dead_end, "") << name << ", " << config << " (phase " << i + 1 << ")";
      ++coverage.phases;
      coverage.states += static_cast<long long>(own.states.size());
      coverage.evaluated += check.evaluated;
      if (phase.repeats) break;
    }
  }
}

// run_planner() with every configuration: a plan or the time limit, never Unsolvable.
void check_search(const SuiteInstance& instance, const LiftedTask& lifted, const GroundTask& task,
                  Coverage& coverage) {
  std::set<std::vector<OperatorId>> validated;  // validating takes up to a second on psr-middle
  for (const std::string& config : config_names()) {
    PlannerOptions options;
    options.config = config;
    options.time_limit_s = kSearchSeconds;
    try {
      const PlannerResult r = run_planner(task, options);
      ++coverage.plans;
      if (!validated.insert(r.plan).second) continue;
      const std::string text = format_plan(task, r.plan);
      const ValidationReport report = validate_plan(lifted, planner::read_plan(text, config));
      EXPECT_TRUE(report.valid) << label(instance) << ", " << config << ": "
                                << report.format(lifted) << "\n"
                                << text;
    } catch (const LimitReached&) {
      ++coverage.limits;
    } catch (const Unsolvable& e) {
      ADD_FAILURE() << label(instance) << ", " << config << ": " << e.what() << ", but "
                    << instance.plan_file << " is a plan";
    }
  }
}

// Replays the plan of `instance` and, when the planner's grounding has at most `max_operators`
// operators, checks every configuration on it (and runs them with `run_search`). Returns the
// number of operators of that grounding, -1 when the plan does not replay on it.
//
// Every configuration runs on the same grounding: `fleetplan plan`, solve_files() and the
// dispatcher call ground(lifted) with the default GroundOptions whatever the configuration
// (dispatcher/app/cmd_plan.cc, planner/api/solve.h), so one grounding serves them all.
int check_instance(const SuiteInstance& instance, bool run_search, int max_operators,
                   Coverage& coverage) {
  const std::string name = label(instance);
  const LiftedTask lifted =
      pddl::load_task(instance.domain_file, instance.problem_file, {}, nullptr);
  const std::vector<std::string> plan = read_plan(instance.plan_file);
  EXPECT_FALSE(plan.empty()) << name;

  // Unpruned, the grounding must have every step of the plan.
  const GroundTask full = ground(lifted, nullptr, {.remove_irrelevant = false});
  const Replay all = replay(full, plan, false);
  EXPECT_EQ(all.error, "") << name << ", grounded without relevance pruning";

  // The planner's grounding may lack an operator of the plan only if relevance analysis removed
  // it, which needs a valid plan without it: a step that names no operator is skipped, but the
  // goal must still hold at the end (and every step kept must apply).
  const GroundTask task = ground(lifted);
  const Replay own = replay(task, plan, true);
  EXPECT_EQ(own.error, "") << name << ", the planner's grounding";
  if (!own.error.empty()) {
    // Nothing to evaluate the heuristics on, but search must still not call the task unsolvable.
    if (run_search) check_search(instance, lifted, task, coverage);
    return -1;
  }
  ++coverage.replayed;
  coverage.skipped += own.skipped;

  // What run_planner() checks before search.
  RelaxationExploration exploration(task, CostType::kOne, RelaxedOrder::task());
  EXPECT_TRUE(exploration.goal_reachable(StateView(own.states.front())))
      << name << ": the goal is unreachable in the delete relaxation";

  if (task.num_operators() > max_operators) {
    ++coverage.too_large;
  } else {
    check_configurations(name, task, own, plan, coverage);
    if (run_search) check_search(instance, lifted, task, coverage);
  }
  return task.num_operators();
}

// `run_search`: search with every configuration on the domain's smallest problem file (the
// larger ones cost most of their time limit under the optimal configurations).
void check_domain(const std::vector<SuiteInstance>& instances, const std::string& domain,
                  bool run_search, int max_operators = std::numeric_limits<int>::max()) {
  Coverage coverage;
  const SuiteInstance* smallest = nullptr;
  int smallest_operators = 0;
  const SuiteInstance* smallest_file = nullptr;
  for (const SuiteInstance& instance : instances) {
    if (instance.domain != domain) continue;
    if (smallest_file == nullptr ||
        fs::file_size(instance.problem_file) < fs::file_size(smallest_file->problem_file)) {
      smallest_file = &instance;
    }
  }
  for (const SuiteInstance& instance : instances) {
    if (instance.domain != domain) continue;
    const int operators =
        check_instance(instance, run_search && &instance == smallest_file, max_operators, coverage);
    if (operators >= 0 && (smallest == nullptr || operators < smallest_operators)) {
      smallest = &instance;
      smallest_operators = operators;
    }
  }
  // A domain whose tasks are all large is checked on its smallest one.
  if (coverage.instances == 0 && smallest != nullptr) {
    Coverage again;
    check_instance(*smallest, run_search, smallest_operators, again);
    coverage.instances = again.instances;
    coverage.phases = again.phases;
    coverage.states = again.states;
    coverage.evaluated = again.evaluated;
    --coverage.too_large;
  }
  EXPECT_GT(coverage.instances, 0);
  spdlog::info(
      "{}: {} plans replayed ({} irrelevant steps skipped); {} configurations ({} phases) checked "
      "on {} instances ({} larger ones not), {} of {} plan states evaluated{}",
      domain, coverage.replayed, coverage.skipped, config_names().size(), coverage.phases,
      coverage.instances, coverage.too_large, coverage.evaluated, coverage.states,
      run_search
          ? fmt::format("; search: {} plans, {} time limits", coverage.plans, coverage.limits)
          : "");
}

std::vector<std::string> domains(const std::vector<SuiteInstance>& instances) {
  std::set<std::string> names;
  for (const auto& i : instances) names.insert(i.domain);
  // Without ../shared there is one placeholder, so the skip shows up in the test report.
  if (names.empty()) return {"no_shared_data"};
  return {names.begin(), names.end()};
}

std::string test_name(const ::testing::TestParamInfo<std::string>& param) {
  std::string s = param.param;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

class RepoPlans : public ::testing::TestWithParam<std::string> {};

TEST_P(RepoPlans, NoConfigurationProvesThemUnsolvable) {
  check_domain(repo(), GetParam(), true);
}

INSTANTIATE_TEST_SUITE_P(Repo, RepoPlans, ::testing::ValuesIn(domains(repo())), test_name);

class SuitePlans : public ::testing::TestWithParam<std::string> {};

TEST_P(SuitePlans, NoConfigurationCallsAPlanStateADeadEnd) {
  if (suite().empty()) GTEST_SKIP() << FLEETPLAN_SHARED_DIR << "/baselines/plans is absent";
  check_domain(suite(), GetParam(), false, kMaxOperators);
}

INSTANTIATE_TEST_SUITE_P(Suite, SuitePlans, ::testing::ValuesIn(domains(suite())), test_name);

// The checks above can fail: they are not satisfied by any plan on any task.
class KnownPlansCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string root = FLEETPLAN_SOURCE_DIR;
    lifted_ = pddl::load_task(root + "/domains/gripper/domain.pddl",
                              root + "/problems/gripper/prob01.pddl", {}, nullptr);
    task_ = ground(lifted_);
    plan_ = read_plan(root + "/problems/gripper/prob01.plan");
    ASSERT_EQ(replay(task_, plan_, true).error, "");
  }

  LiftedTask lifted_;
  GroundTask task_;
  std::vector<std::string> plan_;
};

TEST_F(KnownPlansCheck, ReportsAMissingNeededOperator) {
  const auto first = std::find_if(task_.operators.begin(), task_.operators.end(),
                                  [&](const GroundOperator& op) { return op.name == plan_[0]; });
  ASSERT_NE(first, task_.operators.end());
  task_.operators.erase(first);
  // Skipping the missing step leaves a later one inapplicable or the goal unreached.
  EXPECT_NE(replay(task_, plan_, true).error, "");
  EXPECT_EQ(replay(task_, plan_, false).error, "step 1 " + plan_[0] + ": no operator of that name");
}

// Calls every state where a fact the plan's first step adds holds a dead end.
class UnsafeHeuristic : public Heuristic {
 public:
  explicit UnsafeHeuristic(FactId fact) : fact_(fact) {}
  int compute(const StateView& state, int, std::vector<OperatorId>*) override {
    return state.test(fact_) ? kDeadEnd : 0;
  }
  std::string name() const override { return "unsafe"; }

 private:
  FactId fact_;
};

TEST_F(KnownPlansCheck, ReportsAHeuristicThatCallsAPlanStateADeadEnd) {
  const Replay r = replay(task_, plan_, true);
  const GroundOperator& op = task_.operators[r.operators.front()];
  const auto add = std::find_if(op.effects.begin(), op.effects.end(),
                                [](const GroundEffect& e) { return e.is_add; });
  ASSERT_NE(add, op.effects.end());
  UnsafeHeuristic unsafe(add->fact);
  SearchPhase phase;
  ASSERT_TRUE(config_phase(task_, "lama-first", 0, phase));
  std::vector<Heuristic*> heuristics = phase.options.heuristics;
  EXPECT_EQ(check_heuristics(task_, heuristics, phase.options.preferred, r, plan_).dead_end, "");
  heuristics.push_back(&unsafe);
  EXPECT_EQ(check_heuristics(task_, heuristics, phase.options.preferred, r, plan_).dead_end,
            "unsafe calls the state after step 1 " + plan_[0] + " a dead end");
}

// The verdicts this file guards against say when they rest on the delete relaxation.
std::string unsolvable_message(const std::function<void()>& search) {
  try {
    search();
  } catch (const Unsolvable& e) {
    return e.what();
  }
  return "no Unsolvable";
}

// act needs ready and (not blocked), but prepare, the only way to ready, also blocks for good.
// Started blocked, even the delete relaxation cannot reach the goal; started free, only the
// prepared state, where it cannot either, shows that there is no plan.
GroundTask blocking_task(bool blocked_initially) {
  TaskBuilder b;
  const FactId ready = b.fact("ready"), blocked = b.fact("blocked"), done = b.fact("done");
  b.op("prepare", {}, {ready, blocked});
  b.op("act", {ready}, {done}, {}, 1, {blocked});
  b.init(blocked_initially ? std::vector<FactId>{blocked} : std::vector<FactId>{});
  b.goal({done});
  return b.build();
}

TEST(UnsolvableMessages, NameTheDeadEndsOfTheDeleteRelaxation) {
  const GroundTask free = blocking_task(false);
  const auto run = [&](const std::string& config) {
    PlannerOptions options;
    options.config = config;
    return unsolvable_message([&] { run_planner(free, options); });
  };
  EXPECT_EQ(run("gbfs-ff"),
            "proved unsolvable: search space exhausted (1 state pruned as a dead end of the "
            "delete relaxation)");
  EXPECT_EQ(run("astar-blind"), "proved unsolvable: search space exhausted");

  // run_planner's relaxed reachability check stops the blocked one before search; the searches
  // themselves name every heuristic that sees the dead end.
  const GroundTask blocked = blocking_task(true);
  const auto search = [&](const std::string& config) {
    SearchPhase phase;
    EXPECT_TRUE(config_phase(blocked, config, 0, phase));
    return unsolvable_message([&] { phase.make(blocked)->search(); });
  };
  EXPECT_EQ(search("lama-first"),  // lazy
            "proved unsolvable: the initial state is a dead end of the delete relaxation (ff, "
            "lmcount)");
  EXPECT_EQ(search("astar-hmax"),  // eager
            "proved unsolvable: the initial state is a dead end of the delete relaxation (max)");
}

}  // namespace
}  // namespace fleetplan::planner::testing
