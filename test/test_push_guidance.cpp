// gtest (ROS-free, no OMPL state): PushGuidance over poses and the kappa of those poses.
#include "core_fixture.h"

#include "ontological_planner/knowledge_instantiator.h"
#include "ontological_planner/push_guidance.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace test_support;

namespace
{
/** A scene's K, its guidance, and kappa of any poses. */
struct Guided
{
  explicit Guided(const Scene& s)
    : scene(s)
    , knowledge(formulateOntology(reasoner(), scene))
    , guidance(scene, knowledge)
    , xi(reasoner(), scene, knowledge, KnowledgeInstantiator::Mode::Verify)
  {
    for (const auto& b : scene.bodies)
      start.push_back({b.x, b.y, b.yaw});
  }
  std::vector<Pose2D> with(const std::string& body, double x, double y) const
  {
    auto poses = start;
    poses[bodyIndex(scene, body)] = {x, y, poses[bodyIndex(scene, body)].yaw};
    return poses;
  }
  std::shared_ptr<const InstantiatedKnowledge> kappa(const std::vector<Pose2D>& poses) { return xi.instantiate(poses); }
  size_t region(const std::string& body, bool rear) const
  {
    for (const size_t r : knowledge.regionsOf(bodyIndex(scene, body)))
      if ((knowledge.regions[r].local.cx < 0) == rear)
        return r;
    return knowledge.regions.size();
  }

  const Scene& scene;
  AbstractKnowledge knowledge;
  PushGuidance guidance;
  KnowledgeInstantiator xi;
  std::vector<Pose2D> start;
};

const Scene& corridor()
{
  static const Scene scene = loadScene(kSource + "/scenes/corridor/scene.yaml");
  return scene;
}
}  // namespace

TEST(PushGuidance, TheGoalIsOccupiedUntilTheCarLeavesIt)
{
  Guided g(paperRoom());
  EXPECT_FALSE(g.guidance.goalRegionFree(g.start));
  EXPECT_GT(g.guidance.goalPenetration(g.start, bodyIndex(paperRoom(), "car")), 0.0);
  const auto cleared = g.with("car", -0.5, 0.6);
  EXPECT_TRUE(g.guidance.goalRegionFree(cleared));
  EXPECT_LE(g.guidance.goalPenetration(cleared, bodyIndex(paperRoom(), "car")), 0.0);
}

TEST(PushGuidance, RemainingPushShrinksAsTheCarIsPushed)
{
  Guided g(paperRoom());
  const size_t rear = g.region("car", true), front = g.region("car", false);
  EXPECT_NEAR(g.guidance.remainingPush(g.start, rear), 0.5 + 0.35, 1e-9);  // half car length + goal radius
  const auto pushed = g.with("car", 1.5, 0.6);                             // 0.3 towards +x
  EXPECT_NEAR(g.guidance.remainingPush(pushed, rear), 0.55, 1e-9);
  EXPECT_NEAR(g.guidance.remainingPush(pushed, front), 1.15, 1e-9);
  EXPECT_DOUBLE_EQ(g.guidance.remainingPush(g.with("car", 3.0, 0.6), rear), 0.0);
}

TEST(PushGuidance, ThePushRegionIsTheNearerUnobstructedOne)
{
  Guided g(paperRoom());
  const auto west = g.with("robot", -2.2, -1.2);
  const auto east = g.with("robot", 2.6, 0.6);
  const auto from_west = g.guidance.choosePush(west, *g.kappa(west));
  const auto from_east = g.guidance.choosePush(east, *g.kappa(east));
  ASSERT_TRUE(from_west && from_east);
  EXPECT_EQ(from_west->region, g.region("car", true));
  EXPECT_EQ(from_east->region, g.region("car", false));
  EXPECT_DOUBLE_EQ(g.guidance.goalDistance(west, *g.kappa(west)), from_west->cost);
}

TEST(PushGuidance, NoPushOnceTheGoalIsFree)
{
  Guided g(paperRoom());
  const auto cleared = g.with("car", -0.5, 0.6);
  const auto kappa = g.kappa(cleared);
  EXPECT_FALSE(g.guidance.choosePush(cleared, *kappa).has_value());
  EXPECT_DOUBLE_EQ(g.guidance.goalDistance(cleared, *kappa), g.guidance.robotDistanceToGoal(cleared));
  const auto h = g.guidance.heading(cleared, *kappa);  // straight to the goal
  const Pose2D& robot = cleared[g.knowledge.robot];
  const double d = std::hypot(g.scene.goal_x - robot.x, g.scene.goal_y - robot.y);
  EXPECT_NEAR(h[0], (g.scene.goal_x - robot.x) / d, 1e-12);
  EXPECT_NEAR(h[1], (g.scene.goal_y - robot.y) / d, 1e-12);
}

TEST(PushGuidance, InsideThePushRegionTheHeadingIsThePush)
{
  Guided g(paperRoom());
  const size_t rear = g.region("car", true);
  const RegionModel& model = g.knowledge.regions[rear];
  const PlanarBox box = toWorld(g.start[model.body], model.local);
  const auto inside = g.with("robot", box.cx, box.cy);
  const auto h = g.guidance.heading(inside, *g.kappa(inside));
  EXPECT_NEAR(h[0], 1.0, 1e-9);  // the rear push moves the car towards +x
  EXPECT_NEAR(h[1], 0.0, 1e-9);
}

