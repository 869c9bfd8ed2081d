// gtest (ROS-free): the goal/bias logic on constructed states, and Algorithm 1 on the paper's scene.
#include "core_fixture.h"
#include "ontological_planner/motion_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>

using namespace test_support;

namespace
{
struct GoalFixture : public ::testing::Test
{
  GoalFixture() : setup(paperRoom(), reasoner(), PlanningOptions()), goal(setup.spaceInformation(), setup, 3) {}

  ompl::base::ScopedState<> withPoses(double robot_x, double robot_y, double car_x)
  {
    auto s = setup.initialState();
    const auto r = static_cast<unsigned int>(setup.stateSpace().positionIndex(setup.knowledge().robot));
    const auto c = static_cast<unsigned int>(setup.stateSpace().positionIndex(bodyIndex(paperRoom(), "car")));
    s[r] = robot_x;
    s[r + 1] = robot_y;
    s[c] = car_x;
    return s;
  }

  PlanningSetup setup;
  KnowledgeGoal goal;
};
}  // namespace

TEST_F(GoalFixture, BiasTargetsAValidRegionWhileTheCarOccupiesTheGoal)
{
  const auto region = goal.pushRegion(withPoses(-2.2, -1.2, 1.2).get());
  ASSERT_TRUE(region.has_value());
  EXPECT_EQ(setup.knowledge().regions[*region].body, bodyIndex(paperRoom(), "car"));
}

TEST_F(GoalFixture, ThePushRegionIsTheNearerOneWhenNeitherPushIsObstructed)
{
  const auto& regions = setup.knowledge().regions;
  const auto from_behind = goal.pushRegion(withPoses(-2.2, -1.2, 1.2).get());
  const auto from_ahead = goal.pushRegion(withPoses(2.6, 0.6, 1.2).get());
  ASSERT_TRUE(from_behind.has_value() && from_ahead.has_value());
  EXPECT_LT(regions[*from_behind].local.cx, 0.0);  // rear
  EXPECT_GT(regions[*from_ahead].local.cx, 0.0);   // front
}

TEST_F(GoalFixture, DistanceLeadsToTheRegionNotTheGoal)
{
  const auto push_region = goal.pushRegion(withPoses(-2.2, -1.2, 1.2).get());
  ASSERT_TRUE(push_region.has_value());
  const size_t region = *push_region;
  const bool rear = setup.knowledge().regions[region].local.cx < 0;
  const double region_x = rear ? 0.45 : 1.95;
  // moving towards the region lowers the distance; sitting on the goal (beside the car) does not satisfy it
  EXPECT_LT(goal.distanceGoal(withPoses(region_x, 1.5, 1.2).get()), goal.distanceGoal(withPoses(-2.2, -1.2, 1.2).get()));
  EXPECT_FALSE(goal.isSatisfied(withPoses(1.2, 0.1, 1.2).get()));
}

TEST_F(GoalFixture, InsideTheRegionTheProgressTermDecreasesAsTheCarLeaves)
{
  // robot in the rear region, car pushed further and further along +x
  const double d0 = goal.distanceGoal(withPoses(0.45, 0.6, 1.2).get());
  const double d1 = goal.distanceGoal(withPoses(0.75, 0.6, 1.5).get());
  const double d2 = goal.distanceGoal(withPoses(1.05, 0.6, 1.8).get());
  EXPECT_GT(d0, d1);
  EXPECT_GT(d1, d2);
  EXPECT_GT(d2, 0.0);
}

TEST_F(GoalFixture, StandardGoalOnceFree)
{
  EXPECT_FALSE(goal.pushRegion(withPoses(-2.2, -1.2, 0.0).get()).has_value());
  EXPECT_TRUE(goal.isSatisfied(withPoses(1.2, 0.6, -0.2).get()));
  EXPECT_NEAR(goal.distanceGoal(withPoses(1.2, 1.5, -0.2).get()), 0.9 - 0.35, 1e-9);
}

