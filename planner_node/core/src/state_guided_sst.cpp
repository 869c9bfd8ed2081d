#include "ontological_planner/state_guided_sst.h"

#include "ontological_planner/control_tree.h"
#include "ontological_planner/expansion_pipeline.h"
#include "ontological_planner/planar_nearest_neighbors.h"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ontological_planner::core
{
StateGuidedSST::StateGuidedSST(const ompl::control::SpaceInformationPtr& si,
                               std::vector<ompl::control::SpaceInformationPtr> propagators,
                               bool interchangeable_worlds, bool state_free_controls)
  : ompl::base::Planner(si, "SST")
  , siC_(si.get())
  , propagators_(ExpansionPipeline::worldsOf(si, std::move(propagators), "StateGuidedSST"))
  , interchangeable_worlds_(interchangeable_worlds)
  , state_free_controls_(state_free_controls)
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
    nn_ = treeNearestNeighbors<Motion>(this);
  nn_->setDistanceFunction([this](const Motion* a, const Motion* b) { return si_->distance(a->state, b->state); });
  if (!witnesses_)
    witnesses_ = treeNearestNeighbors<Witness>(this);
  witnesses_->setDistanceFunction(
      [this](const Witness* a, const Witness* b) { return si_->distance(a->state, b->state); });
  if (pdef_ && pdef_->hasOptimizationObjective())
    objective_ = pdef_->getOptimizationObjective();
  else
    objective_ = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si_);
  ExpansionPipeline::setUp(propagators_);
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
  if (selected)
    return selected;
  // none within the radius: the nearest active state (the start never turns inactive)
  const std::optional<Motion*> nearest =
      nearestAccepted<Motion*>(*nn_, &probe, [](Motion* const& m) { return !m->inactive; });
  if (!nearest)
    throw std::logic_error("StateGuidedSST: no active state in the tree");
  return *nearest;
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

