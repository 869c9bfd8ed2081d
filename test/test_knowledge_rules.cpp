// gtest (ROS-free): each rule of the paper's section II-C on constructed states and knowledge.
#include "ontological_planner/knowledge_propagator.h"
#include "ontological_planner/knowledge_rules.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>


using namespace ontological_planner::core;

namespace
{
enum : size_t
{
  kRobot = 0,
  kCar = 1,
  kWall = 2,
  kBox = 3
};

// car 1.0 x 0.5 at the origin with front (+x) and rear (-x) regions 0.5 deep
AbstractKnowledge knowledge()
{
  AbstractKnowledge k;
  k.robot = kRobot;
  k.classes = {BodyClass::Robot, BodyClass::Constrained, BodyClass::Fixed, BodyClass::Free};
  k.regions = {{kCar, "car_front", {0.75, 0.0, 0.0, 0.25, 0.25}}, {kCar, "car_rear", {-0.75, 0.0, M_PI, 0.25, 0.25}}};
  return k;
}

InstantiatedKnowledge kappa(bool front_valid, bool rear_valid, std::vector<size_t> occupants = {kCar})
{
  InstantiatedKnowledge result;
  result.region_valid = {front_valid, rear_valid};
  result.goal_occupants = std::move(occupants);
  return result;
}

const Pose2D kCarPose{0.0, 0.0, 0.0};
}  // namespace

TEST(Rule1, FixedBodiesAreNotCollisionable)
{
  EXPECT_FALSE(collisionable(knowledge(), kappa(true, true), kWall, {3, 0, 0}, 2.8, 0.0));
}

TEST(Rule2, FreeBodiesAreCollisionable)
{
  EXPECT_TRUE(collisionable(knowledge(), kappa(true, true), kBox, {-2, 2, 0}, -2.0, 1.6));
}

TEST(Rule3, ConstrainedBodyOnlyFromInsideAValidRegion)
{
  const auto k = knowledge();
  EXPECT_TRUE(collisionable(k, kappa(true, true), kCar, kCarPose, 0.7, 0.0));    // in front region
  EXPECT_TRUE(collisionable(k, kappa(true, true), kCar, kCarPose, -0.8, 0.1));   // in rear region
  EXPECT_FALSE(collisionable(k, kappa(true, true), kCar, kCarPose, 0.0, 0.45));  // at its side
  EXPECT_FALSE(collisionable(k, kappa(false, true), kCar, kCarPose, 0.7, 0.0));  // front invalid
  // the regions move with the car: rotated by 90 degrees the front region is above it
  EXPECT_TRUE(collisionable(k, kappa(true, true), kCar, {0, 0, M_PI / 2}, 0.0, 0.7));
  EXPECT_FALSE(collisionable(k, kappa(true, true), kCar, {0, 0, M_PI / 2}, 0.7, 0.0));
}

TEST(Rule4, OccupiedRegionIsInvalid)
{
  const auto kap = kappa(false, true);
  EXPECT_FALSE(regionValid(kap, 0));
  EXPECT_TRUE(regionValid(kap, 1));
  EXPECT_FALSE(regionValid(kap, 7));  // no such region
}

TEST(Rule5, TheRulesUseTheClassTheReasonerInferredIntoKappa)
{
  // rule 5 itself is the reasoner's (effective_class/3, reasoner/task.plt); kappa carries its answer
  const auto k = knowledge();
  auto blocked = kappa(true, false);
  EXPECT_EQ(effectiveClass(k, blocked, kCar), BodyClass::Constrained);  // no class in kappa: K's
  EXPECT_TRUE(collisionable(k, blocked, kCar, kCarPose, 0.7, 0.0));
  blocked.effective_class = k.classes;
  blocked.effective_class[kCar] = BodyClass::Fixed;
  EXPECT_EQ(effectiveClass(k, blocked, kCar), BodyClass::Fixed);
  EXPECT_FALSE(collisionable(k, blocked, kCar, kCarPose, 0.7, 0.0));  // even from its valid front region
  EXPECT_EQ(effectiveClass(k, blocked, kBox), BodyClass::Free);
}

TEST(Rule6, ForbiddenContactFlagInvalidatesTheState)
{
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(-1, 1);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  ContactValidityChecker checker(si, 1);
  ompl::base::ScopedState<> state(space);
  state[0] = 0.0;
  state[1] = 0.0;
  EXPECT_TRUE(checker.isValid(state.get()));
  state[1] = 1.0;
  EXPECT_FALSE(checker.isValid(state.get()));
}

TEST(Rule7, BiasGoesToTheValidRegionsOfTheConstrainedOccupier)
{
  const auto k = knowledge();
  EXPECT_EQ(biasRegions(k, kappa(true, true)), (std::vector<size_t>{0, 1}));
  EXPECT_EQ(biasRegions(k, kappa(false, true)), (std::vector<size_t>{1}));
  EXPECT_EQ(biasRegions(k, kappa(true, false)), (std::vector<size_t>{0}));
}

TEST(Rule7, StandardBiasWhenTheGoalIsFreeOrHasNoConstrainedOccupier)
{
  const auto k = knowledge();
  EXPECT_TRUE(biasRegions(k, kappa(true, true, {})).empty());       // goal free
  EXPECT_TRUE(biasRegions(k, kappa(true, true, {kBox})).empty());   // free occupier
  EXPECT_TRUE(biasRegions(k, kappa(false, false)).empty());         // no valid region
}
