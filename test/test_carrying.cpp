// Pick and place: the gripper in the physics, the grasp and place rules, the carry guidance, and plans that
// carry a body (scenes niche and carry_to_target).
#include "core_fixture.h"

#include "ontological_planner/motion_planner.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace test_support;

namespace
{
const Scene& niche()
{
  static const Scene scene = loadScene(kSource + "/scenes/niche/scene.yaml");
  return scene;
}

const Scene& carryToTarget()
{
  static const Scene scene = loadScene(kSource + "/scenes/carry_to_target/scene.yaml");
  return scene;
}

// the robot (radius 0.2) touching the west face (x = 2.65) of crate_1 in the niche, inside its grasp region
constexpr double kGraspX = 2.45, kGraspY = 0.6;
}  // namespace

TEST(Knowledge, TheGripperAndItsGraspRegionsComeFromTheOwl)
{
  const PushExperiment niche_room(true, niche());
  const AbstractKnowledge& k = niche_room.setup->knowledge();
  ASSERT_TRUE(k.canPick());
  EXPECT_DOUBLE_EQ(k.task.max_payload, 3.0);
  EXPECT_DOUBLE_EQ(k.task.grasp_region_depth, 0.3);
  const size_t crate = bodyIndex(niche(), "crate_1");
  EXPECT_EQ(k.graspRegionsOf(crate).size(), 4u);
  EXPECT_TRUE(k.graspRegionsOf(bodyIndex(niche(), "car")).empty());  // 0.5 m wide: beyond the 0.35 m span
  const PushExperiment paper(true);
  EXPECT_FALSE(paper.setup->knowledge().canPick());  // no gripper: two control values, no held body in the state
  EXPECT_EQ(paper.setup->spaceInformation()->getControlSpace()->getDimension(), 2u);
  EXPECT_EQ(niche_room.setup->spaceInformation()->getControlSpace()->getDimension(), 3u);
}

TEST(Knowledge, AScenesObjectGoalMustBeTheOnesOfItsOwl)
{
  const auto errorOf = [](const std::string& file) -> std::string {
    const Scene scene = loadScene(kSource + "/test/scenes/bad/" + file);
    try
    {
      formulateOntology(reasoner(), scene);
    }
    catch (const SceneError& e)
    {
      return e.what();
    }
    return "";
  };
  const std::string radius = errorOf("goal_object_other_radius.yaml");
  EXPECT_NE(radius.find("goal_object_other_radius.yaml: goal.radius 0.500000 differs from the regionRadius 0.350000"),
            std::string::npos) << radius;
  const std::string object = errorOf("goal_object_not_in_owl.yaml");
  EXPECT_NE(object.find("goal.object: the scene asks for 'crate_1', the GoalState of"), std::string::npos) << object;
}

TEST(Kappa, TheCrateOnTheGoalIsToBeCarriedToFreeFloorOutsideTheNiche)
{
  PushExperiment experiment(true, niche());
  const auto start = experiment.setup->initialState();
  const auto kappa = experiment.setup->propagator().knowledgeOf(start.get());
  const size_t crate = bodyIndex(niche(), "crate_1");
  ASSERT_TRUE(kappa->carried);
  EXPECT_EQ(*kappa->carried, crate);
  EXPECT_FALSE(kappa->target_first);
  ASSERT_FALSE(kappa->place_regions.empty());
  for (const auto& region : kappa->place_regions)
    EXPECT_FALSE(region.cx > 1.5 && std::abs(region.cy - 0.6) < 0.5) << region.cx << ", " << region.cy;  // not in the niche
  const AbstractKnowledge& k = experiment.setup->knowledge();
  for (const size_t r : k.graspRegionsOf(crate))  // only the face towards the niche's mouth has room for the robot
    EXPECT_EQ(kappa->grasp_valid[r], k.grasp_regions[r].element == "crate_1_nx") << k.grasp_regions[r].element;
}

TEST(Gripper, GraspAttachesOnlyWhatTheRobotTouchesWithinItsLimits)
{
  PushExperiment experiment(false, niche());
  PhysicsWorld& physics = experiment.setup->physics();
  physics.writeState(stateValues(experiment.startWithRobotAt(kGraspX, kGraspY).get()));
  ASSERT_TRUE(physics.graspableBody());
  EXPECT_EQ(*physics.graspableBody(), bodyIndex(niche(), "crate_1"));
  physics.writeState(stateValues(experiment.startWithRobotAt(2.3, kGraspY).get()));  // 15 cm short of the crate
  EXPECT_FALSE(physics.graspableBody());
  physics.writeState(stateValues(experiment.startWithRobotAt(-0.5, 1.05).get()));  // touching the car: too wide
  EXPECT_FALSE(physics.graspableBody());
}

