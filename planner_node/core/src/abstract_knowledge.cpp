#include "ontological_planner/abstract_knowledge.h"

#include <cmath>

namespace ontological_planner::core
{
BodyClass bodyClassNamed(const std::string& name)
{
  if (name == "fixed")
    return BodyClass::Fixed;
  if (name == "free")
    return BodyClass::Free;
  if (name == "constrained")
    return BodyClass::Constrained;
  throw ReasonerError("effective_class/3 answered an unknown class '" + name + "'");
}

namespace
{
size_t indexOf(const Scene& scene, const std::string& name, const char* what)
{
  for (size_t i = 0; i < scene.bodies.size(); ++i)
    if (scene.bodies[i].name == name)
      return i;
  throw SceneError(scene.owl_file + ": " + what + " '" + name + "' is not a body of scene '" + scene.name + "'");
}
}  // namespace

namespace
{
std::vector<size_t> indicesOwnedBy(const std::vector<RegionModel>& regions, size_t body)
{
  std::vector<size_t> result;
  for (size_t r = 0; r < regions.size(); ++r)
    if (regions[r].body == body)
      result.push_back(r);
  return result;
}
}  // namespace

std::vector<size_t> AbstractKnowledge::regionsOf(size_t body) const { return indicesOwnedBy(regions, body); }

std::vector<size_t> AbstractKnowledge::graspRegionsOf(size_t body) const { return indicesOwnedBy(grasp_regions, body); }

AbstractKnowledge formulateOntology(Reasoner& reasoner, const Scene& scene)
{
  reasoner.loadScene(scene.owl_file);
  reasoner.updateWorld(scene.initialWorldFacts());
  AbstractKnowledge k;
  k.task = reasoner.taskKnowledge();
  k.robot = indexOf(scene, k.task.robot, "robot");
  k.classes.assign(scene.bodies.size(), BodyClass::Fixed);
  k.classes[k.robot] = BodyClass::Robot;
  for (const auto& c : reasoner.objectClassification())
  {
    const size_t i = indexOf(scene, c.object, "object");
    k.classes[i] = c.object_type == "fixed" ? BodyClass::Fixed
                   : c.manip_type == "constrained" ? BodyClass::Constrained
                                                   : BodyClass::Free;
  }
  for (const auto& r : reasoner.manipulationRegions())
    k.regions.push_back({indexOf(scene, r.object, "object"), r.element, r.local});
  if (k.task.has_gripper)
    for (const auto& r : reasoner.graspRegions())
      k.grasp_regions.push_back({indexOf(scene, r.object, "object"), r.element, r.local});
  // the scene says where the goal is, the OWL what it asks for: they must ask for the same
  const std::string& scene_file = scene.file;
  if (k.task.goal_object != scene.goal_object)
    throw SceneError(scene_file + ": goal.object: the scene asks for '" + scene.goal_object + "', the GoalState of " +
                     scene.owl_file + " for '" + k.task.goal_object + "' (stateOfObject; empty: the robot's goal)");
  if (!scene.goal_object.empty())
  {
    if (std::abs(scene.goal_object_radius - k.task.goal_radius) > 1e-9)
      throw SceneError(scene_file + ": goal.radius " + std::to_string(scene.goal_object_radius) +
                       " differs from the regionRadius " + std::to_string(k.task.goal_radius) + " of the GoalRegion in " +
                       scene.owl_file);
    k.goal_object = indexOf(scene, scene.goal_object, "goal object");
    if (*k.goal_object == k.robot)
      throw SceneError(scene_file + ": goal.object: '" + scene.goal_object +
                       "' is the robot: a goal for the robot is goal: [x, y]");
  }
  return k;
}

}  // namespace ontological_planner::core
