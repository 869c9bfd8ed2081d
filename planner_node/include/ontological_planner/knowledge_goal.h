#ifndef ONTOLOGICAL_PLANNER_KNOWLEDGE_GOAL_H
#define ONTOLOGICAL_PLANNER_KNOWLEDGE_GOAL_H

#include "ontological_planner/planning_setup.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include <array>
#include <mutex>

namespace ontological_planner::core
{
/**
 * \brief The goal region Q_goal: the robot within the goal radius of the goal and no body on the goal
 * region. With knowledge (section II-C, rule 7) the planner is guided, through both channels planners use:
 *
 *  - distanceGoal (KPIECE1, PDST, EST, SST): while a constraint-oriented body occupies the goal, the distance
 *    of the robot to the push region (see pushRegion) plus how far the body must still be pushed from there
 *    to clear the goal region (pushing progress), plus a penalty when that push is obstructed (a state in
 *    which the body got jammed is a dead end); once the goal is free, the distance of the robot to the goal;
 *  - sampleGoal (RRT): the best state seen so far (the furthest push) with the robot placed in the bias
 *    region, or inside the goal circle once the goal is free.
 *
 * Without knowledge (the baseline): distance of the robot to the goal and samples in the goal circle
 * with the bodies at their initial poses.
 */
class KnowledgeGoal : public ompl::base::GoalSampleableRegion
{
public:
  KnowledgeGoal(const ompl::base::SpaceInformationPtr& si, PlanningSetup& setup, unsigned int seed);
  ~KnowledgeGoal() override;

  bool isSatisfied(const ompl::base::State* state, double* distance) const override;
  bool isSatisfied(const ompl::base::State* state) const override { return isSatisfied(state, nullptr); }
  double distanceGoal(const ompl::base::State* state) const override;
  void sampleGoal(ompl::base::State* state) const override;
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

  /** \brief True when no body overlaps the goal region at poses. */
  bool goalRegionFree(const std::vector<Pose2D>& poses) const;
  /** \brief How deep body reaches into the goal region at poses (<= 0 when it does not). */
  double goalPenetration(const std::vector<Pose2D>& poses, size_t body) const;
  /**
   * \brief Pushing progress: how far the owner of region must still be pushed from that region (along
   * the inverse of its face normal) until it clears the goal region; 0 once it does.
   */
  double remainingPush(const std::vector<Pose2D>& poses, size_t region) const;
  /**
   * \brief The manipulation region the robot should push from, in this state: of the valid regions of the
   * constrained goal occupier (rule 7), those from which pushing clears the goal without running the body
   * into a fixed one are preferred (see pushObstructed), and among them the one with the lowest robot
   * distance plus remaining push; none when the goal is not occupied by a constrained body or it has no
   * valid region.
   */
  std::optional<size_t> pushRegion(const ompl::base::State* state) const;
  /**
   * \brief True when pushing the owner of region from it far enough to clear the goal (remainingPush plus
   * kPushClearance) would sweep its footprint into a fixed body (a wall, or a constrained body without
   * a valid region) at poses.
   */
  bool pushObstructed(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa, size_t region) const;
  /**
   * \brief The unit direction in the plane the guidance leads the robot in this state: while a constrained
   * body occupies the goal, towards the centre of the push region, and once the robot is inside it, along
   * the push (the inverse of the region's face normal); otherwise towards the goal. A push region behind
   * its body is reached round the nearer corner of the body's footprint (see detourAround). None in the
   * baseline.
   */
  std::optional<std::array<double, 2>> heading(const ompl::base::State* state) const;

  /** \brief Margin (m) beyond the push that clears the goal that the pushed body needs free. */
  static constexpr double kPushClearance = 0.05;

private:
  double robotDistanceToGoal(const std::vector<Pose2D>& poses) const;
  /**
   * Where the robot should head for (target_x, target_y): the target itself when the straight way misses the
   * footprint of body, else the corner of that footprint inflated by robot_clearance_ that the robot sees
   * past the footprint and that makes the way round the shortest (the target when it sees none).
   */
  std::array<double, 2> detourAround(const Pose2D& body, const PlanarBox& footprint, const Pose2D& robot,
                                     double target_x, double target_y) const;
  struct PushChoice
  {
    size_t region;
    double cost;  ///< pushCost, plus obstruction_penalty_ when the push is obstructed
  };
  /** The push region for poses_ (already read) and their kappa, with its cost (the goal distance). */
  std::optional<PushChoice> choosePush(const InstantiatedKnowledge& kappa) const;
  /** Distance of the robot to region (0 inside) plus the push still needed from there, at poses. */
  double pushCost(const std::vector<Pose2D>& poses, size_t region) const;

  PlanningSetup& setup_;
  const Scene& scene_;
  const AbstractKnowledge& knowledge_;
  unsigned int robot_x_;
  std::vector<PlanarBox> local_boxes_;
  double robot_clearance_;      ///< m, the robot's half-diagonal: how far a detour keeps its centre from a footprint
  double obstruction_penalty_;  ///< twice the scene's diagonal: worse than any unobstructed push
  mutable std::vector<Pose2D> poses_;
  mutable ompl::RNG rng_;
  mutable std::mutex best_mutex_;
  mutable ompl::base::State* best_;
  mutable double best_distance_;
};

}  // namespace ontological_planner::core

#endif
