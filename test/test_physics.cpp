// gtest (ROS-free): the ODE world and the knowledge-aware propagation on the paper's scene.
#include "core_fixture.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace test_support;

TEST(Physics, PushAlongTheCarAxisMovesIt)
{
  PushExperiment e(true);
  // robot in the car's rear manipulation region, driving forwards
  const auto end = e.run(0.45, 0.6, 1.0, 0.0, 1.0);
  EXPECT_TRUE(e.valid(end));
  EXPECT_GT(e.bodyCoordinate(end, "car", 0), 1.2 + 0.2);
  EXPECT_NEAR(e.bodyCoordinate(end, "car", 1), 0.6, 1e-6);
}

TEST(Physics, LateralPushDoesNotMoveTheCar)
{
  for (const bool knowledge : {true, false})
  {
    PushExperiment e(knowledge);
    const auto end = e.run(1.2, 0.13, 0.0, 1.0, 1.0);
    EXPECT_NEAR(e.bodyCoordinate(end, "car", 0), 1.2, 1e-3) << "knowledge " << knowledge;
    // the slider's joint compliance (CFM) lets it give 15 um under the 30 N push
    EXPECT_NEAR(e.bodyCoordinate(end, "car", 1), 0.6, 1e-4) << "knowledge " << knowledge;
  }
}

TEST(Physics, LateralContactIsForbiddenWithKnowledgeOnly)
{
  PushExperiment with(true);
  EXPECT_FALSE(with.valid(with.run(1.2, 0.13, 0.0, 1.0, 1.0)));
  PushExperiment without(false);
  EXPECT_TRUE(without.valid(without.run(1.2, 0.13, 0.0, 1.0, 1.0)));
}

TEST(Physics, RobotWallContactIsInvalid)
{
  for (const bool knowledge : {true, false})
  {
    PushExperiment e(knowledge);
    EXPECT_FALSE(e.valid(e.run(-2.7, 0.0, -1.0, 0.0, 0.5))) << "knowledge " << knowledge;
    EXPECT_TRUE(e.valid(e.run(-2.0, 0.0, 1.0, 0.0, 0.5))) << "knowledge " << knowledge;
  }
}

TEST(Physics, StateCopyRestoreIsBitIdentical)
{
  PushExperiment e(true);
  const auto moved = e.run(0.45, 0.6, 1.0, 0.3, 0.7);
  PhysicsWorld& physics = e.setup->physics();
  const double* written = moved->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  std::vector<double> read(physics.stateDimension());
  physics.writeState(written);
  physics.readState(read.data());
  EXPECT_EQ(std::memcmp(written, read.data(), read.size() * sizeof(double)), 0);
}

TEST(Physics, SameStateAndControlsGiveTheSameTrajectory)
{
  PushExperiment e(true);
  const auto a = e.run(0.45, 0.6, 0.8, 0.1, 1.5);
  e.run(-1.0, -1.0, -0.5, 0.5, 0.5);  // something else in between
  const auto b = e.run(0.45, 0.6, 0.8, 0.1, 1.5);
  EXPECT_EQ(std::memcmp(a->as<ompl::base::RealVectorStateSpace::StateType>()->values,
                        b->as<ompl::base::RealVectorStateSpace::StateType>()->values,
                        e.setup->physics().stateDimension() * sizeof(double)),
            0);
}

TEST(Physics, FreeRobotMotionReachesTheCommandedSpeed)
{
  PushExperiment e(false);
  const auto end = e.run(-2.0, -1.0, 1.0, 0.0, 1.0);
  EXPECT_NEAR(e.bodyCoordinate(end, "robot", 7), 1.0, 1e-3);
  EXPECT_GT(e.bodyCoordinate(end, "robot", 0), -2.0 + 0.8);
}
