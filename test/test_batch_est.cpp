// gtest (ROS-free): the planner behind "EST" is OMPL's EST with one world; with several it grows one tree of true
// propagations, the same for a seed.
#include "core_fixture.h"
#include "ontological_planner/batch_est.h"
#include "ontological_planner/motion_planner.h"

#include <ompl/control/planners/est/EST.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

using namespace test_support;

namespace
{
TreeProblem::Make batchEst()
{
  return [](const ompl::control::SpaceInformationPtr& si,
            const std::vector<ompl::control::SpaceInformationPtr>& propagators) {
    return std::make_shared<BatchEST>(si, propagators, true);
  };
}
}  // namespace

TEST(BatchEST, WithOneWorldItGrowsTheTreeOfOmplsEST)
{
  const Scene clutter = loadScene(kSource + "/scenes/clutter_4/scene.yaml");
  for (const bool knowledge : {true, false})
    for (const unsigned int seed : {1u, 2u})
    {
      const std::string what = std::string(knowledge ? "knowledge" : "baseline") + " seed " + std::to_string(seed);
      TreeProblem ompl_est(clutter, knowledge, seed, 1, [](const auto& si, const auto&) {
        return std::make_shared<ompl::control::EST>(si);
      });
      TreeProblem batch_est(clutter, knowledge, seed, 1, batchEst());
      ASSERT_EQ(ompl_est.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << what;
      EXPECT_EQ(batch_est.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << what;
      EXPECT_EQ(batch_est.treeStates(), ompl_est.treeStates()) << what;
      EXPECT_EQ(batch_est.path(), ompl_est.path()) << what;
    }
}

TEST(BatchEST, APropagatorOverAnotherWorldIsRefused)
{
  PlanningSetup room(paperRoom(), reasoner(), PlanningOptions());
  const Scene clutter_8 = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  PlanningSetup clutter(clutter_8, reasoner(), PlanningOptions());
  EXPECT_THROW(BatchEST(room.spaceInformation(), {room.spaceInformation(), clutter.spaceInformation()}, true),
               std::invalid_argument);
}

TEST(BatchEST, TwoWorldsGrowOneTreeTheSameForASeedEachEdgeItsControlPropagated)
{
  ASSERT_TRUE(odeRandomPerThread());
  const Scene clutter = loadScene(kSource + "/scenes/clutter_4/scene.yaml");
  for (const bool knowledge : {true, false})
  {
    const std::string what = knowledge ? "knowledge" : "baseline";
    TreeProblem first(clutter, knowledge, 3, 2, batchEst());
    TreeProblem again(clutter, knowledge, 3, 2, batchEst());
    ASSERT_EQ(first.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << what;
    EXPECT_EQ(first.treeStates(), again.treeStates()) << what;
    EXPECT_EQ(first.path(), again.path()) << what;
    expectEdgesArePropagations(*first.setups.front(), 10, what);
  }
}

TEST(BatchEST, TwoThreadsOfARequestGrowOneTreeAndAnswerWithItsSeed)
{
  ASSERT_TRUE(odeRandomPerThread());
  expectTwoThreadsAnswerTheSameTwice(paperRoom(), "EST", 2);
}
