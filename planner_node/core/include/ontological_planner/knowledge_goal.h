#ifndef ONTOLOGICAL_PLANNER_KNOWLEDGE_GOAL_H
#define ONTOLOGICAL_PLANNER_KNOWLEDGE_GOAL_H

#include "ontological_planner/carry_guidance.h"
#include "ontological_planner/drawn_numbers.h"
#include "ontological_planner/plan_progress.h"
#include "ontological_planner/planning_setup.h"
#include "ontological_planner/push_guidance.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include <array>
#include <optional>

namespace ontological_planner::core
{
/**
 * \brief The goal region Q_goal for OMPL: the robot within the goal radius of the goal and no body on the goal
 * region. With knowledge the planner is guided (PushGuidance, section II-C, rule 7) through three channels:
 *
 *  - distanceGoal (KPIECE1, PDST, EST, SST): PushGuidance::goalDistance of the state's poses and kappa;
 *  - sampleGoal (RRT, and the goal bias of SST and EST): the best state tested so far (see isSatisfied) with
 *    the robot placed in its push region, or inside the goal circle once the goal is free;
 *  - heading (KnowledgeControlSampler, for all five planners): PushGuidance::heading.
 *
 * With a gripper, CarryGuidance comes first in all three channels (and gives the gripper command); when
 * the goal asks for an object, the goal is that object resting (not held, at most kRestingSpeed) with its
 * centre in the goal circle.
 *
 * Without knowledge (the baseline): distance of the robot (or the goal's object) to the goal and samples in
 * the goal circle with the bodies at their initial poses. Not thread-safe: one per planner, as OMPL uses it.
 *
 * A goal sample takes two numbers whatever the state, and can be drawn again with them from the best state as it
 * stands (RedrawableGoalSampler).
 */
class KnowledgeGoal : public ompl::base::GoalSampleableRegion, public RedrawableGoalSampler
{
public:
  /** progress, when given, learns of every state tested and of each better one (with its manipulation step). */
  KnowledgeGoal(const ompl::base::SpaceInformationPtr& si, PlanningSetup& setup, unsigned int seed,
                PlanProgress* progress = nullptr);
  ~KnowledgeGoal() override;

  /**
   * \brief Whether state is in the goal; distance gets distanceGoal. OMPL's planners test every state they add
   * to their tree here, so this is also where the best of them is remembered for sampleGoal (rememberIfBest).
   */
  bool isSatisfied(const ompl::base::State* state, double* distance) const override;
  bool isSatisfied(const ompl::base::State* state) const override { return isSatisfied(state, nullptr); }
  double distanceGoal(const ompl::base::State* state) const override;
  void sampleGoal(ompl::base::State* state) const override;
  void sampleGoal(ompl::base::State* state, DrawnNumbers& numbers) const override;
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

  /** \brief The push region in this state (PushGuidance::choosePush); none in the baseline. */
  std::optional<size_t> pushRegion(const ompl::base::State* state) const;
  /** \brief The unit direction knowledge leads the robot in this state (PushGuidance::heading); none in the baseline. */
  std::optional<std::array<double, 2>> heading(const ompl::base::State* state) const;
  /** \brief In words, the manipulation step knowledge leads to in this state (CarryGuidance, else PushGuidance). */
  std::string manipulationStep(const ompl::base::State* state) const;
  /** \brief The gripper command knowledge gives in this state (Keep in the baseline and where no carry applies). */
  GripperCommand gripperCommand(const ompl::base::State* state) const;
  /** \brief The guidance over poses and kappa that the OMPL channels above adapt. */
  const PushGuidance& guidance() const { return guidance_; }
  const CarryGuidance& carryGuidance() const { return carry_; }

  static constexpr double kRestingSpeed = 1e-3;  ///< m/s: the goal's object at or below rests

private:
  /** distanceGoal of state, whose poses are given. */
  double distanceAt(const ompl::base::State* state, const std::vector<Pose2D>& poses) const;
  /** Reads the poses of state into poses_. */
  const std::vector<Pose2D>& posesOf(const ompl::base::State* state) const;
  /** The carry knowledge leads to in state (none in the baseline, without a gripper, or where none applies). */
  std::optional<CarryGuidance::Carry> carryIn(const ompl::base::State* state, const std::vector<Pose2D>& poses,
                                              const InstantiatedKnowledge* kappa) const;
  /** Whether state satisfies the goal, whose poses are given. */
  bool reached(const ompl::base::State* state, const std::vector<Pose2D>& poses) const;
  /** Keeps state as the best one when its goal distance is the lowest so far and it is valid. */
  void rememberIfBest(const ompl::base::State* state, double distance) const;

  PlanningSetup& setup_;
  PushGuidance guidance_;
  CarryGuidance carry_;
  unsigned int robot_x_;
  mutable std::vector<Pose2D> poses_;
  mutable ompl::RNG rng_;
  mutable ompl::base::State* best_;
  mutable double best_distance_;
  PlanProgress* progress_;
};

}  // namespace ontological_planner::core

#endif