TEST_F(GoalFixture, SamplesPutTheRobotInTheRegionThenInTheGoal)
{
  ompl::base::ScopedState<> sample(setup.spaceInformation()->getStateSpace());
  goal.sampleGoal(sample.get());
  const auto region = goal.pushRegion(setup.initialState().get());
  ASSERT_TRUE(region.has_value());
  std::vector<Pose2D> poses;
  setup.physics().poses(sample->as<ompl::base::RealVectorStateSpace::StateType>()->values, poses);
  const auto& model = setup.knowledge().regions[*region];
  EXPECT_TRUE(pointInBox(poses[setup.knowledge().robot].x, poses[setup.knowledge().robot].y,
                         toWorld(poses[model.body], model.local)));
}

TEST_F(GoalFixture, WithKnowledgeTheProjectionSeesTheCarBeingPushed)
{
  setup.spaceInformation()->setup();  // registers the projections
  const auto projection = setup.stateSpace().getDefaultProjection();
  ASSERT_EQ(projection->getDimension(), 3u);
  Eigen::VectorXd before(3), after(3);
  projection->project(withPoses(0.45, 0.6, 1.2).get(), before);
  projection->project(withPoses(0.45, 0.6, 1.7).get(), after);
  EXPECT_DOUBLE_EQ(before[0], after[0]);
  EXPECT_NEAR(after[2] - before[2], 0.5, 1e-12);

  PlanningOptions baseline;
  baseline.use_knowledge = false;
  PlanningSetup plain(paperRoom(), reasoner(), baseline);
  plain.spaceInformation()->setup();
  EXPECT_EQ(plain.stateSpace().getDefaultProjection()->getDimension(), 2u);
}

TEST_F(GoalFixture, SampledTargetsAreValidAndWithinTheExtent)
{
  // EST draws its targets from the valid state sampler: a sample with the forbidden-contact flag set
  // would be refused every time, and EST would grow only on goal samples
  const auto& si = setup.spaceInformation();
  si->setup();
  const auto sampler = si->allocValidStateSampler();
  ompl::base::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
  const auto start = setup.initialState();
  for (int i = 0; i < 50; ++i)
  {
    ASSERT_TRUE(sampler->sample(a.get()));
    ASSERT_TRUE(sampler->sampleNear(b.get(), start.get(), 0.5));
    EXPECT_LE(si->distance(a.get(), b.get()), si->getMaximumExtent());
  }
  // the extent is that of the distance (planar positions), not of velocities or time
  EXPECT_LT(si->getMaximumExtent(), 100.0);
}

TEST(CorridorGoal, ThePushThatJamsTheCarAgainstTheWallIsAvoided)
{
  const Scene corridor = loadScene(kSource + "/scenes/corridor/scene.yaml");
  PlanningSetup setup(corridor, reasoner(), PlanningOptions());
  KnowledgeGoal goal(setup.spaceInformation(), setup, 1);
  const auto kappa = setup.propagator().knowledgeOf(setup.initialState().get());
  ASSERT_TRUE(kappa != nullptr);
  std::vector<Pose2D> poses;
  setup.physics().poses(stateValues(setup.initialState().get()), poses);
  std::optional<size_t> rear, front;
  for (const size_t r : setup.knowledge().regionsOf(bodyIndex(corridor, "car")))
    (setup.knowledge().regions[r].local.cx < 0 ? rear : front) = r;
  ASSERT_TRUE(rear && front);
  EXPECT_TRUE(goal.guidance().pushObstructed(poses, *kappa, *rear));    // pushing towards +x runs into the east wall
  EXPECT_FALSE(goal.guidance().pushObstructed(poses, *kappa, *front));
  // the robot starts west of the car, nearer the rear region, and is sent to the front one
  EXPECT_EQ(goal.pushRegion(setup.initialState().get()), front);

  // pushed from the rear until it hits the east wall, the car is jammed: that state is a dead end and
  // must look worse than the start, although the robot is in the (only valid) region, pushing
  auto jammed = setup.initialState();
  const auto r = static_cast<unsigned int>(setup.stateSpace().positionIndex(setup.knowledge().robot));
  const auto c = static_cast<unsigned int>(setup.stateSpace().positionIndex(bodyIndex(corridor, "car")));
  jammed[c] = 2.45;
  jammed[r] = 1.74;
  EXPECT_EQ(goal.pushRegion(jammed.get()), rear);
  EXPECT_GT(goal.distanceGoal(jammed.get()), goal.distanceGoal(setup.initialState().get()));
}

