#include "ontological_planner/knowledge_propagator.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <cmath>

namespace ontological_planner::core
{
bool KnowledgeContactPolicy::allowed(size_t body, const PhysicsWorld& world) const
{
  const Pose2D robot = world.currentPose(knowledge_.robot);
  return collisionable(knowledge_, kappa_, body, world.currentPose(body), robot.x, robot.y);
}

bool KnowledgeContactPolicy::heldMayTouch(size_t body) const
{
  return effectiveClass(knowledge_, kappa_, body) != BodyClass::Fixed;
}

bool BaselineContactPolicy::allowed(size_t body, const PhysicsWorld&) const
{
  return !scene_.bodies[body].anchored;
}

KnowledgePropagator::KnowledgePropagator(const ompl::control::SpaceInformationPtr& si, PhysicsWorld& physics,
                                         const Scene& scene, const AbstractKnowledge& knowledge,
                                         KnowledgeInstantiator* instantiator)
  : ompl::control::StatePropagator(si)
  , physics_(physics)
  , scene_(scene)
  , knowledge_(knowledge)
  , instantiator_(instantiator)
  , flag_(static_cast<unsigned int>(physics.stateDimension()))
{
}

std::shared_ptr<const InstantiatedKnowledge> KnowledgePropagator::knowledgeOf(const ompl::base::State* state) const
{
  if (!instantiator_)
    return nullptr;
  physics_.poses(stateValues(state), poses_);
  return instantiator_->instantiate(poses_, physics_.heldIn(stateValues(state)));
}

bool KnowledgePropagator::useGripper(GripperCommand command, const InstantiatedKnowledge* kappa) const
{
  if (command == GripperCommand::Grasp && !physics_.held())
  {
    const auto body = physics_.graspableBody();
    if (kappa)
    {
      const Pose2D robot = physics_.currentPose(knowledge_.robot);
      if (!body || !graspAllowed(knowledge_, *kappa, *body, physics_.currentPose(*body), robot.x, robot.y))
        return false;
    }
    if (body)
      physics_.grasp(*body);
  }
  else if (command == GripperCommand::Release && physics_.held())
  {
    const Pose2D held = physics_.currentPose(*physics_.held());
    if (kappa && !placeAllowed(*kappa, *physics_.held(), held.x, held.y))
      return false;
    physics_.release();
  }
  return true;
}

void KnowledgePropagator::propagate(const ompl::base::State* state, const ompl::control::Control* control,
                                    double duration, ompl::base::State* result) const
{
  const double* from = stateValues(state);
  const double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
  double* to = stateValues(result);
  const double vx = u[0], vy = u[1];
  const GripperCommand gripper = physics_.hasGripper() ? gripperCommandOf(u[2]) : GripperCommand::Keep;
  physics_.writeState(from);
  const auto steps = static_cast<int>(std::lround(duration / physics_.timeStep()));
  bool valid = true;
  const auto kappa = knowledgeOf(state);
  if (physics_.hasGripper())
    valid = useGripper(gripper, kappa.get());
  if (kappa)
  {
    const KnowledgeContactPolicy policy(knowledge_, *kappa);
    for (int i = 0; i < steps && valid; ++i)
      valid = physics_.step(vx, vy, policy);
  }
  else
  {
    const BaselineContactPolicy policy(scene_);
    for (int i = 0; i < steps && valid; ++i)
      valid = physics_.step(vx, vy, policy);
  }
  physics_.readState(to);
  to[flag_] = valid ? 0.0 : 1.0;
}

bool ContactValidityChecker::isValid(const ompl::base::State* state) const
{
  return stateValues(state)[flag_] == 0.0 && si_->satisfiesBounds(state);
}

}  // namespace ontological_planner::core
