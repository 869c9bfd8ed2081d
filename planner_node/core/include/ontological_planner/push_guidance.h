#ifndef ONTOLOGICAL_PLANNER_PUSH_GUIDANCE_H
#define ONTOLOGICAL_PLANNER_PUSH_GUIDANCE_H

#include "ontological_planner/knowledge_rules.h"
#include "ontological_planner/scene.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief Where knowledge leads the robot (section II-C, rule 7), over the poses of the bodies and their
 * instantiated knowledge kappa: no OMPL, no state. KnowledgeGoal (goal distance, goal samples) and
 * KnowledgeControlSampler (controls) are its adapters to OMPL.
 *
 * While a constraint-oriented body occupies the goal region, the robot is led to a push region: of the
 * occupier's valid regions, one whose push clears the goal without sweeping the body into a fixed one
 * (see pushObstructed), and of those the one with the lowest distance plus remaining push. Once the goal
 * is free, the robot is led to the goal.
 *
 * When kappa holds a clearing plan (the reasoner's clearing_plan/2: a blocker to move first, several
 * occupiers), the push region is that of the first step not yet achieved at the poses (its body has left
 * what it must clear), and its cost the robot's way to the region, the push still needed and what the
 * later steps were planned to cost; once every step is achieved, rule 7 guides again.
 */
class PushGuidance
{
public:
  PushGuidance(const Scene& scene, const AbstractKnowledge& knowledge);

  /** \brief A push region and what it costs from the poses: distance plus remaining push (+ penalty). */
  struct PushChoice
  {
    size_t region;
    double cost;  ///< pushCost, plus the obstruction penalty when the push is obstructed
  };

  /** \brief True when no body overlaps the goal region at poses. */
  bool goalRegionFree(const std::vector<Pose2D>& poses) const;
  /** \brief How deep body reaches into the goal region at poses (<= 0 when it does not). */
  double goalPenetration(const std::vector<Pose2D>& poses, size_t body) const;
  /** \brief Distance of the robot to the goal circle (0 inside). */
  double robotDistanceToGoal(const std::vector<Pose2D>& poses) const;
  /**
   * \brief Pushing progress: how far the owner of region must still be pushed from that region (along
   * the inverse of its face normal) until it clears the goal region; 0 once it does.
   */
  double remainingPush(const std::vector<Pose2D>& poses, size_t region) const;
  /**
   * \brief True when pushing the owner of region from it far enough to clear the goal (remainingPush plus
   * kPushClearance) would sweep its footprint into a fixed body (a wall, or a constrained body without
   * a valid region) at poses.
   */
  bool pushObstructed(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa, size_t region) const;
  /**
   * \brief The push region at poses: among the bias regions of kappa (rule 7), the one with the lowest cost;
   * none when no constrained body occupies the goal or it has no valid region.
   */
  std::optional<PushChoice> choosePush(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const;
  /**
   * \brief The first step of kappa's clearing plan not achieved at poses; none without a plan, once all are,
   * or while a single occupier has an unobstructed push of rule 7 (the plan has nothing to add then).
   */
  const PlannedPush* plannedStep(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const;
  /** \brief True when the body of step has left what it must clear (the goal region, or its target box). */
  bool stepAchieved(const std::vector<Pose2D>& poses, const PlannedPush& step) const;
  /**
   * \brief The goal distance with knowledge: the cost of the clearing plan's step at hand, if any; else, while
   * a constrained body occupies the goal, the cost of the push region (or, without one, how deep the occupier reaches into the goal plus the robot's distance to it);
   * otherwise the robot's distance to the goal.
   */
  double goalDistance(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const;
  /**
   * \brief The unit direction the robot is led in at poses: towards the centre of the push region (round the
   * nearer corner of the occupier's footprint when the region lies behind it, see detourAround), along the
   * push (the inverse of the region's face normal) once inside it; towards the goal when there is none.
   */
  std::array<double, 2> heading(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const;
  /**
   * \brief In words, the manipulation step the guidance leads to at poses: "push 'car' from car_rear (0.42 m
   * to clear the goal)", "free the goal: 'car' has no valid manipulation region", "reach the goal". Without
   * kappa (the baseline) always "reach the goal".
   */
  std::string manipulationStep(const std::vector<Pose2D>& poses, const InstantiatedKnowledge* kappa) const;

  /**
   * \brief Where the robot should head for (target_x, target_y): the target itself when the straight way misses
   * the footprint of body, else the corner of that footprint inflated by the robot's half-diagonal that the
   * robot sees past the footprint and that makes the way round the shortest (the target when it sees none).
   */
  std::array<double, 2> detourAround(const Pose2D& body, const PlanarBox& footprint, const Pose2D& robot,
                                     double target_x, double target_y) const;
  /** \brief True while a constrained body occupies the goal and rule 7 has a push for it that is not obstructed. */
  bool pushClearsGoal(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const;

  /** \brief Margin (m) beyond the push that clears the goal that the pushed body needs free. */
  static constexpr double kPushClearance = 0.05;

private:
  /** Rule 7 alone: the cheapest of kappa's bias regions (obstructed pushes penalised). */
  std::optional<PushChoice> ruleSevenPush(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const;
  /** plannedStep, given rule 7's choice at the same poses. */
  const PlannedPush* stepToFollow(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa,
                                  const std::optional<PushChoice>& direct) const;
  /** Distance of the robot to region (0 inside) plus the push still needed from there, at poses. */
  double pushCost(const std::vector<Pose2D>& poses, size_t region) const;
  /** Distance of the robot to the step's region (0 inside) plus the push still needed for the step. */
  double stepCost(const std::vector<Pose2D>& poses, const PlannedPush& step) const;
  /** Distance of the robot to the world box of region at poses (0 inside). */
  double robotToRegion(const std::vector<Pose2D>& poses, size_t region) const;
  const Scene& scene_;
  const AbstractKnowledge& knowledge_;
  std::vector<PlanarBox> footprints_;  ///< of each body, in its own frame
  double robot_clearance_;             ///< m, the robot's half-diagonal: how far a detour keeps its centre from a footprint
  double obstruction_penalty_;         ///< twice the scene's diagonal: worse than any unobstructed push
};

}  // namespace ontological_planner::core

#endif
