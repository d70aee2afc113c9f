#include "planner/lifted_task.h"

#include <gtest/gtest.h>

namespace fleetplan::planner {
namespace {

// object <- vehicle <- truck, object <- place
LiftedTask small_hierarchy() {
  LiftedTask t;
  t.types = {{"object", -1}, {"vehicle", 0}, {"truck", 1}, {"place", 0}};
  t.objects = {{"t1", 2, false}, {"depot", 3, true}, {"v1", 1, false}};
  t.predicates = {{"at", {}, false}};
  t.index_objects_by_type();
  return t;
}

TEST(LiftedTask, SubtypesFollowParents) {
  const LiftedTask t = small_hierarchy();
  EXPECT_TRUE(t.is_subtype(2, 1));
  EXPECT_TRUE(t.is_subtype(2, 0));
  EXPECT_FALSE(t.is_subtype(1, 2));
  EXPECT_FALSE(t.is_subtype(3, 1));
}

TEST(LiftedTask, ObjectsOfTypeIncludeSubtypes) {
  const LiftedTask t = small_hierarchy();
  EXPECT_EQ(t.objects_of_type[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(t.objects_of_type[1], (std::vector<int>{0, 2}));
  EXPECT_EQ(t.objects_of_type[2], (std::vector<int>{0}));
  EXPECT_EQ(t.objects_of_type[3], (std::vector<int>{1}));
}

TEST(LiftedTask, FitsEitherType) {
  const LiftedTask t = small_hierarchy();
  EXPECT_TRUE(t.fits(1, {2, 3}));  // depot is a place
  EXPECT_FALSE(t.fits(2, {2, 3}));  // v1 is a vehicle but not a truck
}

TEST(LiftedTask, FindByNameAndPrint) {
  const LiftedTask t = small_hierarchy();
  EXPECT_EQ(t.find_object("depot"), 1);
  EXPECT_EQ(t.find_object("nowhere"), -1);
  EXPECT_EQ(t.find_type("truck"), 2);
  EXPECT_EQ(to_string(t, GroundAtom{0, {0, 1}}), "(at t1 depot)");
}

}  // namespace
}  // namespace fleetplan::planner
