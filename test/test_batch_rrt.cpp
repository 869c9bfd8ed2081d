// gtest (ROS-free): the planner behind "RRT" grows OMPL's RRT tree with one world, the same tree for a seed with
// several, and MotionPlanner plans with it at every number of threads.
#include "core_fixture.h"
#include "ontological_planner/batch_rrt.h"
#include "ontological_planner/motion_planner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

using namespace test_support;

namespace
{
/** What a tree grown from the scene's start came to: its size and its solution's states, flattened. */
struct GrownTree
{
  bool exact{false};
  unsigned int states{0};
  std::vector<double> path;
};

/** Grows a tree over scene as MotionPlanner poses the problem, from OMPL's seed sequence set to seed. */
GrownTree grow(const Scene& scene, bool knowledge, unsigned int seed, const PlannerFactory& make)
{
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  PlanningOptions options;
  options.use_knowledge = knowledge;
  PlanningSetup setup(scene, reasoner(), options);
  PlanRequest request;
  request.seed = seed;
  setUpPlanningProblem(setup, request, make);
  auto& ss = setup.simpleSetup();
  const auto& si = setup.spaceInformation();
  GrownTree tree;
  tree.exact = ss.solve(10.0) == ompl::base::PlannerStatus::EXACT_SOLUTION;
  ompl::base::PlannerData data(si);
  ss.getPlannerData(data);
  tree.states = data.numVertices();
  if (ss.haveSolutionPath())
    for (const auto* state : ss.getSolutionPath().getStates())
      for (unsigned int i = 0; i < si->getStateDimension(); ++i)
        tree.path.push_back(state->as<ompl::base::RealVectorStateSpace::StateType>()->values[i]);
  return tree;
}
}  // namespace

TEST(BatchRRT, WithOneWorldItGrowsTheTreeOfOmplsRRT)
{
  // also with OMPL RRT's "intermediate_states": every propagation step a tree state
  const Scene clutter = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  for (const bool intermediate : {false, true})
    for (const bool knowledge : {true, false})
      for (const unsigned int seed : {1u, 2u, 5u})
      {
        const std::string what = std::string(intermediate ? "intermediate states, " : "") +
                                 (knowledge ? "knowledge" : "baseline") + " seed " + std::to_string(seed);
        const auto ompl_rrt = grow(clutter, knowledge, seed, [intermediate](const ompl::control::SpaceInformationPtr& si) {
          auto rrt = std::make_shared<ompl::control::RRT>(si);
          rrt->setIntermediateStates(intermediate);
          return rrt;
        });
        const auto batch_rrt = grow(clutter, knowledge, seed, [intermediate](const ompl::control::SpaceInformationPtr& si) {
          auto rrt = std::make_shared<BatchRRT>(si, std::vector<ompl::control::SpaceInformationPtr>{}, true);
          rrt->setIntermediateStates(intermediate);
          return rrt;
        });
        ASSERT_TRUE(ompl_rrt.exact) << what;
        EXPECT_TRUE(batch_rrt.exact) << what;
        EXPECT_EQ(batch_rrt.states, ompl_rrt.states) << what;
        EXPECT_EQ(batch_rrt.path, ompl_rrt.path) << what;
      }
}

TEST(BatchRRT, APropagatorOverAnotherWorldIsRefused)
{
  PlanningSetup room(paperRoom(), reasoner(), PlanningOptions());
  const Scene clutter_8 = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  PlanningSetup clutter(clutter_8, reasoner(), PlanningOptions());
  EXPECT_THROW(BatchRRT(room.spaceInformation(), {clutter.spaceInformation()}, true), std::invalid_argument);
}

namespace
{
/** Plans request twice; both must succeed with the same tree and robot path. */
void expectSameAnswerTwice(MotionPlanner& planner, const PlanRequest& request, const std::string& what)
{
  const auto first = planner.plan(request);
  EXPECT_EQ(first.seed, request.seed) << what;
  expectSameAnswer(first, planner.plan(request), what);
}
}  // namespace

TEST(BatchRRT, TwoThreadsGiveTheSameTreeForTheSameSeed)
{
  // interchangeable worlds (clutter_8: no gripper) and fixed shares (carry_to_target: knowledge with a gripper)
  ASSERT_TRUE(odeRandomPerThread());
  for (const std::string name : {"clutter_8", "carry_to_target"})
  {
    const Scene scene = loadScene(kSource + "/scenes/" + name + "/scene.yaml");
    MotionPlanner planner(scene, reasoner());
    for (const bool knowledge : {true, false})
      for (const unsigned int seed : {1u, 2u})
      {
        PlanRequest request;
        request.planner = "RRT";
        request.use_knowledge = knowledge;
        request.seed = seed;
        request.parameters.threads = 2;
        expectSameAnswerTwice(planner, request,
                              name + (knowledge ? " knowledge" : " baseline") + " seed " + std::to_string(seed));
      }
  }
}

TEST(BatchRRT, WithoutKnowledgeAnyNumberOfThreadsGrowsTheTreeOfOne)
{
  // the controls do not depend on the state: each expansion's nearest state is looked up again before it is added
  ASSERT_TRUE(odeRandomPerThread());
  expectTheTreeOfOneThreadWithMore("RRT", {"clutter_8", "chain_2", "scale_16"});
}

