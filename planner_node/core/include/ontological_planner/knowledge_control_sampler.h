#ifndef ONTOLOGICAL_PLANNER_KNOWLEDGE_CONTROL_SAMPLER_H
#define ONTOLOGICAL_PLANNER_KNOWLEDGE_CONTROL_SAMPLER_H

#include "ontological_planner/drawn_numbers.h"
#include "ontological_planner/knowledge_goal.h"

#include <ompl/control/ControlSampler.h>

namespace ontological_planner::core
{
/**
 * \brief The control channel of the knowledge bias (section II-C): from a state, with probability
 * heading_bias the robot's planar velocity follows KnowledgeGoal::heading (to the push region of the
 * body occupying the goal, along the push, then to the goal), turned by up to heading_spread and at
 * kMinSpeedFraction to 1 of the robot's speed; otherwise, and whenever no state is given, it is drawn
 * uniformly from the control bounds as in the baseline. KPIECE1, RRT (BatchRRT), SST (StateGuidedSST) and PDST
 * (BatchPDST) draw from it with the state they start from; EST through its directed control sampler, which passes
 * it (BatchEST with several worlds with the state itself).
 *
 * With a gripper, a guided control carries KnowledgeGoal::gripperCommand (grasp in the grasp region, release
 * in the place region); every other control keeps the gripper as it is: with knowledge no grasp or release is
 * sampled where no carry applies.
 *
 * A draw from a state can be made again from another with the same numbers (RedrawableControlSampler): a guided
 * control keeps its turn and speed along the other state's heading; a uniform one stays as it is.
 */
class KnowledgeControlSampler : public ompl::control::ControlSampler, public RedrawableControlSampler
{
public:
  KnowledgeControlSampler(const ompl::control::ControlSpace* space, const KnowledgeGoal& goal, double max_speed,
                          double heading_bias, double heading_spread);

  void sample(ompl::control::Control* control) override;
  void sample(ompl::control::Control* control, const ompl::base::State* state) override;
  void sample(ompl::control::Control* control, const ompl::base::State* state, DrawnNumbers& numbers) override;
  void sampleNext(ompl::control::Control* control, const ompl::control::Control* previous) override;
  void sampleNext(ompl::control::Control* control, const ompl::control::Control* previous,
                  const ompl::base::State* state) override;

  static constexpr double kMinSpeedFraction = 0.5;  ///< slowest guided speed, as a fraction of the robot's

private:
  /** A uniform velocity; the gripper kept. */
  void sampleVelocity(ompl::control::Control* control);

  ompl::control::ControlSamplerPtr uniform_;
  const KnowledgeGoal& goal_;
  double max_speed_;
  double heading_bias_;    ///< from a state: probability of a control along the guidance's heading
  double heading_spread_;  ///< rad, largest deviation from the heading
  bool gripper_;           ///< the control has a gripper command
};

}  // namespace ontological_planner::core

#endif
