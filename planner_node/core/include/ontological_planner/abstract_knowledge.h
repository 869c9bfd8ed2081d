#ifndef ONTOLOGICAL_PLANNER_ABSTRACT_KNOWLEDGE_H
#define ONTOLOGICAL_PLANNER_ABSTRACT_KNOWLEDGE_H

#include "ontological_planner/reasoner.h"
#include "ontological_planner/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace ontological_planner::core
{
/** \brief How a body may be manipulated, as the reasoner classified it. */
enum class BodyClass
{
  Robot,
  Fixed,
  Free,
  Constrained
};

/**
 * \brief The class of an effective_class/3 answer ("fixed", "free", "constrained").
 * \throws ReasonerError for any other name.
 */
BodyClass bodyClassNamed(const std::string& name);

/** \brief A manipulation region (or grasp region) of a body (object frame), with the index of its owner in Scene::bodies. */
struct RegionModel
{
  size_t body{0};
  std::string element;
  PlanarBox local;
};

/**
 * \brief The abstract knowledge K the planner uses, asked of the reasoner once per scene
 * (FormulateOntology): body classes, manipulation regions, goal radius and robot limits.
 * Indices follow Scene::bodies.
 */
struct AbstractKnowledge
{
  TaskKnowledge task;
  size_t robot{0};
  std::vector<BodyClass> classes;
  std::vector<RegionModel> regions;
  std::vector<RegionModel> grasp_regions;  ///< grasp_region/4: where the robot must be to grasp a part that admits pick
  /// Scene::bodies index of the body the goal asks for in the goal region (TaskKnowledge::goal_object), if any
  std::optional<size_t> goal_object;

  /** \brief Region indices of a body. */
  std::vector<size_t> regionsOf(size_t body) const;
  /** \brief Grasp region indices of a body (none: it cannot be picked). */
  std::vector<size_t> graspRegionsOf(size_t body) const;
  /** \brief Whether the robot has a gripper (the control then has a gripper command and the state a held body). */
  bool canPick() const { return task.has_gripper; }
};

/**
 * \brief FormulateOntology: loads the scene's individuals into the reasoner, sends the initial world and
 * collects K. \throws ReasonerError (reasoner failure) or SceneError (scene and OWL disagree).
 */
AbstractKnowledge formulateOntology(Reasoner& reasoner, const Scene& scene);

}  // namespace ontological_planner::core

#endif
