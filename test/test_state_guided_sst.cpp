// gtest (ROS-free): the planner behind "SST" samples its controls from the state, keeps the valid part of a
// motion, and keeps its tree sparse with witnesses; a control it draws again follows the knowledge as it stands.
#include "core_fixture.h"
#include "ontological_planner/drawn_numbers.h"
#include "ontological_planner/motion_planner.h"
#include "ontological_planner/state_guided_sst.h"

#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

using namespace test_support;

namespace
{
/** An SST problem over scene as MotionPlanner poses it (guided controls with knowledge). */
struct SSTProblem
{
  /** worlds > 1: the planner's threads propagate in as many worlds of their own */
  SSTProblem(const Scene& scene, bool knowledge, unsigned int seed, double heading_bias = PlannerParameters().heading_bias,
             unsigned int worlds = 1)
  {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
    PlanningOptions options;
    options.use_knowledge = knowledge;
    options.reasoner_lock = &reasoner_lock;
    setup = std::make_unique<PlanningSetup>(scene, reasoner(), options);
    std::vector<ompl::control::SpaceInformationPtr> propagators;
    options.propagation_only = true;
    for (unsigned int w = 0; worlds > 1 && w < worlds; ++w)
    {
      workers.push_back(std::make_unique<PlanningSetup>(scene, reasoner(), options, setup->knowledge()));
      propagators.push_back(workers.back()->spaceInformation());
    }
    PlanRequest request;
    request.seed = seed;
    request.parameters.heading_bias = heading_bias;
    setUpPlanningProblem(*setup, request, [&](const ompl::control::SpaceInformationPtr& si) {
      planner = std::make_shared<StateGuidedSST>(si, propagators, true, !knowledge);  // as MotionPlanner makes it
      return planner;
    });
  }

  unsigned int treeStates()
  {
    ompl::base::PlannerData data(setup->spaceInformation());
    setup->simpleSetup().getPlannerData(data);
    return data.numVertices();
  }

  std::mutex reasoner_lock;  ///< the worlds' threads ask the one reasoner in turn
  std::unique_ptr<PlanningSetup> setup;
  std::vector<std::unique_ptr<PlanningSetup>> workers;
  std::shared_ptr<StateGuidedSST> planner;
};

/** Controls along a heading that the test turns (as knowledge turns it when a clearing plan is found): the first
 * velocity the heading plus a drawn turn, the second a drawn speed. */
class TurnedControls : public RedrawableControlSampler
{
public:
  void sample(ompl::control::Control* control, const ompl::base::State*, DrawnNumbers& numbers) override
  {
    double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
    u[0] = heading + numbers.uniformReal(rng_, -0.1, 0.1);
    u[1] = numbers.uniform01(rng_);
  }
  double heading{0.0};

private:
  ompl::RNG rng_;
};
}  // namespace

TEST(RedrawableControlSampler, AControlDrawnAgainFromTheSameStateFollowsTheKnowledgeAsItStands)
{
  PlanningSetup setup(paperRoom(), reasoner(), PlanningOptions());
  const auto& si = *setup.spaceInformation();
  const auto state = setup.initialState();
  TurnedControls controls;
  DrawnNumbers numbers;
  ompl::control::Control* control = si.allocControl();
  ompl::control::Control* scratch = si.allocControl();
  numbers.record();
  controls.sample(control, state.get(), numbers);
  const double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
  const double turn = u[0], speed = u[1];
  EXPECT_FALSE(controls.sampleAgain(control, state.get(), numbers, scratch, si)) << "nothing changed";
  EXPECT_EQ(u[0], turn);
  EXPECT_EQ(u[1], speed);
  controls.heading = 1.0;  // an addition since the draw turned the heading
  EXPECT_TRUE(controls.sampleAgain(control, state.get(), numbers, scratch, si));
  EXPECT_EQ(u[0], 1.0 + turn);  // the same numbers: the same turn and speed along the new heading
  EXPECT_EQ(u[1], speed);
  EXPECT_FALSE(controls.sampleAgain(control, state.get(), numbers, scratch, si)) << "drawn again as it stands";
  si.freeControl(control);
  si.freeControl(scratch);
}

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

TEST(StateGuidedSST, WithKnowledgeAMotionNearerTheGoalRepresentsTheBallOfACheaperState)
{
  // the whole space one witness ball again: with knowledge each motion that gets nearer the goal along the guidance
  // takes the ball over from the cheaper state before it, so the tree grows toward the goal (the state it beat is
  // removed once it is an inactive leaf, so the tree holds a path)
  SSTProblem problem(paperRoom(), true, 1);
  problem.planner->setPruningRadius(1e9);
  problem.setup->simpleSetup().solve(0.3);
  EXPECT_GT(problem.treeStates(), 3u);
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

TEST(StateGuidedSST, TwoWorldsGrowOneTreeTheSameForASeedEachEdgeItsControlPropagated)
{
  // the threads propagate in worlds of their own; the tree's edges re-propagate exactly in the planner's world
  const Scene clutter = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  for (const bool knowledge : {true, false})
    for (const unsigned int seed : {2u, 3u})
    {
      const std::string what = std::string(knowledge ? "knowledge" : "baseline") + " seed " + std::to_string(seed);
      const auto grow = [&] {
        auto problem = std::make_unique<SSTProblem>(clutter, knowledge, seed, PlannerParameters().heading_bias, 2);
        EXPECT_EQ(problem->setup->simpleSetup().solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << what;
        return problem;
      };
      const auto first = grow();
      const auto again = grow();
      EXPECT_EQ(first->treeStates(), again->treeStates()) << what;
      expectEdgesArePropagations(*first->setup, 10, what);
    }
}

TEST(StateGuidedSST, TwoThreadsOfARequestGrowOneTreeAndAnswerWithItsSeed)
{
  ASSERT_TRUE(odeRandomPerThread());
  expectTwoThreadsAnswerTheSameTwice(loadScene(kSource + "/scenes/chain_2/scene.yaml"), "SST", 3);
}

TEST(StateGuidedSST, WithoutKnowledgeAnyNumberOfThreadsGrowsTheTreeOfOne)
{
  // the controls do not depend on the state: each expansion's state is selected again before it is judged
  ASSERT_TRUE(odeRandomPerThread());
  expectTheTreeOfOneThreadWithMore("SST", {"clutter_8", "chain_2", "weak_push"});
}

TEST(StateGuidedSST, WithKnowledgeAnyNumberOfThreadsGrowsTheTreeOfOne)
{
  // a revised expansion's goal sample and control are drawn again from its new state with the numbers drawn
  ASSERT_TRUE(odeRandomPerThread());
  expectTheTreeOfOneThreadWithMore("SST", {"chain_2", "chain_3", "clutter_8"}, true);
}