TEST(BatchRRT, MoreThreadsThanCoresStillPlanTheSameTree)
{
  ASSERT_TRUE(odeRandomPerThread());
  const Scene chain = loadScene(kSource + "/scenes/chain_2/scene.yaml");
  MotionPlanner planner(chain, reasoner());
  PlanRequest request;
  request.planner = "RRT";
  request.use_knowledge = false;
  request.seed = 3;
  request.parameters.threads = 5;
  expectSameAnswerTwice(planner, request, "chain_2 baseline, 5 threads");
}

namespace
{
/** The test reasoner, until its world has been updated `limit` times: then every update fails. */
class ReasonerThatFails : public Reasoner
{
public:
  explicit ReasonerThatFails(Reasoner& inner) : inner_(inner) {}
  void failAfter(unsigned int updates) { limit_ = updates; }
  unsigned int updates() const { return updates_; }

  void loadScene(const std::string& owl_file) override { inner_.loadScene(owl_file); }
  void updateWorld(const WorldFacts& world) override
  {
    if (++updates_ > limit_)
      throw ReasonerError("the reasoner is gone (test)");
    inner_.updateWorld(world);
  }
  std::vector<ObjectClass> objectClassification() override { return inner_.objectClassification(); }
  std::vector<ObjectAction> actionTypes() override { return inner_.actionTypes(); }
  std::vector<ManipulationRegion> manipulationRegions() override { return inner_.manipulationRegions(); }
  std::vector<ManipulationRegion> graspRegions() override { return inner_.graspRegions(); }
  std::vector<PlaceRegion> placeRegionsOf(const std::string& object) override
  {
    return inner_.placeRegionsOf(object);
  }
  std::vector<std::string> goalOccupants() override { return inner_.goalOccupants(); }
  std::vector<RegionValidity> validRegions() override { return inner_.validRegions(); }
  std::vector<RegionValidity> validRegionsOf(const std::string& object) override
  {
    return inner_.validRegionsOf(object);
  }
  TaskKnowledge taskKnowledge() override { return inner_.taskKnowledge(); }
  std::vector<EffectiveClass> effectiveClassOf(const std::string& object) override
  {
    return inner_.effectiveClassOf(object);
  }
  std::vector<GoalInfeasibility> goalInfeasibility() override { return inner_.goalInfeasibility(); }
  std::vector<ClearingStep> clearingPlan() override { return inner_.clearingPlan(); }

private:
  Reasoner& inner_;
  unsigned int limit_{std::numeric_limits<unsigned int>::max()};
  unsigned int updates_{0};
};
}  // namespace

TEST(BatchRRT, AReasonerThatFailsWhileTwoThreadsPlanEndsThePlanWithItsError)
{
  ASSERT_TRUE(odeRandomPerThread());
  const Scene chain = loadScene(kSource + "/scenes/chain_2/scene.yaml");  // a tree of many situations
  ReasonerThatFails failing(reasoner());
  MotionPlanner planner(chain, failing);
  PlanRequest request;
  request.planner = "RRT";
  request.seed = 2;
  request.parameters.threads = 2;
  ASSERT_TRUE(planner.plan(request).success);
  const unsigned int whole_plan = failing.updates();
  ASSERT_GT(whole_plan, 8u) << "the plan asked the reasoner too seldom for this test";
  // the same plan again, with the reasoner failing halfway (the threads propagating ask it, and so do the draws)
  failing.failAfter(whole_plan + whole_plan / 2);
  const auto failed = planner.plan(request);
  EXPECT_FALSE(failed.success);
  EXPECT_NE(failed.message.find("the reasoner is gone (test)"), std::string::npos) << failed.message;
}

TEST(BatchRRT, WithIntermediateStatesEveryPropagationStepJoinsTheTree)
{
  // OMPL RRT's "intermediate_states", with one thread and with two: the tree holds each step of a motion
  ASSERT_TRUE(odeRandomPerThread());
  MotionPlanner planner(paperRoom(), reasoner());
  const double speed = PlanningSetup(paperRoom(), reasoner(), PlanningOptions()).knowledge().task.max_speed;
  for (const unsigned int threads : {1u, 2u})
  {
    PlanRequest request;
    request.planner = "RRT";
    request.seed = 3;
    request.parameters.threads = threads;
    const auto whole = planner.plan(request);
    request.parameters.ompl_parameters = {{"intermediate_states", "1"}};
    const auto stepwise = planner.plan(request);
    ASSERT_TRUE(whole.success) << whole.message;
    ASSERT_TRUE(stepwise.success) << stepwise.message;
    EXPECT_GT(stepwise.tree_states, whole.tree_states) << threads << " thread(s)";
    // every edge of the tree is one propagation step: its robot moves about a step at the robot's speed (a
    // whole motion, up to max_control_steps steps, moves it further)
    const double reach = 1.5 * std::sqrt(2.0) * speed * PlannerParameters().propagation_step;
    for (const auto& [from, to] : stepwise.tree)
      EXPECT_LE(std::hypot(to.x - from.x, to.y - from.y), reach + 1e-9) << threads << " thread(s)";
    expectSameAnswerTwice(planner, request, "intermediate states, " + std::to_string(threads) + " thread(s)");
  }
}
