#include "ontological_planner/knowledge_control_sampler.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <cmath>
#include <optional>

namespace ontological_planner::core
{
KnowledgeControlSampler::KnowledgeControlSampler(const ompl::control::ControlSpace* space, const KnowledgeGoal& goal,
                                                 double max_speed, double heading_bias, double heading_spread)
  : ompl::control::ControlSampler(space)
  , uniform_(space->allocDefaultControlSampler())
  , goal_(goal)
  , max_speed_(max_speed)
  , heading_bias_(heading_bias)
  , heading_spread_(heading_spread)
  , gripper_(space->getDimension() > 2)
{
}

void KnowledgeControlSampler::sampleVelocity(ompl::control::Control* control)
{
  uniform_->sample(control);
  if (gripper_)
    control->as<ompl::control::RealVectorControlSpace::ControlType>()->values[2] = gripperValueOf(GripperCommand::Keep);
}

void KnowledgeControlSampler::sample(ompl::control::Control* control) { sampleVelocity(control); }

void KnowledgeControlSampler::sample(ompl::control::Control* control, const ompl::base::State* state)
{
  DrawnNumbers numbers;
  sample(control, state, numbers);
}

void KnowledgeControlSampler::sample(ompl::control::Control* control, const ompl::base::State* state,
                                     DrawnNumbers& numbers)
{
  const auto heading = numbers.uniform01(rng_) < heading_bias_ ? goal_.heading(state) : std::nullopt;
  if (!heading)
  {
    if (!numbers.replaying())  // a uniform velocity: the same from any state
      sampleVelocity(control);
    return;
  }
  const double turn = numbers.uniformReal(rng_, -heading_spread_, heading_spread_);
  const double speed = max_speed_ * numbers.uniformReal(rng_, kMinSpeedFraction, 1.0);
  const double c = std::cos(turn), s = std::sin(turn);
  double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
  u[0] = speed * (c * (*heading)[0] - s * (*heading)[1]);
  u[1] = speed * (s * (*heading)[0] + c * (*heading)[1]);
  if (gripper_)
    u[2] = gripperValueOf(goal_.gripperCommand(state));
}

void KnowledgeControlSampler::sampleNext(ompl::control::Control* control, const ompl::control::Control*)
{
  sample(control);
}

void KnowledgeControlSampler::sampleNext(ompl::control::Control* control, const ompl::control::Control*,
                                         const ompl::base::State* state)
{
  sample(control, state);
}

}  // namespace ontological_planner::core
