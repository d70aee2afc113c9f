// The engine's parts alone (engine.h): the offers and rounds part and the faults part, each
// driven through its own interface over a run state built by hand - no engine, no event loop.
#include <gtest/gtest.h>

#include <deque>
#include <string>
#include <vector>

#include "builders.h"
#include "dispatcher/sim/faults.h"
#include "dispatcher/sim/offers.h"

namespace fleetplan::dispatcher::sim_detail {
namespace {

using testing::act;
using testing::arm;
using testing::mobile;

// A run state with one offered action per Action of `actions` (each its own group), for the
// robots of `scenario`, and the parts that read it.
class OffersTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_.robots = {mobile("amr", 0, 0, 1, {{"move", 0.8}}), arm("arm", 10, 0, 1.5)};
    robots_.resize(scenario_.robots.size());
    for (int r = 0; r < static_cast<int>(robots_.size()); ++r) {
      robots_[r].position = scenario_.robots[r].start;
    }
    task_.id = "t";
    scenario_.tasks = {task_};
    tasks_.resize(1);
  }

  // Offers part over the state above, under `policy`.
  Offers make_offers(const std::string& policy) {
    Offers offers{
        Offers::View{scenario_, now_, actions_, robots_, temporal_, estimates_,
                     [this](int r) { return robots_[r].position; }, [](int) { return true; },
                     [this](int r) { return robots_[r].state != RobotState::kFailed; }},
        make_policy(policy), 0.01};
    for (int r = 0; r < static_cast<int>(robots_.size()); ++r) offers.index_robot(r);
    return offers;
  }

  // One action of task 0 as its own group, on offer; returns its id.
  int add_action(Offers& offers, const Action& action) {
    stored_.push_back(action);
    ActionState state;
    state.action = &stored_.back();
    state.remaining = action.duration;
    state.status = ActionStatus::kOpen;
    const int id = static_cast<int>(actions_.size());
    state.group_rep = id;
    state.group = {id};
    state.capability_ids = {offers.capability_id(action.capability)};
    actions_.push_back(state);
    tasks_[0].actions.push_back(id);
    return id;
  }

  Scenario scenario_;
  Task task_;
  double now_ = 0;
  std::deque<Action> stored_;  // stable addresses for ActionState::action
  std::vector<ActionState> actions_;
  std::vector<RobotRun> robots_;
  std::vector<TaskRun> tasks_;
  TemporalDemands temporal_{
      TemporalDemands::View{scenario_, actions_, robots_, tasks_, [](int) { return true; }}};
  Estimates estimates_{Estimates::View{scenario_, now_, actions_, robots_, tasks_,
                                       [this](int r) { return robots_[r].position; },
                                       [](int) { return true; }, [](int) { return true; }}};
};

