#include "ontological_planner/state_guided_sst.h"

#include "ontological_planner/control_tree.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/tools/config/SelfConfig.h>

#include <limits>
#include <vector>

namespace ontological_planner::core
{
StateGuidedSST::StateGuidedSST(const ompl::control::SpaceInformationPtr& si)
  : ompl::base::Planner(si, "SST"), siC_(si.get())
{
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = true;
  declareParam<double>("goal_bias", this, &StateGuidedSST::setGoalBias, &StateGuidedSST::getGoalBias, "0.:.05:1.");
  declareParam<double>("selection_radius", this, &StateGuidedSST::setSelectionRadius,
                       &StateGuidedSST::getSelectionRadius, "0.:.1:100");
  declareParam<double>("pruning_radius", this, &StateGuidedSST::setPruningRadius, &StateGuidedSST::getPruningRadius,
                       "0.:.1:100");
}

StateGuidedSST::~StateGuidedSST() { freeMemory(); }

void StateGuidedSST::setup()
{
  ompl::base::Planner::setup();
  if (!nn_)
    nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
  nn_->setDistanceFunction([this](const Motion* a, const Motion* b) { return si_->distance(a->state, b->state); });
  if (!witnesses_)
    witnesses_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Witness*>(this));
  witnesses_->setDistanceFunction(
      [this](const Witness* a, const Witness* b) { return si_->distance(a->state, b->state); });
  if (pdef_ && pdef_->hasOptimizationObjective())
    objective_ = pdef_->getOptimizationObjective();
  else
    objective_ = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si_);
}

void StateGuidedSST::clear()
{
  ompl::base::Planner::clear();
  sampler_.reset();
  control_sampler_.reset();
  freeMemory();
  if (nn_)
    nn_->clear();
  if (witnesses_)
    witnesses_->clear();
}

void StateGuidedSST::freeMemory()
{
  if (nn_)
  {
    std::vector<Motion*> motions;
    nn_->list(motions);
    for (Motion* motion : motions)
    {
      si_->freeState(motion->state);
      siC_->freeControl(motion->control);
      delete motion;
    }
  }
  if (witnesses_)
  {
    std::vector<Witness*> witnesses;
    witnesses_->list(witnesses);
    for (Witness* witness : witnesses)
    {
      si_->freeState(witness->state);
      delete witness;
    }
  }
}

StateGuidedSST::Motion* StateGuidedSST::selectNode(const ompl::base::State* target) const
{
  Motion probe;
  probe.state = const_cast<ompl::base::State*>(target);
  std::vector<Motion*> near;
  nn_->nearestR(&probe, selection_radius_, near);
  Motion* selected = nullptr;
  for (Motion* m : near)
    if (!m->inactive && (!selected || objective_->isCostBetterThan(m->cost, selected->cost)))
      selected = m;
  // none within the radius: the nearest active state (the start never turns inactive)
  for (std::size_t k = 1; !selected; k += 5)
  {
    nn_->nearestK(&probe, k, near);
    for (Motion* m : near)
      if (!m->inactive)
      {
        selected = m;
        break;
      }
  }
  return selected;
}

StateGuidedSST::Witness* StateGuidedSST::witnessOf(const ompl::base::State* state) const
{
  if (witnesses_->size() == 0)
    return nullptr;
  Witness probe;
  probe.state = const_cast<ompl::base::State*>(state);
  Witness* closest = witnesses_->nearest(&probe);
  return si_->distance(closest->state, state) > pruning_radius_ ? nullptr : closest;
}

void StateGuidedSST::represent(Witness* witness, Motion* motion)
{
  if (!witness)
  {
    witness = new Witness;
    witness->state = si_->cloneState(motion->state);
    witness->representative = motion;
    witnesses_->add(witness);
    return;
  }
  Motion* beaten = witness->representative;
  witness->representative = motion;
  retire(beaten);
}

void StateGuidedSST::retire(Motion* motion)
{
  motion->inactive = true;
  while (motion && motion->parent && motion->inactive && motion->children == 0)
  {
    Motion* parent = motion->parent;
    nn_->remove(motion);
    si_->freeState(motion->state);
    siC_->freeControl(motion->control);
    delete motion;
    --parent->children;
    motion = parent;
  }
}

