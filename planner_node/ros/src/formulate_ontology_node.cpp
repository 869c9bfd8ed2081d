// ReadTheWorld + FormulateOntology (Algorithm 1, lines 1-2): reads a scene, tells the reasoner the world
// and prints what the four predicates infer about it.
//   rosrun ontological_planner formulate_ontology _scene:=$(rospack find ontological_planner)/scenes/paper_room/scene.yaml
#include "ontological_planner/ros_reasoner_client.h"
#include "ontological_planner/scene.h"

#include <cstdio>

int main(int argc, char** argv)
{
  ros::init(argc, argv, "formulate_ontology");
  ros::NodeHandle private_nh("~");
  std::string scene_file;
  std::string reasoner;
  double wait = 20.0;
  private_nh.param<std::string>("scene", scene_file, "");
  private_nh.param<std::string>("reasoner", reasoner, "reasoner");  // relative: the reasoner of this namespace
  private_nh.param("wait_timeout", wait, wait);
  try
  {
    const auto scene = ontological_planner::core::loadScene(scene_file);
    ontological_planner::RosReasonerClient client(private_nh, reasoner, wait);
    client.loadScene(scene.owl_file);
    client.updateWorld(scene.initialWorldFacts());
    std::printf("scene %s (%zu bodies)\n", scene.name.c_str(), scene.bodies.size());
    for (const auto& c : client.objectClassification())
      std::printf("object_classification(%s, %s, %s)\n", c.object.c_str(), c.object_type.c_str(), c.manip_type.c_str());
    for (const auto& a : client.actionTypes())
      std::printf("action_type(%s, %s, %s)\n", a.object.c_str(), a.element.c_str(), a.action.c_str());
    const auto occupants = client.goalOccupants();
    if (occupants.empty())
      std::printf("determine_goal_region(null)\n");
    for (const auto& o : occupants)
      std::printf("determine_goal_region(%s)\n", o.c_str());
    for (const auto& v : client.validRegions())
      std::printf("valid_region(%s, %s, %s)\n", v.object.c_str(), v.element.c_str(), v.valid ? "true" : "false");
    for (const auto& r : client.manipulationRegions())
      std::printf("manipulation_region(%s, %s): centre (%.3f, %.3f) in the object frame, %.3f x %.3f m\n",
                  r.object.c_str(), r.element.c_str(), r.local.cx, r.local.cy, 2 * r.local.hx, 2 * r.local.hy);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "formulate_ontology: %s\n", e.what());
    return 1;
  }
  return 0;
}
