// gtest (ROS-free): the planner behind "EST" is OMPL's EST with one world where its controls are drawn from the
// state; with several it grows one tree of true propagations, the same for a seed, without knowledge (its picks keyed
// to the draw) the tree of one world.
#include "core_fixture.h"
#include "ontological_planner/batch_est.h"
#include "ontological_planner/drawn_numbers.h"
#include "ontological_planner/motion_planner.h"

#include <ompl/control/planners/est/EST.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

using namespace test_support;

namespace
{
/** BatchEST with state-free controls (keyed picks) or with controls from the state (OMPL's picks). */
TreeProblem::Make batchEstWith(bool state_free_controls)
{
  return [state_free_controls](const ompl::control::SpaceInformationPtr& si,
                               const std::vector<ompl::control::SpaceInformationPtr>& propagators) {
    return std::make_shared<BatchEST>(si, propagators, true, state_free_controls);
  };
}

/** BatchEST as MotionPlanner makes it: state-free controls without knowledge. */
TreeProblem::Make batchEst(bool knowledge) { return batchEstWith(!knowledge); }
}  // namespace

TEST(KeyedNumbers, AKeyTakesTheSameNumbersWhateverWasDrawnBeforeAndOtherKeysOthers)
{
  KeyedNumbers first(7, 3, 2), again(7, 3, 2), other_second(7, 3, 3), other_first(7, 4, 2), other_seed(8, 3, 2);
  for (int i = 0; i < 5; ++i)
  {
    const double u = first.uniform01();
    EXPECT_EQ(u, again.uniform01());
    EXPECT_NE(u, other_second.uniform01());
    EXPECT_NE(u, other_first.uniform01());
    EXPECT_NE(u, other_seed.uniform01());
  }
}

TEST(KeyedNumbers, TheFirstNumbersOfNeighbouringKeysAreUniform)
{
  // 60,000 keys (a draw's place and a node's range, as BatchEST takes them) into 10 bins: about 6,000 each
  std::vector<int> bins(10, 0);
  for (uint64_t draw = 0; draw < 600; ++draw)
    for (uint64_t node = 1; node <= 100; ++node)
    {
      const double u = KeyedNumbers(12345, draw, node).uniform01();
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      ++bins[static_cast<size_t>(u * 10)];
    }
  for (size_t b = 0; b < bins.size(); ++b)
  {
    EXPECT_GT(bins[b], 5600) << "bin " << b;  // 6,000 +- 5 standard deviations (73)
    EXPECT_LT(bins[b], 6400) << "bin " << b;
  }
}

TEST(BatchEST, WithControlsFromTheStateAndOneWorldItGrowsTheTreeOfOmplsEST)
{
  const Scene clutter = loadScene(kSource + "/scenes/clutter_4/scene.yaml");
  for (const bool knowledge : {true, false})
    for (const unsigned int seed : {1u, 2u})
    {
      const std::string what = std::string(knowledge ? "knowledge" : "baseline") + " seed " + std::to_string(seed);
      TreeProblem ompl_est(clutter, knowledge, seed, 1, [](const auto& si, const auto&) {
        return std::make_shared<ompl::control::EST>(si);
      });
      TreeProblem batch_est(clutter, knowledge, seed, 1, batchEstWith(false));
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
  EXPECT_THROW(BatchEST(room.spaceInformation(), {room.spaceInformation(), clutter.spaceInformation()}, true, true),
               std::invalid_argument);
}

TEST(BatchEST, WithoutKnowledgeTwoAndThreeWorldsGrowTheTreeOfOne)
{
  // a draw is made again right before its addition from the tree as one world has it: where the additions since
  // its draw changed a weight on its way down or added a motion to its cell that comes first, it is propagated again
  expectSeveralWorldsGrowTheTreeOfOne(batchEst(false), {"weak_push", "chain_2", "scale_16"});
}

TEST(BatchEST, TwoWorldsGrowOneTreeTheSameForASeedEachEdgeItsControlPropagated)
{
  ASSERT_TRUE(odeRandomPerThread());
  const Scene clutter = loadScene(kSource + "/scenes/clutter_4/scene.yaml");
  for (const bool knowledge : {true, false})
  {
    const std::string what = knowledge ? "knowledge" : "baseline";
    TreeProblem first(clutter, knowledge, 3, 2, batchEst(knowledge));
    TreeProblem again(clutter, knowledge, 3, 2, batchEst(knowledge));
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
