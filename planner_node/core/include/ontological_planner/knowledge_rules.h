#ifndef ONTOLOGICAL_PLANNER_KNOWLEDGE_RULES_H
#define ONTOLOGICAL_PLANNER_KNOWLEDGE_RULES_H

#include "ontological_planner/abstract_knowledge.h"
#include "ontological_planner/planar_geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief Instantiated knowledge kappa_t of one world state: what the reasoner inferred at those poses.
 */
/** \brief A step of the reasoner's clearing plan (clearing_plan/2), as the guidance follows it. */
struct PlannedPush
{
  size_t region{0};            ///< in AbstractKnowledge::regions: the body pushed and the region it is pushed from
  bool target_is_goal{false};  ///< the push frees the goal; otherwise the body must leave target
  PlanarBox target;            ///< world box the body must leave
  double later_cost{0.0};      ///< m: what the steps after this one were planned to cost
  std::string purpose;         ///< in words
};

struct InstantiatedKnowledge
{
  std::vector<bool> region_valid;      ///< per AbstractKnowledge::regions (rule 4); constrained bodies' only
  std::vector<size_t> goal_occupants;  ///< bodies overlapping the goal region
  std::vector<BodyClass> effective_class;  ///< per body, effective_class/3 (rule 5 applied by the reasoner)
  /// the reasoner's clearing plan when it has more than one step (an occupier that cannot simply be pushed
  /// off the goal, or several occupiers); empty otherwise: then rule 7 alone guides
  std::vector<PlannedPush> clearing_plan;
  /// per AbstractKnowledge::grasp_regions: valid_region/3 of its element (pickable bodies only)
  std::vector<bool> grasp_valid;
  /// the body whose place regions follow: the held one, else the one the task asks to carry
  std::optional<size_t> carried;
  /// place_region/3 of carried (world boxes; the target's first when target_first)
  std::vector<PlanarBox> place_regions;
  bool target_first{false};
};

// The rules of the paper's section II-C, one function each. Rule 6 (a propagation with a forbidden
// contact yields an invalid state) is PhysicsWorld::step's verdict, carried by the state's flag to
// ContactValidityChecker.

/** \brief Rule 4: a manipulation region occupied by another body is not valid (answer of valid_region/3). */
bool regionValid(const InstantiatedKnowledge& kappa, size_t region);

/**
 * \brief Rule 5: a constrained body with no valid manipulation region is treated as fixed. The reasoner
 * infers it (effective_class/3) into kappa; a body kappa has no class for keeps its class in K.
 */
BodyClass effectiveClass(const AbstractKnowledge& k, const InstantiatedKnowledge& kappa, size_t body);

/**
 * \brief Rules 1-3: may the robot, at (robot_x, robot_y), touch body (at body_pose)?
 * Fixed bodies never (1), free bodies always (2), constrained bodies only while the robot is inside one
 * of their valid manipulation regions (3).
 */
bool collisionable(const AbstractKnowledge& k, const InstantiatedKnowledge& kappa, size_t body,
                   const Pose2D& body_pose, double robot_x, double robot_y);

/**
 * \brief The grasp rule: the robot, at (robot_x, robot_y), may grasp body (at body_pose) only from inside a
 * valid grasp region of one of its parts (those that admit pick).
 */
bool graspAllowed(const AbstractKnowledge& k, const InstantiatedKnowledge& kappa, size_t body, const Pose2D& body_pose,
                  double robot_x, double robot_y);

/** \brief The place rule: the held body may be put down only with its centre (x, y) inside one of its place regions. */
bool placeAllowed(const InstantiatedKnowledge& kappa, size_t body, double x, double y);

/** \brief Distance of the robot to the world box of region (of K's regions or grasp regions) at poses (0 inside). */
double robotToRegion(const AbstractKnowledge& k, const std::vector<Pose2D>& poses, const RegionModel& region);

/** \brief The body occupying the goal region that is constraint-oriented, if any. */
std::optional<size_t> constrainedGoalOccupant(const AbstractKnowledge& k, const InstantiatedKnowledge& kappa);

/**
 * \brief Rule 7: while the goal is occupied by a constrained body, the bias goes to its valid manipulation
 * regions (the candidates returned here, in K's order); none (standard goal bias) when the goal is free
 * or the occupier has no valid region.
 */
std::vector<size_t> biasRegions(const AbstractKnowledge& k, const InstantiatedKnowledge& kappa);

}  // namespace ontological_planner::core

#endif