void StateGuidedSST::release(Motion* from)
{
  --from->children;
  if (from->inactive)
    retire(from);  // beaten while the expansion was in flight: removed now if it is a leaf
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

void StateGuidedSST::draw(Expansion& e, ompl::base::GoalSampleableRegion* goal)
{
  e.goal_target = goal && rng_.uniform01() < goal_bias_ && goal->canSample();
  e.target_numbers.record();
  if (e.goal_target && redrawable_goal_)
    redrawable_goal_->sampleGoal(e.target, e.target_numbers);
  else if (e.goal_target)
    goal->sampleGoal(e.target);
  else
    sampler_->sampleUniform(e.target);
  e.from = selectNode(e.target);
  e.from_distance = si_->distance(e.from->state, e.target);
  e.outdated = false;
  ++e.from->children;
  e.control_numbers.record();
  if (redrawable_controls_)
    redrawable_controls_->sample(e.control, e.from->state, e.control_numbers);
  else
    control_sampler_->sample(e.control, e.from->state);
  e.steps = control_sampler_->sampleStepCount(siC_->getMinControlDuration(), siC_->getMaxControlDuration());
}

void StateGuidedSST::outdate(const Motion* added, const std::deque<Expansion*>& in_flight) const
{
  // selectNode: the cheapest active state within selection_radius, else the nearest active one; a state added
  // farther than both from an expansion's target cannot be selected for it
  for (Expansion* e : in_flight)
  {
    const double distance = si_->distance(added->state, e->target);
    if (distance <= selection_radius_ || distance <= e->from_distance)
      e->outdated = true;
  }
}

bool StateGuidedSST::redraw(Expansion& e, ompl::base::State* scratch, ompl::control::Control* scratch_control)
{
  const bool moved =  // the target
      e.goal_target && redrawable_goal_ && redrawable_goal_->sampleGoalAgain(e.target, e.target_numbers, scratch, *si_);
  // states that turn inactive or leave the tree were not selected, unless e's own turned inactive
  bool reselected = false;
  if (moved || e.outdated || e.from->inactive)
  {
    e.outdated = false;
    Motion* selected = selectNode(e.target);
    e.from_distance = si_->distance(selected->state, e.target);
    if (selected != e.from)
    {
      release(e.from);
      e.from = selected;
      ++selected->children;
      reselected = true;
    }
  }
  if (!redrawable_controls_)
    return reselected;
  // from the same state too: knowledge may have changed meanwhile (a clearing plan found for its situation)
  const bool changed =
      redrawable_controls_->sampleAgain(e.control, e.from->state, e.control_numbers, scratch_control, *siC_);
  return reselected || changed;
}

double StateGuidedSST::goalDistance(const ompl::base::Goal& goal, const ompl::base::State* state) const
{
  const auto* region = dynamic_cast<const ompl::base::GoalRegion*>(&goal);
  return state_free_controls_ || !region ? 0.0 : region->distanceGoal(state);
}

bool StateGuidedSST::add(Expansion& e, ompl::base::Goal& goal, Progress& progress,
                         const std::deque<Expansion*>& in_flight)
{
  Motion* from = e.from;
  const auto dropped = [&] {
    release(from);
    return false;
  };
  if (e.valid_steps < siC_->getMinControlDuration())
    return dropped();
  const ompl::base::Cost cost = objective_->combineCosts(from->cost, objective_->motionCost(from->state, e.end));
  Witness* witness = witnessOf(e.end);
  // with knowledge the goal distance follows the clearing plan: a motion that gets further along it than the
  // witness's representative represents the witness even where it cost more (asked only where cost does not decide)
  if (witness && !objective_->isCostBetterThan(cost, witness->representative->cost) &&
      !(!state_free_controls_ && goalDistance(goal, e.end) < witness->representative->goal_distance))
    return dropped();
  auto* motion = new Motion;
  motion->state = si_->cloneState(e.end);
  motion->control = siC_->cloneControl(e.control);
  motion->steps = e.valid_steps;
  motion->parent = from;  // the expansion's count among from's children is the motion's
  motion->cost = cost;
  nn_->add(motion);
  outdate(motion, in_flight);
  represent(witness, motion);
  double distance = 0.0;
  const auto si = std::static_pointer_cast<ompl::control::SpaceInformation>(si_);
  const bool satisfied = goal.isSatisfied(motion->state, &distance);  // its distance is the goal region's
  motion->goal_distance = state_free_controls_ ? 0.0 : distance;
  if (satisfied)
  {
    if (objective_->isCostBetterThan(cost, progress.solution_cost))
    {
      progress.solution = control_tree::pathTo(si, motion);
      progress.solution_cost = cost;
      return objective_->isSatisfied(cost);
    }
  }
  else if (!progress.solution && distance < progress.approximation_distance)
  {
    progress.approximation = control_tree::pathTo(si, motion);
    progress.approximation_distance = distance;
  }
  return false;
}

ompl::base::PlannerStatus StateGuidedSST::solve(const ompl::base::PlannerTerminationCondition& ptc)
{
  checkValidity();
  ompl::base::Goal* goal = pdef_->getGoal().get();
  auto* goal_s = dynamic_cast<ompl::base::GoalSampleableRegion*>(goal);
  while (const ompl::base::State* start = pis_.nextStart())
  {
    auto* motion = new Motion;
    motion->state = si_->cloneState(start);
    motion->control = siC_->allocControl();
    siC_->nullControl(motion->control);
    motion->cost = objective_->identityCost();
    motion->goal_distance = goalDistance(*goal, motion->state);
    nn_->add(motion);
    represent(witnessOf(motion->state), motion);
  }
  if (nn_->size() == 0)
    return control_tree::invalidStart(*this);
  if (!sampler_)
    sampler_ = si_->allocStateSampler();
  if (!control_sampler_)
    control_sampler_ = siC_->allocControlSampler();
  redrawable_controls_ = dynamic_cast<RedrawableControlSampler*>(control_sampler_.get());
  redrawable_goal_ = dynamic_cast<const RedrawableGoalSampler*>(goal);

  const ExpansionPipeline pipeline(propagators_, interchangeable_worlds_);
  std::vector<Expansion> slots(pipeline.slots());
  for (auto& e : slots)
  {
    e.control = siC_->allocControl();
    e.end = si_->allocState();
    e.target = si_->allocState();
  }
  ompl::base::State* scratch = si_->allocState();
  ompl::control::Control* scratch_control = siC_->allocControl();
  Progress progress;
  progress.solution_cost = objective_->infiniteCost();
  size_t judged = 0;
  const bool revising =
      pipeline.worlds() > 1 && interchangeable_worlds_ && (state_free_controls_ || redrawable_controls_);
  std::deque<Expansion*> in_flight;  // drawn, not added yet (in order)
  const std::deque<Expansion*> none;  // what an addition outdates without revised draws
  ExpansionPipeline::Steps steps;
  steps.window = [&] { return pipeline.window(nn_->size()); };
  steps.draw = [&](size_t i, const ompl::control::SpaceInformation&) {
    draw(slots[i], goal_s);
    slots[i].drawn_after = judged;
    in_flight.push_back(&slots[i]);
  };
  steps.propagate = [&](size_t i, const ompl::control::SpaceInformation& world) {
    Expansion& e = slots[i];
    e.valid_steps = world.propagateWhileValid(e.from->state, e.control, static_cast<int>(e.steps), e.end);
  };
  steps.add = [&](size_t i) {
    ++judged;
    in_flight.pop_front();  // slots[i]: added in the order drawn
    return add(slots[i], *goal, progress, revising ? in_flight : none);
  };
  if (revising)
    steps.revise = [&](size_t i) {
      return slots[i].drawn_after < judged && redraw(slots[i], scratch, scratch_control);
    };
  const size_t revised = pipeline.run(steps, ptc);
  // drawn after the expansion that reached the goal, so never added: how many depends on the threads' timing, so
  // their states are released as one thread, which draws none of them, would have left them
  for (Expansion* e : in_flight)
    release(e->from);
  for (auto& e : slots)
  {
    siC_->freeControl(e.control);
    si_->freeState(e.end);
    si_->freeState(e.target);
  }
  si_->freeState(scratch);
  siC_->freeControl(scratch_control);
  OMPL_INFORM("%s: Created %u states (%zu expansions propagated again from another state)", getName().c_str(),
              nn_->size(), revised);

  const auto& solution = progress.solution;
  const auto& approximation = progress.approximation;
  const double approximation_distance = progress.approximation_distance;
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