TEST(Gripper, AHeldBodyMovesWithTheRobotAndIsPutDownByRelease)
{
  PushExperiment experiment(false, niche());
  const auto grasped = experiment.run(kGraspX, kGraspY, -0.5, 0.0, 1.0, GripperCommand::Grasp);
  ASSERT_TRUE(experiment.valid(grasped));
  ASSERT_EQ(experiment.held(grasped), bodyIndex(niche(), "crate_1"));
  const double robot_moved = kGraspX - experiment.bodyCoordinate(grasped, "robot", 0);
  const double crate_moved = 2.8 - experiment.bodyCoordinate(grasped, "crate_1", 0);
  EXPECT_GT(robot_moved, 0.4);
  EXPECT_NEAR(crate_moved, robot_moved, 0.01);  // carried out of the niche, not pushed deeper
  const auto released = experiment.propagate(grasped, -0.5, 0.0, 0.5, GripperCommand::Release);  // and away
  EXPECT_TRUE(experiment.valid(released));
  EXPECT_FALSE(experiment.held(released));
  const double crate_x = experiment.bodyCoordinate(released, "crate_1", 0);
  EXPECT_NEAR(crate_x, experiment.bodyCoordinate(grasped, "crate_1", 0), 0.05);  // let go: it slides to rest
  EXPECT_LT(experiment.bodyCoordinate(released, "robot", 0), crate_x - 0.35);
  // the same grasp without the gripper command: the robot backs away alone
  const auto kept = experiment.run(kGraspX, kGraspY, -0.5, 0.0, 1.0);
  EXPECT_FALSE(experiment.held(kept));
  EXPECT_NEAR(experiment.bodyCoordinate(kept, "crate_1", 0), 2.8, 1e-6);
}

TEST(Gripper, AHeldBodyTouchingAWallInvalidatesTheState)
{
  PushExperiment experiment(false, niche());
  const auto grasped = experiment.run(kGraspX, kGraspY, -0.5, 0.0, 1.0, GripperCommand::Grasp);
  ASSERT_TRUE(experiment.valid(grasped));
  const auto into_wall = experiment.propagate(grasped, 0.0, 1.0, 1.0);  // the crate swung north into niche_north
  EXPECT_FALSE(experiment.valid(into_wall));
}

TEST(Gripper, ASleepingBodyGraspedFromJustOutsideItsWakingReachIsWokenOnce)
{
  // 2.5 cm from the crate, at rest: the crate sleeps (out of the 2 cm waking reach) and is grasped (3 cm);
  // moving, the robot's reach grows over where the crate slept, which must not wake it a second time
  PushExperiment experiment(false, niche());
  const auto grasped = experiment.run(kGraspX - 0.025, kGraspY, 0.0, 0.5, 0.2, GripperCommand::Grasp);
  ASSERT_EQ(experiment.held(grasped), bodyIndex(niche(), "crate_1"));
  EXPECT_TRUE(experiment.valid(grasped));
  EXPECT_NEAR(experiment.bodyCoordinate(grasped, "crate_1", 1), kGraspY + 0.1, 0.02);  // carried along
  EXPECT_TRUE(experiment.valid(experiment.propagate(grasped, -0.5, -0.1, 1.0)));
}

TEST(Gripper, ABodyGraspedWhereItLeansOnAWallIsLiftedOffItButHittingTheWallAgainIsForbidden)
{
  PushExperiment experiment(false, niche());
  auto start = experiment.startWithRobotAt(2.5, kGraspY);  // the crate pushed against the east wall (x = 3.0)
  const auto crate = static_cast<unsigned int>(experiment.setup->stateSpace().positionIndex(bodyIndex(niche(), "crate_1")));
  start[crate] = 2.85;
  const auto lifted = experiment.propagate(start, -0.5, 0.0, 0.5, GripperCommand::Grasp);
  ASSERT_TRUE(experiment.held(lifted));
  EXPECT_TRUE(experiment.valid(lifted));
  EXPECT_FALSE(experiment.valid(experiment.propagate(lifted, 0.8, 0.0, 1.0)));  // carried back into the wall
}

