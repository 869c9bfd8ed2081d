// gtest of the in-process reasoner (ROS-free): the C++ face of the Prolog predicates.
#include "ontological_planner/prolog_engine.h"
#include "ontological_planner/prolog_reasoner.h"
#include "ontological_planner/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>
#include <memory>

using namespace ontological_planner::core;

namespace
{
const std::string kSource = SOURCE_DIR;

/** paper_room's initial world as the planner reads it (scene.yaml + URDFs), with the car at car_x. */
WorldFacts paperRoomWorld(double car_x = 1.2)
{
  static const Scene scene = loadScene(kSource + "/scenes/paper_room/scene.yaml");
  WorldFacts world = scene.initialWorldFacts();
  for (auto& b : world.bodies)
    if (b.name == "car")
      b.x = car_x;
  return world;
}

/** The pose world_state holds for body, as Prolog writes it. */
std::string heldPose(const std::string& body)
{
  const auto rows = PrologEngine::instance().solutions(
      "world_state", "world_body",
      {PrologArg::atom(body), PrologArg::var(), PrologArg::var(), PrologArg::var(), PrologArg::var()});
  return rows.size() == 1 ? std::get<std::string>(rows[0][1]) : "no single body '" + body + "'";
}

/** Every body of world as world_state would hold it after replace_world/1 (floats as Prolog writes them). */
std::vector<std::string> posesOf(const WorldFacts& world)
{
  std::vector<std::string> poses;
  for (const auto& b : world.bodies)
    poses.push_back(heldPose(b.name));
  return poses;
}

class PrologReasonerTest : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    reasoner_ = std::make_unique<PrologReasoner>(kSource + "/reasoner",
                                                 std::vector<std::string>{kSource + "/owl/manipulation.owl"});
  }
  void SetUp() override
  {
    reasoner_->loadScene(kSource + "/scenes/paper_room/paper_room.owl");
    reasoner_->updateWorld(paperRoomWorld());
  }
  static std::unique_ptr<PrologReasoner> reasoner_;
};
std::unique_ptr<PrologReasoner> PrologReasonerTest::reasoner_;
}  // namespace

TEST_F(PrologReasonerTest, ClassifiesTheCarAsConstrainedAndWallsAsFixed)
{
  const auto classes = reasoner_->objectClassification();
  ASSERT_EQ(classes.size(), 5u);
  for (const auto& c : classes)
  {
    if (c.object == "car")
    {
      EXPECT_EQ(c.object_type, "manipulatable");
      EXPECT_EQ(c.manip_type, "constrained");
    }
    else
      EXPECT_EQ(c.object_type, "fixed") << c.object;
  }
}

TEST_F(PrologReasonerTest, FrontAndRearArePushable)
{
  std::vector<std::string> elements;
  for (const auto& a : reasoner_->actionTypes())
  {
    EXPECT_EQ(a.action, "push");
    elements.push_back(a.element);
  }
  std::sort(elements.begin(), elements.end());
  EXPECT_EQ(elements, (std::vector<std::string>{"car_front", "car_rear"}));
}

TEST_F(PrologReasonerTest, RegionsAreInTheCarFrame)
{
  const auto regions = reasoner_->manipulationRegions();
  ASSERT_EQ(regions.size(), 2u);
  for (const auto& r : regions)
  {
    EXPECT_NEAR(std::abs(r.local.cx), 0.75, 1e-12);
    EXPECT_NEAR(r.local.hx, 0.25, 1e-12);
    EXPECT_NEAR(r.local.hy, 0.25, 1e-12);
  }
}

TEST_F(PrologReasonerTest, GoalOccupancyFollowsTheWorld)
{
  EXPECT_EQ(reasoner_->goalOccupants(), std::vector<std::string>{"car"});
  reasoner_->updateWorld(paperRoomWorld(0.2));
  EXPECT_TRUE(reasoner_->goalOccupants().empty());
  EXPECT_EQ(reasoner_->determineGoalRegion(""), std::vector<std::string>{"null"});
}

TEST_F(PrologReasonerTest, RegionAgainstWallIsInvalid)
{
  // car pushed to the east wall: its front region overlaps the wall
  reasoner_->updateWorld(paperRoomWorld(2.4));
  for (const auto& v : reasoner_->validRegions())
    EXPECT_EQ(v.valid, v.element != "car_front") << v.element;
}

TEST_F(PrologReasonerTest, TaskKnowledgeComesFromTheScene)
{
  const auto task = reasoner_->taskKnowledge();
  EXPECT_EQ(task.robot, "robot");
  EXPECT_DOUBLE_EQ(task.goal_radius, 0.35);
  EXPECT_DOUBLE_EQ(task.max_push_force, 30.0);
}

TEST_F(PrologReasonerTest, BadWorldIsRejectedNamingTheBodyAndKeepsTheOldOne)
{
  auto world = paperRoomWorld(0.2);
  world.bodies.push_back({"spaceship", 0, 0, 0, 1, 1, 1, 1, false});
  try
  {
    reasoner_->updateWorld(world);
    FAIL() << "update accepted";
  }
  catch (const ReasonerError& e)
  {
    EXPECT_NE(std::string(e.what()).find("spaceship"), std::string::npos) << e.what();
  }
  EXPECT_EQ(reasoner_->goalOccupants(), std::vector<std::string>{"car"});
}

TEST_F(PrologReasonerTest, UnknownObjectIsAnError)
{
  EXPECT_THROW(reasoner_->objectClassification("ufo", "", ""), ReasonerError);
}

