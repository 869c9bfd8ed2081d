// gtest (ROS-free): where the knowledge guidance leads the robot (PushGuidance::heading through KnowledgeGoal, with its detour
// round the body to push) and the control channel that follows it (KnowledgeControlSampler).
#include "core_fixture.h"
#include "ontological_planner/knowledge_control_sampler.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace test_support;

namespace
{
double angleBetween(double ax, double ay, double bx, double by)
{
  return std::acos(std::clamp((ax * bx + ay * by) / (std::hypot(ax, ay) * std::hypot(bx, by)), -1.0, 1.0));
}

struct Guidance
{
  explicit Guidance(const Scene& scene, bool use_knowledge = true)
    : scene(scene)
    , setup(scene, reasoner(), [use_knowledge] {
      PlanningOptions options;
      options.use_knowledge = use_knowledge;
      return options;
    }())
    , goal(setup.spaceInformation(), setup, 5)
  {
  }

  ompl::base::ScopedState<> withRobotAt(double x, double y, double car_x)
  {
    auto s = setup.initialState();
    const auto r = static_cast<unsigned int>(setup.stateSpace().positionIndex(setup.knowledge().robot));
    const auto c = static_cast<unsigned int>(setup.stateSpace().positionIndex(bodyIndex(scene, "car")));
    s[r] = x;
    s[r + 1] = y;
    s[c] = car_x;
    return s;
  }

  const Scene& scene;
  PlanningSetup setup;
  KnowledgeGoal goal;
};

const Scene& corridor()
{
  static const Scene scene = loadScene(kSource + "/scenes/corridor/scene.yaml");
  return scene;
}
}  // namespace

TEST(SegmentCrossesBox, InteriorCrossingsOnly)
{
  const PlanarBox box{0.0, 0.0, 0.0, 1.0, 0.5};
  EXPECT_TRUE(segmentCrossesBox(-2.0, 0.0, 2.0, 0.0, box));
  EXPECT_TRUE(segmentCrossesBox(-2.0, 0.2, 0.0, 0.0, box));   // ends inside
  EXPECT_FALSE(segmentCrossesBox(-2.0, 0.6, 2.0, 0.6, box));  // passes above
  EXPECT_FALSE(segmentCrossesBox(-2.0, 0.5, 2.0, 0.5, box));  // along the edge
  EXPECT_FALSE(segmentCrossesBox(-2.0, 0.0, -1.2, 0.0, box)); // stops short
  const PlanarBox turned{0.0, 0.0, M_PI / 4, 1.0, 0.1};
  EXPECT_TRUE(segmentCrossesBox(-0.5, 0.5, 0.5, -0.5, turned));
  EXPECT_FALSE(segmentCrossesBox(0.3, -0.3, 1.0, -1.0, turned));
}

TEST(Heading, TowardsThePushRegionThenAlongThePushThenToTheGoal)
{
  Guidance g(paperRoom());
  const auto& regions = g.setup.knowledge().regions;
  const auto start = g.withRobotAt(-2.2, -1.2, 1.2);
  const auto push_region = g.goal.pushRegion(start.get());
  ASSERT_TRUE(push_region.has_value());
  const size_t region = *push_region;
  ASSERT_LT(regions[region].local.cx, 0.0);  // the rear region
  std::vector<Pose2D> poses;
  g.setup.physics().poses(stateValues(start.get()), poses);
  const PlanarBox box = toWorld(poses[regions[region].body], regions[region].local);
  const auto to_region = *g.goal.heading(start.get());
  EXPECT_NEAR(angleBetween(to_region[0], to_region[1], box.cx + 2.2, box.cy + 1.2), 0.0, 1e-9);
  EXPECT_NEAR(std::hypot(to_region[0], to_region[1]), 1.0, 1e-12);

  // inside the rear region of the car (yaw 0): push along +x, the inverse of the rear face's normal
  const auto pushing = *g.goal.heading(g.withRobotAt(box.cx, box.cy, 1.2).get());
  EXPECT_NEAR(pushing[0], 1.0, 1e-9);
  EXPECT_NEAR(pushing[1], 0.0, 1e-9);

  // car pushed off the goal: straight to the goal
  const auto home = *g.goal.heading(g.withRobotAt(-2.2, -1.2, -0.5).get());
  EXPECT_NEAR(angleBetween(home[0], home[1], 1.2 + 2.2, 0.6 + 1.2), 0.0, 1e-9);
}

TEST(Heading, GoesRoundTheCarToReachTheRegionBehindIt)
{
  Guidance g(corridor());
  const Pose2D car{1.9, 0.0, 0.0};
  const PlanarBox footprint = toWorld(car, g.setup.scene().bodies[bodyIndex(corridor(), "car")].footprint());
  // west of the car, sent to its front (east) region: the straight way runs through the car
  const auto start = g.withRobotAt(-2.2, 0.0, 1.9);
  const auto heading = *g.goal.heading(start.get());
  EXPECT_GT(heading[0], 0.0);
  EXPECT_GT(std::abs(heading[1]), 0.05);
  EXPECT_FALSE(segmentCrossesBox(-2.2, 0.0, -2.2 + 5.0 * heading[0], 5.0 * heading[1], footprint));

  // beside the car (north of it): along it, not into it
  const auto beside = *g.goal.heading(g.withRobotAt(1.9, 0.5, 1.9).get());
  EXPECT_GT(beside[0], 0.9);
  EXPECT_FALSE(segmentCrossesBox(1.9, 0.5, 1.9 + beside[0], 0.5 + beside[1], footprint));

  // past the car's front: straight into the front region
  const auto past = *g.goal.heading(g.withRobotAt(2.8, 0.5, 1.9).get());
  EXPECT_LT(past[1], 0.0);
}

TEST(Heading, NoneInTheBaseline)
{
  Guidance g(paperRoom(), false);
  EXPECT_FALSE(g.goal.heading(g.setup.initialState().get()).has_value());
}

TEST(KnowledgeControlSampler, FollowsTheHeadingAsOftenAsItsBiasSays)
{
  Guidance g(paperRoom());
  const auto& space = g.setup.spaceInformation()->getControlSpace();
  const double speed = g.setup.knowledge().task.max_speed;
  const auto start = g.setup.initialState();
  const auto heading = *g.goal.heading(start.get());
  ompl::control::Control* control = space->allocControl();
  const double spread = PlannerParameters().heading_spread;
  const auto fraction_following = [&](double bias, bool with_state) {
    KnowledgeControlSampler sampler(space.get(), g.goal, speed, bias, spread);
    int following = 0;
    for (int i = 0; i < 1000; ++i)
    {
      if (with_state)
        sampler.sampleNext(control, control, start.get());
      else
        sampler.sample(control);
      const double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
      const double norm = std::hypot(u[0], u[1]);
      if (angleBetween(u[0], u[1], heading[0], heading[1]) <= spread + 1e-9 &&
          norm >= KnowledgeControlSampler::kMinSpeedFraction * speed - 1e-9 && norm <= speed + 1e-9)
        ++following;
    }
    return following / 1000.0;
  };
  EXPECT_DOUBLE_EQ(fraction_following(1.0, true), 1.0);
  // uniform controls in the square of side 2 * speed fall in the guided wedge with probability ~0.08
  EXPECT_LT(fraction_following(0.0, true), 0.2);
  const double half = fraction_following(0.5, true);
  EXPECT_GT(half, 0.45);
  EXPECT_LT(half, 0.65);
  // no state: uniform, whatever the bias
  EXPECT_LT(fraction_following(1.0, false), 0.2);
  space->freeControl(control);
}

