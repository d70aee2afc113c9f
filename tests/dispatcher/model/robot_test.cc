#include <gtest/gtest.h>

#include <string>

#include "dispatcher/model/robot.h"

namespace fleetplan::dispatcher {
namespace {

// docs/method.md: Available = no action or waiting; InNormal / InEmergency = executing (or
// travelling to) an action of a normal / emergency task.
TEST(AvailabilityTest, FollowsMethod) {
  EXPECT_EQ(availability(RobotState::kIdle, 1), Availability::kAvailable);
  EXPECT_EQ(availability(RobotState::kWaiting, 1), Availability::kAvailable);
  EXPECT_EQ(availability(RobotState::kWaiting, 2), Availability::kAvailable);
  EXPECT_EQ(availability(RobotState::kExecuting, 1), Availability::kInNormal);
  EXPECT_EQ(availability(RobotState::kExecuting, 2), Availability::kInEmergency);
  EXPECT_EQ(availability(RobotState::kTravelling, 1), Availability::kInNormal);
  EXPECT_EQ(availability(RobotState::kTravelling, 2), Availability::kInEmergency);
  EXPECT_EQ(availability(RobotState::kFailed, 1), Availability::kInEmergency);  // bids on nothing
  EXPECT_EQ(std::string(to_string(Availability::kInNormal)), "InNormal");
  EXPECT_EQ(std::string(to_string(RobotState::kWaiting)), "waiting");
}

TEST(RobotTest, CapabilitiesAndSuitability) {
  Robot robot;
  robot.capabilities = {{"move", 0.8}};
  robot.speed = 0;
  EXPECT_TRUE(robot.can("move"));
  EXPECT_FALSE(robot.can("pick"));
  EXPECT_DOUBLE_EQ(robot.suitability("move"), 0.8);
  EXPECT_DOUBLE_EQ(robot.suitability("pick"), 0.0);
  EXPECT_TRUE(robot.is_fixed());
}

}  // namespace
}  // namespace fleetplan::dispatcher