TEST(PushGuidance, ApproachingTheRegionLowersTheGoalDistance)
{
  Guided g(paperRoom());
  const auto far = g.with("robot", -2.2, -1.2), near = g.with("robot", 0.2, 0.3);
  EXPECT_LT(g.guidance.goalDistance(near, *g.kappa(near)), g.guidance.goalDistance(far, *g.kappa(far)));
}

TEST(PushGuidance, ThePushIntoTheWallIsObstructed)
{
  Guided g(corridor());
  const auto kappa = g.kappa(g.start);
  EXPECT_TRUE(g.guidance.pushObstructed(g.start, *kappa, g.region("car", true)));
  EXPECT_FALSE(g.guidance.pushObstructed(g.start, *kappa, g.region("car", false)));
  const auto choice = g.guidance.choosePush(g.start, *kappa);
  ASSERT_TRUE(choice.has_value());
  EXPECT_EQ(choice->region, g.region("car", false));  // the robot is sent round to the front
  EXPECT_EQ(g.xi.statistics().mismatches, 0u);
}

TEST(PushGuidance, TheManipulationStepIsSaidInWords)
{
  Guided g(paperRoom());
  const auto west = g.with("robot", -2.2, -1.2);
  const std::string step = g.guidance.manipulationStep(west, g.kappa(west).get());
  EXPECT_EQ(step.rfind("push 'car' from car_", 0), 0u) << step;
  EXPECT_NE(step.find("0.85 m to clear the goal"), std::string::npos) << step;  // half car length + goal radius
  EXPECT_EQ(g.guidance.manipulationStep(west, nullptr), "reach the goal");   // the baseline
  const auto cleared = g.with("car", -0.5, 0.6);
  EXPECT_EQ(g.guidance.manipulationStep(cleared, g.kappa(cleared).get()), "reach the goal");
}

TEST(PushGuidance, AnOccupierWithoutAValidRegionIsNamed)
{
  Guided g(paperRoom());
  // a wall moved into each of the car's regions: neither is valid (rule 4)
  const size_t car = bodyIndex(paperRoom(), "car");
  const PlanarBox front = toWorld(g.start[car], g.knowledge.regions[g.region("car", false)].local);
  const PlanarBox rear = toWorld(g.start[car], g.knowledge.regions[g.region("car", true)].local);
  auto poses = g.with("wall_east", front.cx, front.cy);
  poses[bodyIndex(paperRoom(), "wall_west")] = {rear.cx, rear.cy, 0.0};
  EXPECT_EQ(g.guidance.manipulationStep(poses, g.kappa(poses).get()),
            "free the goal: 'car' has no valid manipulation region");
}

TEST(PushGuidance, AClearingPlanIsFollowedStepByStep)
{
  // chain_1: a cart across the car's front region, a pillar ahead of the car (its rear push is obstructed)
  static const Scene chain = loadScene(kSource + "/scenes/chain_1/scene.yaml");
  Guided g(chain);
  const auto kappa = g.kappa(g.start);
  ASSERT_EQ(kappa->clearing_plan.size(), 2u);
  const size_t cart = bodyIndex(chain, "cart_1"), car = bodyIndex(chain, "car");
  const auto first = g.guidance.choosePush(g.start, *kappa);
  ASSERT_TRUE(first);
  EXPECT_EQ(g.knowledge.regions[first->region].body, cart);
  EXPECT_EQ(g.guidance.manipulationStep(g.start, kappa.get()),
            "push 'cart_1' from cart_1_rear (0.75 m to clear car_front of 'car')");  // the plan adds a margin
  EXPECT_GT(first->cost, kappa->clearing_plan[0].later_cost);  // the later step's cost is counted in

  // the cart half way out of the region: the same step, less to go; the goal distance shrinks with it
  auto halfway = g.start;
  halfway[cart].y += 0.4;
  EXPECT_EQ(g.guidance.choosePush(halfway, *kappa)->region, first->region);
  EXPECT_LT(g.guidance.goalDistance(halfway, *kappa), g.guidance.goalDistance(g.start, *kappa));

  // the cart out of the region: the next step, the car from its front region
  auto cleared = g.start;
  cleared[cart].y += 0.85;
  EXPECT_TRUE(g.guidance.stepAchieved(cleared, kappa->clearing_plan[0]));
  const auto second = g.guidance.choosePush(cleared, *kappa);
  ASSERT_TRUE(second);
  EXPECT_EQ(g.knowledge.regions[second->region].body, car);
  EXPECT_EQ(g.knowledge.regions[second->region].element, "car_front");
  EXPECT_LT(g.guidance.goalDistance(cleared, *kappa), g.guidance.goalDistance(halfway, *kappa));

  // both achieved: no step is left; kappa of that situation leads to the goal
  auto done = cleared;
  done[car].x -= 1.0;
  EXPECT_EQ(g.guidance.plannedStep(done, *kappa), nullptr);
  EXPECT_EQ(g.guidance.manipulationStep(done, g.kappa(done).get()), "reach the goal");
}

TEST(PushGuidance, APushRule7CanDoIsNoPlan)
{
  Guided g(paperRoom());  // the car can be pushed off the goal directly: the one-step plan is left to rule 7
  EXPECT_TRUE(g.kappa(g.start)->clearing_plan.empty());
}
