#include "ontological_planner/abstract_knowledge.h"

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

std::vector<size_t> AbstractKnowledge::regionsOf(size_t body) const
{
  std::vector<size_t> result;
  for (size_t r = 0; r < regions.size(); ++r)
    if (regions[r].body == body)
      result.push_back(r);
  return result;
}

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
  return k;
}

}  // namespace ontological_planner::core