class PaperExperiment : public ::testing::TestWithParam<std::string>
{
};

TEST_P(PaperExperiment, SolvesNineOfTenSeedsWithKnowledge)
{
  MotionPlanner planner(paperRoom(), reasoner());
  int solved = 0;
  for (unsigned int seed = 1; seed <= 10; ++seed)
  {
    PlanRequest request;
    request.planner = GetParam();
    request.seed = seed;
    request.time_limit = 10.0;
    const auto result = planner.plan(request);
    solved += result.success;
    if (result.success)
    {
      const auto& last = result.trajectory.back();
      const auto& car = last[bodyIndex(paperRoom(), "car")];
      EXPECT_GT(std::abs(car.x - 1.2), 0.85 - 1e-6) << "seed " << seed << ": the car is still on the goal";
      EXPECT_GT(result.knowledge.reasoner_queries, 0u);
      EXPECT_GT(result.knowledge.seconds, 0.0);
    }
  }
  EXPECT_GE(solved, 9);
}

INSTANTIATE_TEST_SUITE_P(Planners, PaperExperiment, ::testing::Values("KPIECE1", "RRT", "SST"));

TEST(MotionPlanner, BaselineRunsAndAsksNoReasoner)
{
  MotionPlanner planner(paperRoom(), reasoner());
  PlanRequest request;
  request.use_knowledge = false;
  request.time_limit = 10.0;
  const auto result = planner.plan(request);
  EXPECT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.knowledge.reasoner_queries, 0u);
  EXPECT_EQ(result.knowledge.seconds, 0.0);
  EXPECT_GT(result.tree_states, 0u);
}

TEST(MotionPlanner, ReSimulationFromTheStartAgreesWithTheTree)
{
  // with 8 bodies several contacts happen per step; before the broad phase's pairs were sorted, their
  // order depended on what had been simulated before, and this plan's re-simulation met a forbidden
  // contact the tree had not
  const Scene clutter = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  MotionPlanner planner(clutter, reasoner());
  PlanRequest request;
  request.planner = "RRT";
  request.seed = 20;
  request.time_limit = 10.0;
  const auto result = planner.plan(request);
  EXPECT_TRUE(result.exact);
  EXPECT_TRUE(result.success) << result.message;
}

TEST(MotionPlanner, SameSeedSamePath)
{
  MotionPlanner planner(paperRoom(), reasoner());
  PlanRequest request;
  request.planner = "RRT";
  request.seed = 7;
  const auto a = planner.plan(request);
  request.seed = 8;
  planner.plan(request);
  request.seed = 7;
  const auto b = planner.plan(request);
  ASSERT_TRUE(a.success && b.success);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t i = 0; i < a.trajectory.size(); ++i)
    for (size_t body = 0; body < a.trajectory[i].size(); ++body)
    {
      ASSERT_EQ(a.trajectory[i][body].x, b.trajectory[i][body].x);
      ASSERT_EQ(a.trajectory[i][body].y, b.trajectory[i][body].y);
    }
}

TEST(MotionPlanner, RacingInstancesAnswerWithTheWinnersSeed)
{
  ASSERT_TRUE(odeRandomPerThread());
  const Scene clutter = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  MotionPlanner planner(clutter, reasoner());
  PlanRequest request;
  request.planner = "KPIECE1";
  request.parameters.threads = 2;
  request.parameters.parallel_mode = "race";  // auto grows one tree (test_batch_kpiece1)
  for (const unsigned int seed : {1u, 2u, 3u, 4u, 5u, 6u})
  {
    request.seed = seed;
    const auto result = planner.plan(request);
    ASSERT_TRUE(result.success) << "seed " << seed << ": " << result.message;
    EXPECT_TRUE(result.seed == seed || result.seed == seed + 1) << result.seed;
    EXPECT_FALSE(result.steps.empty());
  }
  request.parameters.threads = 1;
  request.seed = 3;
  EXPECT_EQ(planner.plan(request).seed, 3u);
}

