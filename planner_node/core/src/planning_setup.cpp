#include "ontological_planner/planning_setup.h"
#include "ontological_planner/carry_guidance.h"
#include "ontological_planner/push_guidance.h"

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
  std::vector<WorldStateSpace::PushedBody> pushed;  // what the projection counts: the pushes knowledge leads to
  if (options.use_knowledge)
  {
    instantiator_ = std::make_unique<KnowledgeInstantiator>(reasoner, scene, knowledge_, options.knowledge_mode,
                                                            options.reasoner_lock, !options.propagation_only,
                                                            options.shared_situations);
    std::vector<Pose2D> poses;
    physics_->poses(physics_->initialState().data(), poses);
    const auto kappa = instantiator_->instantiate(poses);
    const PushGuidance push_guidance(scene, knowledge_);
    const auto carry = CarryGuidance(scene, knowledge_, push_guidance).carry(poses, std::nullopt, *kappa);
    if (carry)  // the body to carry, towards its place
    {
      const Pose2D& body = poses[carry->body];
      const double dx = carry->place.cx - body.x, dy = carry->place.cy - body.y, length = std::hypot(dx, dy);
      if (length > 1e-9)
        pushed.push_back({carry->body, body, dx / length, dy / length});
    }
    else if (push_guidance.plannedStep(poses, *kappa))  // the clearing plan's bodies, each its way
    {
      for (const auto& step : kappa->clearing_plan)
      {
        const RegionModel& region = knowledge_.regions[step.region];
        const double push = poses[region.body].yaw + region.local.yaw + M_PI;
        pushed.push_back({region.body, poses[region.body], std::cos(push), std::sin(push)});
      }
    }
    else if (const auto occupant = constrainedGoalOccupant(knowledge_, *kappa))  // the occupier, along its heading
      pushed.push_back({*occupant, poses[*occupant], std::cos(poses[*occupant].yaw), std::sin(poses[*occupant].yaw)});
  }
  space_ = std::make_shared<WorldStateSpace>(*physics_, scene, knowledge_.task.max_speed, options.parameters.projection_cell,
                                             pushed);
  // planar velocity, and with a gripper its command (gripperCommandOf: thirds of [-1, 1])
  const unsigned int control_dimension = knowledge_.canPick() ? 3 : 2;
  auto controls = std::make_shared<ompl::control::RealVectorControlSpace>(space_, control_dimension);
  ompl::base::RealVectorBounds bounds(control_dimension);
  bounds.setLow(-knowledge_.task.max_speed);
  bounds.setHigh(knowledge_.task.max_speed);
  if (knowledge_.canPick())
  {
    bounds.setLow(2, -1.0);
    bounds.setHigh(2, 1.0);
  }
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
