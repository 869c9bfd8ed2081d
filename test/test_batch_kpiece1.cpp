// gtest (ROS-free): the planner behind "KPIECE1" is OMPL's KPIECE1 with one world; with several it grows one
// tree of true propagations, the same for a seed; parallel_mode chooses one tree or racing instances.
#include "core_fixture.h"
#include "ontological_planner/batch_kpiece1.h"
#include "ontological_planner/motion_planner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <mutex>
#include <vector>

using namespace test_support;

namespace
{
TreeProblem::Make batchKpiece1(bool interchangeable = true)
{
  return [interchangeable](const ompl::control::SpaceInformationPtr& si,
                           const std::vector<ompl::control::SpaceInformationPtr>& propagators) {
    return std::make_shared<BatchKPIECE1>(si, propagators, interchangeable);
  };
}
}  // namespace

TEST(BatchKPIECE1, WithOneWorldItGrowsTheTreeOfOmplsKPIECE1)
{
  const Scene clutter = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  for (const bool knowledge : {true, false})
    for (const unsigned int seed : {1u, 2u, 5u})
    {
      const std::string what = std::string(knowledge ? "knowledge" : "baseline") + " seed " + std::to_string(seed);
      TreeProblem ompl_kpiece(clutter, knowledge, seed, 1, [](const auto& si, const auto&) {
        return std::make_shared<ompl::control::KPIECE1>(si);
      });
      TreeProblem batch_kpiece(clutter, knowledge, seed, 1, batchKpiece1());
      ASSERT_EQ(ompl_kpiece.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << what;
      EXPECT_EQ(batch_kpiece.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << what;
      EXPECT_EQ(batch_kpiece.treeStates(), ompl_kpiece.treeStates()) << what;
      EXPECT_EQ(batch_kpiece.path(), ompl_kpiece.path()) << what;
    }
}

TEST(BatchKPIECE1, APropagatorOverAnotherWorldIsRefused)
{
  PlanningSetup room(paperRoom(), reasoner(), PlanningOptions());
  const Scene clutter_8 = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  PlanningSetup clutter(clutter_8, reasoner(), PlanningOptions());
  try
  {
    BatchKPIECE1(room.spaceInformation(), {room.spaceInformation(), clutter.spaceInformation()}, true);
    FAIL() << "a world of another scene was taken";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("BatchKPIECE1: a propagator over another world"), std::string::npos)
        << e.what();
  }
}

TEST(BatchKPIECE1, WithTwoWorldsEveryEdgeIsItsControlPropagatedFromTheParent)
{
  // each expansion's states come from the world that propagated it; an edge mixed up with another expansion's,
  // or cut at the wrong step, propagates to another state
  ASSERT_TRUE(odeRandomPerThread());
  const Scene clutter = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  for (const bool knowledge : {true, false})
  {
    TreeProblem problem(clutter, knowledge, 2, 2, batchKpiece1());
    ASSERT_EQ(problem.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    expectEdgesArePropagations(*problem.setups.front(), 20, knowledge ? "knowledge" : "baseline");
  }
}

TEST(BatchKPIECE1, TwoWorldsGiveTheSameTreeForTheSameSeedAndNotOneWorldsTree)
{
  // interchangeable worlds (clutter_8) and fixed shares (carry_to_target with knowledge: a gripper)
  ASSERT_TRUE(odeRandomPerThread());
  const std::vector<std::pair<std::string, bool>> cases{{"clutter_8", true}, {"clutter_8", false},
                                                       {"carry_to_target", true}};
  for (const auto& [name, knowledge] : cases)
  {
    const Scene scene = loadScene(kSource + "/scenes/" + name + "/scene.yaml");
    const bool interchangeable = !(knowledge && name == "carry_to_target");
    const std::string what = name + (knowledge ? " knowledge" : " baseline");
    std::vector<unsigned int> states;
    std::vector<std::vector<double>> paths;
    for (const unsigned int worlds : {2u, 2u, 1u})
    {
      const TreeProblem problem(scene, knowledge, 3, worlds, batchKpiece1(interchangeable));
      ASSERT_EQ(problem.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << what << ", " << worlds << " world(s)";
      states.push_back(problem.treeStates());
      paths.push_back(problem.path());
    }
    EXPECT_EQ(states[0], states[1]) << what;
    EXPECT_EQ(paths[0], paths[1]) << what;
    EXPECT_NE(paths[0], paths[2]) << what << ": the batches drew as one world does";
  }
}

namespace
{
PlanRequest twoThreads(const std::string& planner, const std::string& parallel_mode, unsigned int seed)
{
  PlanRequest request;
  request.planner = planner;
  request.seed = seed;
  request.use_knowledge = false;
  request.parameters.threads = 2;
  request.parameters.parallel_mode = parallel_mode;
  return request;
}
}  // namespace

TEST(ParallelMode, OneTreeAnswersWithTheRequestsSeedTheSameTreeEachTime)
{
  ASSERT_TRUE(odeRandomPerThread());
  const Scene chain = loadScene(kSource + "/scenes/chain_2/scene.yaml");
  MotionPlanner planner(chain, reasoner());
  for (const std::string name : {"KPIECE1", "RRT"})
    for (const unsigned int seed : {1u, 4u})
    {
      const auto request = twoThreads(name, "one_tree", seed);
      const auto first = planner.plan(request);
      const auto again = planner.plan(request);
      ASSERT_TRUE(first.success) << name << ": " << first.message;
      ASSERT_TRUE(again.success) << name << ": " << again.message;
      EXPECT_EQ(first.seed, seed) << name;
      EXPECT_EQ(again.seed, seed) << name;
      EXPECT_EQ(first.tree_states, again.tree_states) << name << " seed " << seed;
      EXPECT_EQ(first.trajectory.size(), again.trajectory.size()) << name << " seed " << seed;
    }
}

TEST(ParallelMode, OneTreeIsTheSameWhereKappaHoldsAClearingPlan)
{
  // chain_3's clearing plan (four pushes) is computed from the poses a world first meets a situation at: the
  // tree must not depend on which thread propagated what (these seeds gave two trees in four runs when the
  // planner's own world propagated too)
  ASSERT_TRUE(odeRandomPerThread());
  const Scene chain = loadScene(kSource + "/scenes/chain_3/scene.yaml");
  MotionPlanner planner(chain, reasoner());
  for (const auto& [name, seed] : std::vector<std::pair<std::string, unsigned int>>{{"RRT", 11}, {"KPIECE1", 6}})
  {
    auto request = twoThreads(name, "one_tree", seed);
    request.use_knowledge = true;
    const auto first = planner.plan(request);
    ASSERT_TRUE(first.success) << name << ": " << first.message;
    for (int again = 0; again < 4; ++again)
      EXPECT_EQ(planner.plan(request).tree_states, first.tree_states) << name << " seed " << seed;
  }
}

TEST(ParallelMode, RaceAnswersWithTheWinnersSeedAndItsTreeOfOneThread)
{
  ASSERT_TRUE(odeRandomPerThread());
  const Scene chain = loadScene(kSource + "/scenes/chain_2/scene.yaml");
  MotionPlanner planner(chain, reasoner());
  for (const std::string name : {"KPIECE1", "RRT"})
  {
    const auto raced = planner.plan(twoThreads(name, "race", 4));
    ASSERT_TRUE(raced.success) << name << ": " << raced.message;
    ASSERT_TRUE(raced.seed == 4u || raced.seed == 5u) << name << ": seed " << raced.seed;
    auto alone = twoThreads(name, "race", raced.seed);
    alone.parameters.threads = 1;
    const auto again = planner.plan(alone);
    ASSERT_TRUE(again.success) << name << ": " << again.message;
    EXPECT_EQ(again.tree_states, raced.tree_states) << name << ": the winner's tree is its one-thread tree";
  }
}

TEST(ParallelMode, UnknownModesAreRefusedAndAutoRacesPDSTWithKnowledgeAlone)
{
  MotionPlanner planner(paperRoom(), reasoner());
  const auto unknown = planner.plan(twoThreads("KPIECE1", "fastest", 1));
  EXPECT_FALSE(unknown.attempted);
  EXPECT_NE(unknown.message.find("parallel_mode must be auto, race or one_tree, got 'fastest'"), std::string::npos)
      << unknown.message;
  for (const std::string mode : {"race", "one_tree"})
  {
    auto request = twoThreads("PDST", mode, 1);
    request.use_knowledge = true;
    EXPECT_TRUE(planner.plan(request).success) << mode;
  }
  for (const bool knowledge : {true, false})
  {
    EXPECT_TRUE(growsOneTree("RRT", "auto", knowledge));
    EXPECT_TRUE(growsOneTree("KPIECE1", "auto", knowledge));
    EXPECT_TRUE(growsOneTree("SST", "auto", knowledge));
    EXPECT_TRUE(growsOneTree("EST", "auto", knowledge));
    EXPECT_TRUE(growsOneTree("KPIECE1", "one_tree", knowledge));
    EXPECT_TRUE(growsOneTree("PDST", "one_tree", knowledge));
    EXPECT_FALSE(growsOneTree("RRT", "race", knowledge));
  }
  EXPECT_FALSE(growsOneTree("PDST", "auto", true));
  EXPECT_TRUE(growsOneTree("PDST", "auto", false));
}