TEST(MotionPlanner, ARacingAnswerIsTheRunOfOneInstanceWithItsSeed)
{
  // the answer names its seed: one instance planning with that seed must give the same tree and path
  ASSERT_TRUE(odeRandomPerThread());
  const Scene clutter = loadScene(kSource + "/scenes/clutter_8/scene.yaml");
  MotionPlanner planner(clutter, reasoner());
  for (const std::string name : {"KPIECE1", "PDST", "SST"})
    for (const bool knowledge : {true, false})
      for (const unsigned int seed : {1u, 4u})
      {
        PlanRequest request;
        request.planner = name;
        request.use_knowledge = knowledge;
        request.seed = seed;
        request.parameters.threads = 2;
        request.parameters.parallel_mode = "race";
        const auto raced = planner.plan(request);
        ASSERT_TRUE(raced.success) << name << " seed " << seed << ": " << raced.message;
        request.parameters.threads = 1;
        request.seed = raced.seed;
        const auto alone = planner.plan(request);
        ASSERT_TRUE(alone.success) << name << " seed " << raced.seed << ": " << alone.message;
        EXPECT_EQ(raced.tree_states, alone.tree_states) << name << (knowledge ? " knowledge" : " baseline")
                                                        << " seed " << raced.seed;
        ASSERT_EQ(raced.trajectory.size(), alone.trajectory.size()) << name << " seed " << raced.seed;
        for (size_t i = 0; i < alone.trajectory.size(); ++i)
          ASSERT_EQ(raced.trajectory[i][raced.robot].x, alone.trajectory[i][raced.robot].x);
      }
}

TEST(MotionPlanner, WorldsSteppedAtOnceInTwoThreadsHaveTheirOwnFutures)
{
  // each world alone, then both at once, five times: QuickStep's random reordering must not mix them
  PushExperiment one(true), other(true);
  const auto pushOne = [&] { return one.run(0.45, 0.6, 0.8, 0.1, 1.5); };
  const auto pushOther = [&] { return other.run(0.5, 0.55, 1.0, -0.1, 1.5); };
  const auto alone_one = pushOne(), alone_other = pushOther();
  const size_t bytes = one.setup->physics().stateDimension() * sizeof(double);
  const auto same = [bytes](const ompl::base::ScopedState<>& a, const ompl::base::ScopedState<>& b) {
    return std::memcmp(a->as<ompl::base::RealVectorStateSpace::StateType>()->values,
                       b->as<ompl::base::RealVectorStateSpace::StateType>()->values, bytes) == 0;
  };
  for (int round = 0; round < 5; ++round)
  {
    ompl::base::ScopedState<> at_once(one.setup->spaceInformation()->getStateSpace());
    std::thread beside([&] { at_once = pushOther(); });
    const auto mine = pushOne();
    beside.join();
    EXPECT_TRUE(same(mine, alone_one)) << "round " << round;
    EXPECT_TRUE(same(at_once, alone_other)) << "round " << round;
  }
}

TEST(MotionPlanner, BadRequestsGetAMessage)
{
  MotionPlanner planner(paperRoom(), reasoner());
  PlanRequest request;
  request.planner = "AStar";
  auto result = planner.plan(request);
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.message.find("unknown planner 'AStar'"), std::string::npos) << result.message;
  request.planner = "KPIECE1";
  request.time_limit = -1.0;
  result = planner.plan(request);
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.message.find("time_limit"), std::string::npos) << result.message;
  request.time_limit = 1.0;
  request.parameters.heading_bias = 1.5;
  result = planner.plan(request);
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.message.find("heading_bias"), std::string::npos) << result.message;
  request.parameters.heading_bias = 0.6;
  request.parameters.propagation_step = 0.015;
  result = planner.plan(request);
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.message.find("multiple"), std::string::npos) << result.message;
  request.parameters.propagation_step = 0.05;
  for (const unsigned int threads : {0u, 65u})
  {
    request.parameters.threads = threads;
    result = planner.plan(request);
    EXPECT_FALSE(result.attempted);
    EXPECT_NE(result.message.find("threads must be between 1 and 64"), std::string::npos) << result.message;
  }
}

TEST(MotionPlanner, SeedZeroIsRefused)
{
  MotionPlanner planner(paperRoom(), reasoner());
  PlanRequest request;
  request.seed = 0;
  const auto result = planner.plan(request);
  EXPECT_FALSE(result.attempted);
  EXPECT_NE(result.message.find("seed must be at least 1"), std::string::npos) << result.message;
}

