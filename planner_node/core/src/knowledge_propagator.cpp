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
  return instantiator_->instantiate(poses_);
}

void KnowledgePropagator::propagate(const ompl::base::State* state, const ompl::control::Control* control,
                                    double duration, ompl::base::State* result) const
{
  const double* from = stateValues(state);
  const double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
  double* to = stateValues(result);
  physics_.writeState(from);
  const auto steps = static_cast<int>(std::lround(duration / physics_.timeStep()));
  bool valid = true;
  if (const auto kappa = knowledgeOf(state))
  {
    const KnowledgeContactPolicy policy(knowledge_, *kappa);
    for (int i = 0; i < steps && valid; ++i)
      valid = physics_.step(u[0], u[1], policy);
  }
  else
  {
    const BaselineContactPolicy policy(scene_);
    for (int i = 0; i < steps && valid; ++i)
      valid = physics_.step(u[0], u[1], policy);
  }
  physics_.readState(to);
  to[flag_] = valid ? 0.0 : 1.0;
}

bool ContactValidityChecker::isValid(const ompl::base::State* state) const
{
  return stateValues(state)[flag_] == 0.0 && si_->satisfiesBounds(state);
}

}  // namespace ontological_planner::core