TEST_F(OffersTest, WhoCanEverDoAGroupAndWhyNobodyCan) {
  Offers offers = make_offers("greedy");
  const int drive = add_action(offers, act("drive", "move", 5, 5, 1));
  const int pick = add_action(offers, act("pick", "pick", 10, 1, 1));
  const int far_pick = add_action(offers, act("pick2", "pick", 30, 0, 1));
  const int weld = add_action(offers, act("weld", "weld", 0, 0, 1));
  EXPECT_EQ(offers.compute(drive), "");
  EXPECT_EQ(actions_[drive].suitability, (std::vector<double>{0.8, 0.0}));
  EXPECT_EQ(offers.compute(pick), "");
  EXPECT_EQ(actions_[pick].suitability, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(offers.compute(far_pick), "out of reach of every capable fixed robot");
  EXPECT_EQ(offers.compute(weld), "no robot has capability weld");
  // Off the offer, its per-robot vector is freed, not only emptied (8 KB with 1000 robots).
  offers.taken(drive);
  EXPECT_EQ(actions_[drive].suitability.capacity(), 0u);
  // The arm goes out of service for good: nobody in service can pick, and the reason says who.
  robots_[1].state = RobotState::kFailed;
  EXPECT_EQ(offers.compute(pick), "no robot in service has capability pick (out of service: arm)");
}

TEST_F(OffersTest, ARobotThatJoinsCanTakeWhatIsOnOffer) {
  Offers offers = make_offers("greedy");
  const int weld = add_action(offers, act("weld", "weld", 2, 2, 1));
  EXPECT_NE(offers.compute(weld), "");
  offers.open(weld);
  scenario_.robots.push_back(mobile("welder", 1, 1, 1, {{"weld", 0.5}}));
  robots_.emplace_back();
  robots_.back().position = scenario_.robots.back().start;
  offers.index_robot(2);
  offers.robot_joined(2);
  EXPECT_EQ(actions_[weld].suitability, (std::vector<double>{0.0, 0.0, 0.5}));
  EXPECT_TRUE(offers.recheck().empty());
}

TEST_F(OffersTest, ARoundOffersWhatIsOpenToWhoCanDoItAndDropsWhatIsNot) {
  Offers offers = make_offers("greedy");
  const int drive = add_action(offers, act("drive", "move", 3, 4, 1));
  const int pick = add_action(offers, act("pick", "pick", 10, 1, 1));
  const int done = add_action(offers, act("done", "move", 1, 1, 1));
  for (int id : {drive, pick, done}) {
    ASSERT_EQ(offers.compute(id), "");
    offers.open(id);
  }
  actions_[done].status = ActionStatus::kDone;
  const Offers::Round round = offers.run(/*may_defer=*/false);
  ASSERT_TRUE(round.held);
  EXPECT_EQ(offers.open_reps(), (std::vector<int>{drive, pick}));  // the done one left
  ASSERT_EQ(round.problem.actions.size(), 2u);
  ASSERT_EQ(round.problem.robots.size(), 2u);
  EXPECT_DOUBLE_EQ(round.problem.distance(0, 0), 5.0);  // amr at (0, 0) to (3, 4)
  EXPECT_DOUBLE_EQ(round.problem.suitability(1, 0), 0.0);
  ASSERT_EQ(round.answer.robot_of_action.size(), 2u);
  EXPECT_EQ(round.problem.robots[round.answer.robot_of_action[0]].robot, 0);
  EXPECT_EQ(round.problem.robots[round.answer.robot_of_action[1]].robot, 1);
}

TEST_F(OffersTest, NoRoundWithoutAnythingOnOffer) {
  Offers offers = make_offers("auction-paper");
  EXPECT_FALSE(offers.run(false).held);
  const int drive = add_action(offers, act("drive", "move", 3, 4, 1));
  offers.open(drive);
  actions_[drive].status = ActionStatus::kHeld;  // assigned meanwhile
  EXPECT_FALSE(offers.run(false).held);
  EXPECT_FALSE(offers.any_open());
}

TEST(FaultsTest, TheRobotThatKeptPartlyDoneWorkResumesItAndAnybodyElseStartsAfresh) {
  Faults faults;
  faults.executed(3, 7);  // the first attempt's bar
  faults.keep(3, /*robot=*/1, 2.5);
  const Faults::Attempt again = faults.begin(3, 1);
  EXPECT_TRUE(again.resumes);
  EXPECT_DOUBLE_EQ(again.remaining, 2.5);
  EXPECT_TRUE(again.lost.empty());
  faults.executed(3, 9);
  faults.keep(3, 1, 1.0);
  const Faults::Attempt other = faults.begin(3, 0);  // another robot: both bars are lost work
  EXPECT_FALSE(other.resumes);
  EXPECT_EQ(other.lost, (std::vector<int>{7, 9}));
  EXPECT_TRUE(faults.lost(3).empty());
  EXPECT_TRUE(faults.lost(42).empty());  // nothing was ever kept for it
}

TEST(FaultsTest, WorkKeptForARobotThatLeavesIsDropped) {
  Faults faults;
  faults.executed(0, 1);
  faults.keep(0, 2, 4.0);
  faults.drop(0, /*robot=*/5);  // not its work: kept
  EXPECT_TRUE(faults.begin(0, 2).resumes);
  faults.keep(0, 2, 4.0);
  faults.drop(0, 2);
  const Faults::Attempt fresh = faults.begin(0, 2);
  EXPECT_FALSE(fresh.resumes);
  EXPECT_EQ(fresh.lost, (std::vector<int>{1}));
  // The run ends with it not done: the bars of the attempts since are lost.
  faults.executed(0, 6);
  EXPECT_EQ(faults.lost(0), (std::vector<int>{6}));
}

TEST(FaultsTest, ARobotMayServeWhileAReturnIsToCome) {
  Faults faults;
  EXPECT_FALSE(faults.returning(4));
  faults.expect_return(4);
  faults.expect_return(4);
  faults.returned(4);
  EXPECT_TRUE(faults.returning(4));
  faults.returned(4);
  faults.returned(4);  // never below none
  EXPECT_FALSE(faults.returning(4));
  faults.expect_return(4);
  faults.forget_robot(4);  // joins again afresh
  EXPECT_FALSE(faults.returning(4));
}

}  // namespace
}  // namespace fleetplan::dispatcher::sim_detail