TEST(Rules, WithKnowledgeAGraspOutsideAValidGraspRegionAndAReleaseOutsideAPlaceRegionAreInvalid)
{
  PushExperiment knowledge(true, niche());
  const auto grasped = knowledge.run(kGraspX, kGraspY, -0.5, 0.0, 0.5, GripperCommand::Grasp);
  ASSERT_TRUE(knowledge.valid(grasped));
  EXPECT_TRUE(knowledge.held(grasped));
  // releasing inside the niche: no place region there
  EXPECT_FALSE(knowledge.valid(knowledge.propagate(grasped, 0.0, 0.0, 0.1, GripperCommand::Release)));
  // carried out of the niche, onto free floor: the release is valid
  const auto outside = knowledge.propagate(grasped, -0.5, 0.0, 3.0);
  ASSERT_TRUE(knowledge.valid(outside));
  EXPECT_LT(knowledge.bodyCoordinate(outside, "crate_1", 0), 1.2);
  const auto put_down = knowledge.propagate(outside, 0.0, 0.0, 0.1, GripperCommand::Release);
  EXPECT_TRUE(knowledge.valid(put_down));
  EXPECT_FALSE(knowledge.held(put_down));
  // a grasp of nothing, and of the car, is invalid with knowledge and a no-op in the baseline
  EXPECT_FALSE(knowledge.valid(knowledge.run(0.0, 0.0, 0.0, 0.0, 0.1, GripperCommand::Grasp)));
  PushExperiment baseline(false, niche());
  const auto nothing = baseline.run(0.0, 0.0, 0.0, 0.0, 0.1, GripperCommand::Grasp);
  EXPECT_TRUE(baseline.valid(nothing));
  EXPECT_FALSE(baseline.held(nothing));
}

TEST(Rules, WithKnowledgeTheCrateIsGraspedOnlyFromItsGraspRegion)
{
  PushExperiment knowledge(true, carryToTarget());
  // crate_1 at (-1.5, 0): touched from its south face at (-1.5, -0.35), inside the grasp region
  EXPECT_TRUE(knowledge.held(knowledge.run(-1.5, -0.35, 0.0, 0.0, 0.1, GripperCommand::Grasp)));
  // touched at its south-west corner: physically graspable, outside every grasp region
  PushExperiment baseline(false, carryToTarget());
  const auto corner_baseline = baseline.run(-1.83, -0.33, 0.0, 0.0, 0.1, GripperCommand::Grasp);
  EXPECT_TRUE(baseline.held(corner_baseline));
  EXPECT_FALSE(knowledge.valid(knowledge.run(-1.83, -0.33, 0.0, 0.0, 0.1, GripperCommand::Grasp)));
}

TEST(Propagation, TheSameStateAndGraspGiveTheSameFuture)
{
  PushExperiment experiment(true, niche());
  const auto first = experiment.run(kGraspX, kGraspY, -0.5, 0.1, 1.0, GripperCommand::Grasp);
  experiment.run(-2.0, -1.0, 1.0, 0.0, 1.0);  // something else in between
  const auto second = experiment.run(kGraspX, kGraspY, -0.5, 0.1, 1.0, GripperCommand::Grasp);
  for (unsigned int i = 0; i < experiment.setup->stateSpace().getDimension(); ++i)
    EXPECT_EQ(first[i], second[i]) << i;
}

namespace
{
PlanResult planOn(const Scene& scene, const std::string& planner, bool knowledge, unsigned int seed)
{
  MotionPlanner motion_planner(scene, reasoner());
  PlanRequest request;
  request.planner = planner;
  request.time_limit = 20.0;
  request.seed = seed;
  request.use_knowledge = knowledge;
  return motion_planner.plan(request);
}

bool hasStep(const PlanResult& result, const std::string& action, const std::string& body)
{
  for (const auto& step : result.steps)
    if (step.action == action && step.body == body)
      return true;
  return false;
}
}  // namespace

TEST(Plan, TheNicheIsClearedByCarryingTheCrateOutAndTheReSimulatedPlanReachesTheGoal)
{
  const PlanResult result = planOn(niche(), "KPIECE1", true, 1);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_TRUE(hasStep(result, "pick", "crate_1"));
  EXPECT_TRUE(hasStep(result, "place", "crate_1"));
  const size_t crate = bodyIndex(niche(), "crate_1");
  EXPECT_LT(result.trajectory.back()[crate].x, 1.6);  // out of the niche
}

TEST(Plan, TheCrateIsCarriedToItsTarget)
{
  const PlanResult result = planOn(carryToTarget(), "KPIECE1", true, 1);
  ASSERT_TRUE(result.success) << result.message;
  const Pose2D& crate = result.trajectory.back()[bodyIndex(carryToTarget(), "crate_1")];
  EXPECT_LE(std::hypot(crate.x - 1.8, crate.y - 0.5), 0.35);
}
