#include "ontological_planner/planning_setup.h"

#include "ontological_planner/knowledge_rules.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <cmath>

namespace ontological_planner::core
{
PlanningSetup::PlanningSetup(const Scene& scene, Reasoner& reasoner, const PlanningOptions& options)
  : PlanningSetup(scene, reasoner, options, formulateOntology(reasoner, scene))
{
}

PlanningSetup::PlanningSetup(const Scene& scene, Reasoner& reasoner, const PlanningOptions& options,
                             const AbstractKnowledge& knowledge)
  : scene_(scene), knowledge_(knowledge)
{
  physics_ = std::make_unique<PhysicsWorld>(scene, knowledge_);
  std::optional<size_t> body_to_push;
  if (options.use_knowledge)
  {
    instantiator_ = std::make_unique<KnowledgeInstantiator>(reasoner, scene, knowledge_, options.knowledge_mode);
    std::vector<Pose2D> poses;
    physics_->poses(physics_->initialState().data(), poses);
    body_to_push = constrainedGoalOccupant(knowledge_, *instantiator_->instantiate(poses));
  }
  space_ = std::make_shared<WorldStateSpace>(*physics_, scene, knowledge_.task.max_speed, options.parameters.projection_cell,
                                             body_to_push);
  auto controls = std::make_shared<ompl::control::RealVectorControlSpace>(space_, 2);
  ompl::base::RealVectorBounds bounds(2);
  bounds.setLow(-knowledge_.task.max_speed);
  bounds.setHigh(knowledge_.task.max_speed);
  controls->setBounds(bounds);
  setup_ = std::make_unique<ompl::control::SimpleSetup>(controls);
  const auto& si = setup_->getSpaceInformation();
  const double ratio = options.parameters.propagation_step / scene.physics.step;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6)
    throw SceneError(scene.name + ": propagation step " + std::to_string(options.parameters.propagation_step) +
                     " s is not a multiple of the physics step " + std::to_string(scene.physics.step) + " s");
  si->setPropagationStepSize(options.parameters.propagation_step);
  si->setMinMaxControlDuration(options.parameters.min_control_steps, options.parameters.max_control_steps);
  propagator_ = std::make_shared<KnowledgePropagator>(si, *physics_, scene, knowledge_, instantiator_.get());
  setup_->setStatePropagator(propagator_);
  setup_->setStateValidityChecker(std::make_shared<ContactValidityChecker>(si, space_->flagIndex()));
}

ompl::base::ScopedState<> PlanningSetup::initialState() const
{
  ompl::base::ScopedState<> state(space_);
  const auto initial = physics_->initialState();
  for (size_t i = 0; i < initial.size(); ++i)
    state[static_cast<unsigned int>(i)] = initial[i];
  state[space_->flagIndex()] = 0.0;
  return state;
}

}  // namespace ontological_planner::core