TEST_F(PrologReasonerTest, BrokenOwlNamesTheFile)
{
  try
  {
    reasoner_->loadScene(kSource + "/owl/test/malformed/broken.owl");
    FAIL() << "broken OWL accepted";
  }
  catch (const ReasonerError& e)
  {
    EXPECT_NE(std::string(e.what()).find("broken.owl"), std::string::npos) << e.what();
  }
  EXPECT_EQ(reasoner_->sceneName(), "paper_room");
}

TEST(PrologReasonerSetup, MissingModuleDirectoryIsNamed)
{
  try
  {
    PrologReasoner reasoner("/no/such/dir", {});
    FAIL() << "constructed without modules";
  }
  catch (const ReasonerError& e)
  {
    EXPECT_NE(std::string(e.what()).find("/no/such/dir"), std::string::npos) << e.what();
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

TEST_F(PrologReasonerTest, AClearingPlanThreeBodiesDeep)
{
  // chain_2: a crate in the cart's front region, the cart across the car's front region, pillars beyond
  PrologReasoner& r = *reasoner_;
  const Scene chain = loadScene(kSource + "/scenes/chain_2/scene.yaml");
  r.loadScene(chain.owl_file);
  r.updateWorld(chain.initialWorldFacts());
  const auto steps = r.clearingPlan();
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].object, "crate_1");
  EXPECT_EQ(steps[0].purpose, "to clear cart_1_front of 'cart_1'");
  EXPECT_EQ(steps[1].object, "cart_1");
  EXPECT_EQ(steps[1].element, "cart_1_front");
  EXPECT_NEAR(steps[1].distance, 0.8, 1e-9);
  EXPECT_EQ(steps[2].object, "car");
  EXPECT_TRUE(steps[2].target_is_goal);
  EXPECT_FALSE(steps[0].target_is_goal);
  EXPECT_TRUE(r.goalInfeasibility().empty());
}

TEST_F(PrologReasonerTest, AClearingPlanFourBodiesDeep)
{
  // chain_3: chain_2 and a second crate where the robot must stand to push the first one away
  const Scene chain = loadScene(kSource + "/scenes/chain_3/scene.yaml");
  reasoner_->loadScene(chain.owl_file);
  reasoner_->updateWorld(chain.initialWorldFacts());
  std::vector<std::string> bodies;
  for (const auto& step : reasoner_->clearingPlan())
    bodies.push_back(step.object);
  EXPECT_EQ(bodies, (std::vector<std::string>{"crate_2", "crate_1", "cart_1", "car"}));
}

TEST_F(PrologReasonerTest, ReloadingTheSameSceneKeepsItsWorldAnotherClearsIt)
{
  reasoner_->loadScene(kSource + "/scenes/paper_room/paper_room.owl");  // as every plan does, before its world
  EXPECT_EQ(reasoner_->goalOccupants(), std::vector<std::string>{"car"});
  reasoner_->loadScene(kSource + "/scenes/corridor/corridor.owl");
  EXPECT_THROW(reasoner_->goalOccupants(), ReasonerError);
}

TEST_F(PrologReasonerTest, AWorldThatMovesBodiesSendsTheirPosesAndHoldsWhatAFullWorldWould)
{
  // the same world sent as moves (reasoner_) and whole (another reasoner object, after the world was cleared)
  const std::string car_at_start = heldPose("car");
  WorldFacts moved = paperRoomWorld(0.9);
  moved.bodies[0].y += 0.25;
  reasoner_->updateWorld(moved);
  const auto incremental = posesOf(moved);
  const auto occupants = reasoner_->goalOccupants();
  PrologReasoner fresh(kSource + "/reasoner", {kSource + "/owl/manipulation.owl"});
  fresh.loadScene(kSource + "/scenes/paper_room/paper_room.owl");
  reasoner_->loadScene(kSource + "/scenes/corridor/corridor.owl");  // clears the world: nothing left to patch
  fresh.loadScene(kSource + "/scenes/paper_room/paper_room.owl");
  fresh.updateWorld(moved);
  EXPECT_EQ(posesOf(moved), incremental);
  EXPECT_EQ(fresh.goalOccupants(), occupants);
  EXPECT_NE(heldPose("car"), car_at_start) << "the car moved from its start";
}

TEST_F(PrologReasonerTest, AWorldChangedByAnotherClientIsSentWholeNotPatched)
{
  PrologReasoner other(kSource + "/reasoner", {kSource + "/owl/manipulation.owl"});
  other.updateWorld(paperRoomWorld(0.3));  // the car off the goal, behind reasoner_'s back
  EXPECT_TRUE(reasoner_->goalOccupants().empty());
  // reasoner_ last sent the car at 1.2: a patch of what it thinks changed would leave the car at 0.3
  WorldFacts world = paperRoomWorld(1.2);
  world.bodies[0].x -= 0.1;
  reasoner_->updateWorld(world);
  EXPECT_EQ(reasoner_->goalOccupants(), std::vector<std::string>{"car"});
  const auto rows = PrologEngine::instance().solutions(
      "world_state", "world_body", {PrologArg::atom("car"), PrologArg::var(), PrologArg::var(), PrologArg::var(),
                                    PrologArg::var()});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(std::get<std::string>(rows[0][1]).rfind("pose(1.2,", 0), 0u) << std::get<std::string>(rows[0][1]);
}

TEST_F(PrologReasonerTest, ABadPoseInAMoveIsNamedAndLosesNothing)
{
  const std::string car_before = heldPose("car");
  WorldFacts world = paperRoomWorld(std::nan(""));
  try
  {
    reasoner_->updateWorld(world);
    FAIL() << "a NaN pose was accepted";
  }
  catch (const ReasonerError& e)
  {
    EXPECT_NE(std::string(e.what()).find("pose(car)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(heldPose("car"), car_before);
  reasoner_->updateWorld(paperRoomWorld(0.3));  // and the next world goes through
  EXPECT_TRUE(reasoner_->goalOccupants().empty());
}
