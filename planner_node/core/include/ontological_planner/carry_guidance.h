#ifndef ONTOLOGICAL_PLANNER_CARRY_GUIDANCE_H
#define ONTOLOGICAL_PLANNER_CARRY_GUIDANCE_H

#include "ontological_planner/physics_world.h"
#include "ontological_planner/push_guidance.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief Where knowledge leads a robot with a gripper (pick and place), over poses, the held body and kappa:
 * no OMPL, no state. KnowledgeGoal and KnowledgeControlSampler consult it before PushGuidance.
 *
 * The body to carry is kappa's (KnowledgeInstantiator): the held one; else the goal's object while it is not
 * in its target; else a pickable goal occupant, unless pushes clear it and cost less (PushGuidance's goal
 * distance against the carry's): kappa's clearing plan pushes it (several bodies to clear), or it is
 * constraint-oriented with a push of rule 7 that clears the goal unobstructed. The robot is led to the nearest valid grasp
 * region of that body and grasps there; holding it, the robot carries it to a place region (the target when
 * the goal asks for that body, else the nearest free floor cell it can be carried to in a straight line past
 * the anchored bodies) and releases it there; then the goal.
 */
class CarryGuidance
{
public:
  CarryGuidance(const Scene& scene, const AbstractKnowledge& knowledge, const PushGuidance& push);

  /** \brief A carry the guidance leads to at some poses. */
  struct Carry
  {
    size_t body{0};
    bool held{false};                 ///< false: grasp it first (from grasp_region), true: put it down at place
    std::optional<size_t> grasp_region;  ///< in AbstractKnowledge::grasp_regions, while not held
    PlanarBox place;                  ///< where it goes
    bool to_target{false};            ///< place is the task's target
    double cost{0.0};                 ///< the goal distance with knowledge (see goalDistance)
  };

  /** \brief The carry at poses, the robot holding held; none when nothing is to be carried or it cannot be. */
  std::optional<Carry> carry(const std::vector<Pose2D>& poses, std::optional<size_t> held,
                             const InstantiatedKnowledge& kappa) const;
  /**
   * \brief The unit direction of the carry: to the grasp region (round the body), at the body's face once inside;
   * holding it, from the body's centre to the place region's.
   */
  std::array<double, 2> heading(const std::vector<Pose2D>& poses, const Carry& carry) const;
  /** \brief Grasp once the robot is in the grasp region, release once the body's centre is in the place region. */
  GripperCommand gripperCommand(const std::vector<Pose2D>& poses, const Carry& carry) const;
  /** \brief In words: "pick 'crate' from crate_south", "place 'crate' on the floor at (0.90, 1.40)". */
  std::string manipulationStep(const Carry& carry) const;
  /** \brief Whether the goal's object rests in its target at poses (its centre within the goal radius, not held). */
  bool objectInTarget(const std::vector<Pose2D>& poses, std::optional<size_t> held) const;

  /** \brief m added to the goal distance for each of grasp and release still to come: each one brings the goal nearer. */
  static constexpr double kPhaseCost = 0.5;

private:
  /** Whether pushes clear body off the goal: kappa's clearing plan pushes it, or rule 7 does, unobstructed. */
  bool pushed(size_t body, const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const;
  /** The nearest of places whose centre body can be carried to straight, past the anchored bodies; false if none. */
  bool nearestInSight(const Pose2D& body, const std::vector<PlanarBox>& places, PlanarBox& place) const;

  const Scene& scene_;
  const AbstractKnowledge& knowledge_;
  const PushGuidance& push_;
  std::vector<PlanarBox> footprints_;
  std::vector<PlanarBox> anchored_;  ///< world boxes of the anchored bodies, grown by the largest half width of a pickable body
};

}  // namespace ontological_planner::core

#endif