ompl::base::PlannerStatus StateGuidedSST::solve(const ompl::base::PlannerTerminationCondition& ptc)
{
  checkValidity();
  ompl::base::Goal* goal = pdef_->getGoal().get();
  auto* goal_s = dynamic_cast<ompl::base::GoalSampleableRegion*>(goal);
  const auto si = std::static_pointer_cast<ompl::control::SpaceInformation>(si_);
  while (const ompl::base::State* start = pis_.nextStart())
  {
    auto* motion = new Motion;
    motion->state = si_->cloneState(start);
    motion->control = siC_->allocControl();
    siC_->nullControl(motion->control);
    motion->cost = objective_->identityCost();
    nn_->add(motion);
    represent(witnessOf(motion->state), motion);
  }
  if (nn_->size() == 0)
  {
    OMPL_ERROR("%s: There are no valid initial states!", getName().c_str());
    return ompl::base::PlannerStatus::INVALID_START;
  }
  if (!sampler_)
    sampler_ = si_->allocStateSampler();
  if (!control_sampler_)
    control_sampler_ = siC_->allocControlSampler();

  ompl::base::State* target = si_->allocState();
  ompl::base::State* end = si_->allocState();
  ompl::control::Control* control = siC_->allocControl();
  std::shared_ptr<ompl::control::PathControl> solution, approximation;
  ompl::base::Cost solution_cost = objective_->infiniteCost();
  double approximation_distance = std::numeric_limits<double>::infinity();
  while (!ptc)
  {
    if (goal_s && rng_.uniform01() < goal_bias_ && goal_s->canSample())
      goal_s->sampleGoal(target);
    else
      sampler_->sampleUniform(target);
    Motion* from = selectNode(target);
    control_sampler_->sample(control, from->state);
    const unsigned int steps =
        control_sampler_->sampleStepCount(siC_->getMinControlDuration(), siC_->getMaxControlDuration());
    const unsigned int valid = siC_->propagateWhileValid(from->state, control, static_cast<int>(steps), end);
    if (valid < siC_->getMinControlDuration())
      continue;
    const ompl::base::Cost cost = objective_->combineCosts(from->cost, objective_->motionCost(from->state, end));
    Witness* witness = witnessOf(end);
    if (witness && !objective_->isCostBetterThan(cost, witness->representative->cost))
      continue;
    auto* motion = new Motion;
    motion->state = si_->cloneState(end);
    motion->control = siC_->cloneControl(control);
    motion->steps = valid;
    motion->parent = from;
    motion->cost = cost;
    ++from->children;
    nn_->add(motion);
    represent(witness, motion);
    double distance = 0.0;
    if (goal->isSatisfied(motion->state, &distance))
    {
      if (objective_->isCostBetterThan(cost, solution_cost))
      {
        solution = control_tree::pathTo(si, motion);
        solution_cost = cost;
        if (objective_->isSatisfied(cost))
          break;
      }
    }
    else if (!solution && distance < approximation_distance)
    {
      approximation = control_tree::pathTo(si, motion);
      approximation_distance = distance;
    }
  }
  si_->freeState(target);
  si_->freeState(end);
  siC_->freeControl(control);

  if (solution)
  {
    pdef_->addSolutionPath(solution, false, 0.0, getName());
    return ompl::base::PlannerStatus::EXACT_SOLUTION;
  }
  if (approximation)
  {
    pdef_->addSolutionPath(approximation, true, approximation_distance, getName());
    return ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
  }
  return ompl::base::PlannerStatus::TIMEOUT;
}

void StateGuidedSST::getPlannerData(ompl::base::PlannerData& data) const
{
  ompl::base::Planner::getPlannerData(data);
  std::vector<Motion*> motions;
  if (nn_)
    nn_->list(motions);
  control_tree::addMotions(motions, siC_->getPropagationStepSize(), data);
}

}  // namespace ontological_planner::core