TEST(MotionPlanner, OmplParametersAreSetByName)
{
  MotionPlanner planner(paperRoom(), reasoner());
  PlanRequest request;
  request.parameters.ompl_parameters = {{"border_fraction", "0.5"}};
  const auto tuned = planner.plan(request);
  EXPECT_TRUE(tuned.success) << tuned.message;
  request.parameters.ompl_parameters = {{"no_such_parameter", "1"}};
  const auto refused = planner.plan(request);
  EXPECT_FALSE(refused.success);
  EXPECT_NE(refused.message.find("KPIECE1 refuses parameter 'no_such_parameter'"), std::string::npos)
      << refused.message;
  EXPECT_NE(refused.message.find("border_fraction"), std::string::npos) << refused.message;  // lists the known ones
}

TEST(MotionPlanner, ThePlanDescribesItsStart)
{
  MotionPlanner planner(paperRoom(), reasoner());
  PlanRequest request;
  request.use_knowledge = false;
  const auto result = planner.plan(request);
  EXPECT_DOUBLE_EQ(result.goal_radius, 0.35);
  ASSERT_EQ(result.start_regions.size(), 2u);  // the car's front and rear
  for (const auto& region : result.start_regions)
  {
    EXPECT_EQ(region.object, "car");
    EXPECT_TRUE(region.valid) << region.element;
    EXPECT_NEAR(std::abs(region.world.cx - 1.2), 0.5 + 0.25, 1e-9) << region.element;  // half length + half depth
  }
}

TEST(MotionPlanner, ProgressFollowsTheTreeAndNamesTheStep)
{
  MotionPlanner planner(paperRoom(), reasoner());
  PlanRequest request;
  request.planner = "KPIECE1";
  request.progress = std::make_shared<PlanProgress>();
  EXPECT_FALSE(request.progress->snapshot().planning);
  const auto result = planner.plan(request);
  ASSERT_TRUE(result.success) << result.message;
  const auto progress = request.progress->snapshot();
  EXPECT_FALSE(progress.planning);
  EXPECT_NEAR(progress.elapsed, result.planning_time, 0.05);
  // every state of the tree was tested against the goal once (the start too; the solution's last state maybe twice)
  EXPECT_GE(progress.tree_states + 1, result.tree_states);
  EXPECT_LE(progress.tree_states, result.tree_states + 2);
  EXPECT_DOUBLE_EQ(progress.best_goal_distance, 0.0);  // the goal was reached
  EXPECT_EQ(progress.manipulation_step, "reach the goal");

  PlanRequest same = request;  // watching the tree grow does not change it
  same.progress.reset();
  EXPECT_EQ(planner.plan(same).tree_states, result.tree_states);
}

TEST(MotionPlanner, ProgressOfAPlanThatCannotReachTheGoalShowsThePush)
{
  MotionPlanner planner(paperRoom(), reasoner());
  PlanRequest request;
  request.planner = "RRT";
  request.time_limit = 0.002;  // far too short to push the car off the goal (a solution takes ~80 states)
  request.progress = std::make_shared<PlanProgress>();
  const auto result = planner.plan(request);
  ASSERT_FALSE(result.success);
  const auto progress = request.progress->snapshot();
  EXPECT_GT(progress.best_goal_distance, 0.0);
  EXPECT_EQ(progress.manipulation_step.rfind("push 'car' from car_", 0), 0u) << progress.manipulation_step;
  EXPECT_GT(progress.tree_states, 0u);
}

