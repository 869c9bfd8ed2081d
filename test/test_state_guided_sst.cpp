// gtest (ROS-free): the planner behind "SST" samples its controls from the state, keeps the valid part of a
// motion, and keeps its tree sparse with witnesses.
#include "core_fixture.h"
#include "ontological_planner/motion_planner.h"
#include "ontological_planner/state_guided_sst.h"

#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace test_support;

namespace
{
/** An SST problem over scene as MotionPlanner poses it (guided controls with knowledge). */
struct SSTProblem
{
  SSTProblem(const Scene& scene, bool knowledge, unsigned int seed, double heading_bias = PlannerParameters().heading_bias)
  {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
    PlanningOptions options;
    options.use_knowledge = knowledge;
    setup = std::make_unique<PlanningSetup>(scene, reasoner(), options);
    PlanRequest request;
    request.seed = seed;
    request.parameters.heading_bias = heading_bias;
    setUpPlanningProblem(*setup, request, [this](const ompl::control::SpaceInformationPtr& si) {
      planner = std::make_shared<StateGuidedSST>(si);
      return planner;
    });
  }

  unsigned int treeStates()
  {
    ompl::base::PlannerData data(setup->spaceInformation());
    setup->simpleSetup().getPlannerData(data);
    return data.numVertices();
  }

  std::unique_ptr<PlanningSetup> setup;
  std::shared_ptr<StateGuidedSST> planner;
};
}  // namespace

TEST(StateGuidedSST, EveryEdgeIsItsControlPropagatedFromTheParentSomeUpToAnInvalidState)
{
  const Scene clutter = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  for (const bool knowledge : {true, false})
  {
    SSTProblem problem(clutter, knowledge, 2);
    ASSERT_EQ(problem.setup->simpleSetup().solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    // a motion kept up to its first invalid state: one step more would not have been valid
    const unsigned int truncated = expectEdgesArePropagations(*problem.setup, 10, knowledge ? "knowledge" : "baseline");
    EXPECT_GT(truncated, 0u) << (knowledge ? "knowledge" : "baseline");
  }
}

TEST(StateGuidedSST, WithKnowledgeItsControlsFollowTheHeadingBias)
{
  // the heading bias reaches SST: a different bias grows a different tree from the same seed
  const auto states = [](double bias) {
    SSTProblem problem(paperRoom(), true, 4, bias);
    problem.setup->simpleSetup().solve(10.0);
    return problem.treeStates();
  };
  EXPECT_EQ(states(0.9), states(0.9));
  EXPECT_NE(states(0.9), states(0.1));
}

TEST(StateGuidedSST, AMotionIntoAWitnessBallMustBeCheaperThanItsRepresentative)
{
  // a pruning radius that holds the whole space: every motion ends in the start's ball, and none is cheaper
  // than the start, so nothing joins the tree
  SSTProblem problem(paperRoom(), false, 1);
  problem.planner->setPruningRadius(1e9);
  EXPECT_NE(problem.setup->simpleSetup().solve(0.3), ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(problem.treeStates(), 1u);
  // without pruning the same run grows a tree
  SSTProblem unpruned(paperRoom(), false, 1);
  unpruned.planner->setPruningRadius(0.0);
  unpruned.setup->simpleSetup().solve(0.3);
  EXPECT_GT(unpruned.treeStates(), 10u);
}

TEST(StateGuidedSST, ItsParametersAreSetByName)
{
  MotionPlanner planner(paperRoom(), reasoner());
  PlanRequest request;
  request.planner = "SST";
  request.parameters.ompl_parameters = {{"selection_radius", "0.5"}, {"pruning_radius", "0.05"}};
  const auto tuned = planner.plan(request);
  EXPECT_TRUE(tuned.success) << tuned.message;
  request.parameters.ompl_parameters = {{"range", "1"}};
  const auto refused = planner.plan(request);
  EXPECT_FALSE(refused.success);
  EXPECT_NE(refused.message.find("SST refuses parameter 'range'"), std::string::npos) << refused.message;
  EXPECT_NE(refused.message.find("pruning_radius"), std::string::npos) << refused.message;
}
