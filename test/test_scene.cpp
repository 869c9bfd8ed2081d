// gtest (ROS-free): scene files load, and each malformed file is rejected naming file, element and problem.
#include "ontological_planner/scene.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

using namespace ontological_planner::core;

namespace
{
const std::string kSource = SOURCE_DIR;

std::string errorOf(const std::string& scene_file)
{
  try
  {
    loadScene(kSource + "/test/scenes/bad/" + scene_file);
  }
  catch (const SceneError& e)
  {
    return e.what();
  }
  return "";
}

void expectContains(const std::string& text, const std::string& part)
{
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}
}  // namespace

TEST(Scene, PaperRoomLoads)
{
  const Scene scene = loadScene(kSource + "/scenes/paper_room/scene.yaml");
  EXPECT_EQ(scene.name, "paper_room");
  ASSERT_EQ(scene.bodies.size(), 6u);
  const auto& car = scene.body("car");
  EXPECT_EQ(car.shape.type, Shape::Type::Box);
  EXPECT_DOUBLE_EQ(car.shape.size_x, 1.0);
  EXPECT_DOUBLE_EQ(car.mass, 2.0);
  EXPECT_FALSE(car.anchored);
  EXPECT_TRUE(scene.body("wall_east").anchored);
  EXPECT_EQ(scene.body("robot").shape.type, Shape::Type::Sphere);
  const auto facts = scene.initialWorldFacts();
  EXPECT_DOUBLE_EQ(facts.bodies[1].half_y, 0.25);
  EXPECT_DOUBLE_EQ(facts.goal_x, 1.2);
}

TEST(Scene, MissingUrdf) { expectContains(errorOf("missing_urdf.yaml"), "no_such_car.urdf"); }
TEST(Scene, UnknownGeometry) { expectContains(errorOf("unknown_geometry.yaml"), "unsupported geometry"); }
TEST(Scene, MissingMass)
{
  for (const char* part : {"car_no_mass.urdf", "mass missing"})
    expectContains(errorOf("missing_mass.yaml"), part);
}
TEST(Scene, PoseOutsideBounds) { expectContains(errorOf("outside_bounds.yaml"), "body 'car': pose outside the world bounds"); }
TEST(Scene, NanPoseRefused) { expectContains(errorOf("nan_pose.yaml"), "body 'car'.pose: must be [x, y, yaw] of finite numbers"); }
TEST(Scene, GoalOutsideBounds) { expectContains(errorOf("goal_outside_bounds.yaml"), "goal: outside the world bounds"); }
TEST(Scene, GoalInsideAnAnchoredBody)
{
  for (const char* part : {"goal_in_anchored_body.yaml", "goal: inside the anchored body 'wall_east'"})
    expectContains(errorOf("goal_in_anchored_body.yaml"), part);
}
TEST(Scene, UnreadableGeometryNamed)
{
  for (const char* part : {"car_cone.urdf", "<collision> geometry could not be read"})
    expectContains(errorOf("unrecognised_geometry.yaml"), part);
}
TEST(Scene, PhysicsDefaultsHoldUnlessGiven)
{
  const Scene scene = loadScene(kSource + "/scenes/paper_room/scene.yaml");
  EXPECT_DOUBLE_EQ(scene.physics.contact_friction, PhysicsSettings().contact_friction);
  EXPECT_EQ(scene.physics.solver_iterations, PhysicsSettings().solver_iterations);
  expectContains(errorOf("bad_solver_iterations.yaml"), "physics: friction >= 0");
}
TEST(Scene, AGoalForAnObjectLoads)
{
  const Scene scene = loadScene(kSource + "/scenes/carry_to_target/scene.yaml");
  EXPECT_EQ(scene.goal_object, "crate_1");
  EXPECT_DOUBLE_EQ(scene.goal_object_radius, 0.35);
  EXPECT_DOUBLE_EQ(scene.goal_x, 1.8);
  EXPECT_TRUE(scene.initialWorldFacts().has_bounds);
  EXPECT_TRUE(loadScene(kSource + "/scenes/paper_room/scene.yaml").goal_object.empty());
}
TEST(Scene, AGoalForAnUnknownObject)
{
  for (const char* part : {"goal_object_unknown.yaml", "goal.object: 'crate_9' is not a body of the scene"})
    expectContains(errorOf("goal_object_unknown.yaml"), part);
}
TEST(Scene, AGoalForAnAnchoredObject) { expectContains(errorOf("goal_object_anchored.yaml"), "goal.object: 'wall_east' is anchored"); }
TEST(Scene, AnObjectsTargetOutsideTheBounds) { expectContains(errorOf("goal_object_outside_bounds.yaml"), "goal.position: outside the world bounds"); }
TEST(Scene, AnObjectsGoalWithoutRadius) { expectContains(errorOf("goal_object_no_radius.yaml"), "radius"); }
TEST(Scene, AbsolutePathsAreTakenAsTheyAre)
{
  const std::string dir = ::testing::TempDir() + "/absolute_scene";
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  std::ofstream(dir + "/scene.yaml") << "name: absolute\nontology: " << kSource << "/scenes/paper_room/paper_room.owl\n"
                                     << "bounds: {x: [-3.5, 3.5], y: [-2.5, 2.5]}\ngoal: [1.2, 0.6]\nbodies:\n"
                                     << "  - {name: robot, urdf: " << kSource << "/scenes/models/robot.urdf, pose: [0, 0, 0]}\n";
  const Scene scene = loadScene(dir + "/scene.yaml");
  EXPECT_EQ(scene.owl_file, kSource + "/scenes/paper_room/paper_room.owl");
  EXPECT_EQ(scene.bodies.at(0).urdf_file, kSource + "/scenes/models/robot.urdf");
  EXPECT_DOUBLE_EQ(scene.bodies.at(0).shape.radius, 0.2);
}
TEST(Scene, YamlSyntaxError) { expectContains(errorOf("syntax_error.yaml"), "YAML syntax error"); }
TEST(Scene, MissingOwl) { expectContains(errorOf("missing_owl.yaml"), "nowhere.owl"); }
TEST(Scene, DuplicateBody) { expectContains(errorOf("duplicate_body.yaml"), "body 'wall_north': appears twice"); }
TEST(Scene, MissingFile) { expectContains(errorOf("no_such_scene.yaml"), "file not found"); }