TEST(MotionPlanner, TheSolutionSaysWhatKnowledgeSawAtEachSample)
{
  MotionPlanner planner(paperRoom(), reasoner());
  PlanRequest request;
  request.planner = "KPIECE1";
  request.seed = 3;
  const auto result = planner.plan(request);
  ASSERT_TRUE(result.success) << result.message;
  ASSERT_EQ(result.region_validity.size(), result.trajectory.size());
  ASSERT_EQ(result.manipulation_steps.size(), result.trajectory.size());
  for (const auto& row : result.region_validity)
    ASSERT_EQ(row.size(), result.start_regions.size());
  for (size_t r = 0; r < result.start_regions.size(); ++r)
    EXPECT_EQ(result.region_validity.front()[r], result.start_regions[r].valid);
  EXPECT_EQ(result.manipulation_steps.front().rfind("push 'car' from car_", 0), 0u) << result.manipulation_steps.front();
  EXPECT_EQ(result.manipulation_steps.back(), "reach the goal");

  request.use_knowledge = false;  // no kappa: the start's validity throughout, and no push to lead to
  const auto baseline = planner.plan(request);
  ASSERT_TRUE(baseline.success) << baseline.message;
  for (const auto& row : baseline.region_validity)
    for (size_t r = 0; r < row.size(); ++r)
      EXPECT_EQ(row[r], baseline.start_regions[r].valid);
  for (const auto& step : baseline.manipulation_steps)
    EXPECT_EQ(step, "reach the goal");
}

TEST(MotionPlanner, DescribeGivesTheStartWithoutPlanning)
{
  MotionPlanner planner(paperRoom(), reasoner());
  const auto described = planner.describe(PlanRequest());
  EXPECT_FALSE(described.attempted);
  EXPECT_EQ(described.message, "described");
  EXPECT_EQ(described.tree_states, 0u);
  ASSERT_EQ(described.start_regions.size(), 2u);
  EXPECT_EQ(described.start_regions[0].body, bodyIndex(paperRoom(), "car"));
  EXPECT_GT(described.goal_radius, 0.0);
  ASSERT_EQ(described.manipulation_steps.size(), 1u);
  EXPECT_EQ(described.manipulation_steps[0].rfind("push 'car' from car_", 0), 0u) << described.manipulation_steps[0];
  PlanRequest bad;
  bad.seed = 0;
  EXPECT_NE(planner.describe(bad).message.find("seed"), std::string::npos);
}

TEST(MotionPlanner, AnInfeasibleGoalIsAnsweredBeforeATreeGrows)
{
  for (const auto& [name, reason] :
       {std::pair<std::string, std::string>{"too_heavy", "goal occupied by 'heavy_1': fixed (too heavy: 49.1 N of "
                                                          "friction > maxPushForce 30.0 N)"},
        {"boxed_in", "'car' cannot leave the goal: car_front blocked by 'pillar_1', car_rear blocked by 'pillar_2' "
                     "(fixed)"},
        {"chain_boxed_in", "'car' cannot leave the goal: car_front blocked by 'cart_1' (movable, but cart_1_front "
                           "blocked by 'pillar_2', cart_1_rear blocked by 'pillar_3'), pushed from car_rear it runs "
                           "into 'pillar_1' (fixed)"}})
  {
    const Scene scene = loadScene(kSource + "/scenes/" + name + "/scene.yaml");
    MotionPlanner planner(scene, reasoner());
    PlanRequest request;
    request.time_limit = 10.0;
    const auto result = planner.plan(request);
    EXPECT_TRUE(result.attempted) << name;
    EXPECT_TRUE(result.infeasible) << name;
    EXPECT_FALSE(result.success) << name;
    EXPECT_EQ(result.message, "infeasible: " + reason);
    EXPECT_EQ(result.tree_states, 0u) << name;
    EXPECT_LT(result.planning_time, 0.1) << name;

    request.use_knowledge = false;  // the baseline is the comparison: it plans, and cannot succeed
    request.time_limit = 0.2;
    const auto baseline = planner.plan(request);
    EXPECT_FALSE(baseline.infeasible) << name;
    EXPECT_FALSE(baseline.success) << name;
    EXPECT_GT(baseline.tree_states, 0u) << name;
  }
}

TEST(MotionPlanner, NoFeasibleSceneIsDeclaredInfeasible)
{
  for (const char* name : {"paper_room", "paper_room_side", "weak_push", "blocked_front", "corridor", "clutter_4",
                           "clutter_8", "clutter_line_16"})
  {
    const Scene scene = loadScene(kSource + "/scenes/" + name + "/scene.yaml");
    MotionPlanner planner(scene, reasoner());
    PlanRequest request;
    request.time_limit = 0.05;
    EXPECT_FALSE(planner.plan(request).infeasible) << name;
  }
}
