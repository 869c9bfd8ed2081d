// gtest (ROS-free): the planner behind "PDST" grows OMPL's PDST tree with one world, propagating each motion once;
// with several it grows one tree of true propagations, the same for a seed, without knowledge the tree of one world.
#include "core_fixture.h"
#include "ontological_planner/batch_pdst.h"
#include "ontological_planner/motion_planner.h"

#include <ompl/control/planners/pdst/PDST.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

using namespace test_support;

namespace
{
TreeProblem::Make batchPdst(bool knowledge)
{
  return [knowledge](const ompl::control::SpaceInformationPtr& si,
                     const std::vector<ompl::control::SpaceInformationPtr>& propagators) {
    return std::make_shared<BatchPDST>(si, propagators, true, !knowledge);
  };
}
}  // namespace

TEST(BatchPDST, WithOneWorldItGrowsTheTreeOfOmplsPDST)
{
  for (const std::string name : {"clutter_4", "chain_2", "weak_push"})
  {
    const Scene scene = loadScene(kSource + "/scenes/" + name + "/scene.yaml");
    for (const bool knowledge : {true, false})
      for (const unsigned int seed : {1u, 2u})
      {
        const std::string what = name + (knowledge ? " knowledge" : " baseline") + " seed " + std::to_string(seed);
        TreeProblem ompl_pdst(scene, knowledge, seed, 1, [](const auto& si, const auto&) {
          return std::make_shared<ompl::control::PDST>(si);
        });
        TreeProblem batch_pdst(scene, knowledge, seed, 1, batchPdst(knowledge));
        ASSERT_EQ(ompl_pdst.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << what;
        EXPECT_EQ(batch_pdst.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << what;
        EXPECT_EQ(batch_pdst.treeStates(), ompl_pdst.treeStates()) << what;
        EXPECT_EQ(batch_pdst.path(), ompl_pdst.path()) << what;
      }
  }
}

TEST(BatchPDST, WithoutKnowledgeTwoAndThreeWorldsGrowTheTreeOfOne)
{
  // each scene's runs draw again a tenth of their expansions or more: where an addition left another segment on top
  // than predicted, or a draw took another count of random numbers
  expectSeveralWorldsGrowTheTreeOfOne(batchPdst(false), {"weak_push", "chain_2", "scale_16"});
}

TEST(BatchPDST, APropagatorOverAnotherWorldIsRefused)
{
  PlanningSetup room(paperRoom(), reasoner(), PlanningOptions());
  const Scene clutter_8 = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  PlanningSetup clutter(clutter_8, reasoner(), PlanningOptions());
  EXPECT_THROW(BatchPDST(room.spaceInformation(), {room.spaceInformation(), clutter.spaceInformation()}, true, true),
               std::invalid_argument);
}

TEST(BatchPDST, TwoWorldsGrowOneTreeTheSameForASeedEachEdgeItsControlPropagated)
{
  ASSERT_TRUE(odeRandomPerThread());
  const Scene clutter = loadScene(kSource + "/scenes/clutter_4/scene.yaml");
  for (const bool knowledge : {true, false})
  {
    const std::string what = knowledge ? "knowledge" : "baseline";
    TreeProblem first(clutter, knowledge, 3, 2, batchPdst(knowledge));
    TreeProblem again(clutter, knowledge, 3, 2, batchPdst(knowledge));
    ASSERT_EQ(first.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << what;
    EXPECT_EQ(first.treeStates(), again.treeStates()) << what;
    EXPECT_EQ(first.path(), again.path()) << what;
    expectEdgesArePropagations(*first.setups.front(), 10, what);
  }
}

TEST(BatchPDST, TwoThreadsOfARequestForOneTreeGrowItAndAnswerWithItsSeed)
{
  ASSERT_TRUE(odeRandomPerThread());
  expectTwoThreadsAnswerTheSameTwice(paperRoom(), "PDST", 2, "one_tree");
}
