#include "ontological_planner/batch_rrt.h"

#include "ontological_planner/control_tree.h"
#include "ontological_planner/expansion_pipeline.h"
#include "ontological_planner/planar_nearest_neighbors.h"

#include <functional>
#include <stdexcept>
#include <utility>

namespace ontological_planner::core
{
BatchRRT::BatchRRT(const ompl::control::SpaceInformationPtr& si,
                   std::vector<ompl::control::SpaceInformationPtr> propagators, bool interchangeable_worlds,
                   bool state_free_controls)
  : ompl::base::Planner(si, "RRT")
  , siC_(si.get())
  , propagators_(ExpansionPipeline::worldsOf(si, std::move(propagators), "BatchRRT"))
  , interchangeable_worlds_(interchangeable_worlds)
  , state_free_controls_(state_free_controls)
{
  specs_.approximateSolutions = true;
  declareParam<double>("goal_bias", this, &BatchRRT::setGoalBias, &BatchRRT::getGoalBias, "0.:.05:1.");
  declareParam<bool>("intermediate_states", this, &BatchRRT::setIntermediateStates, &BatchRRT::getIntermediateStates,
                     "0,1");
}

BatchRRT::~BatchRRT() { freeMemory(); }

void BatchRRT::setup()
{
  ompl::base::Planner::setup();
  if (!nn_)
    nn_ = treeNearestNeighbors<Motion>(this);
  nn_->setDistanceFunction([this](const Motion* a, const Motion* b) { return si_->distance(a->state, b->state); });
  ExpansionPipeline::setUp(propagators_);
}

void BatchRRT::clear()
{
  ompl::base::Planner::clear();
  sampler_.reset();
  control_sampler_.reset();
  freeMemory();
  if (nn_)
    nn_->clear();
  last_goal_motion_ = nullptr;
}

void BatchRRT::freeMemory()
{
  if (!nn_)
    return;
  std::vector<Motion*> motions;
  nn_->list(motions);
  for (Motion* motion : motions)
  {
    si_->freeState(motion->state);
    siC_->freeControl(motion->control);
    delete motion;
  }
}

void BatchRRT::draw(Expansion& e, ompl::base::GoalSampleableRegion* goal)
{
  if (goal && rng_.uniform01() < goal_bias_ && goal->canSample())
    goal->sampleGoal(e.target);
  else
    sampler_->sampleUniform(e.target);
  Motion probe;
  probe.state = e.target;
  e.nearest = nn_->nearest(&probe);
  control_sampler_->sampleNext(e.control, e.nearest->control, e.nearest->state);
  e.steps = control_sampler_->sampleStepCount(siC_->getMinControlDuration(), siC_->getMaxControlDuration());
}

bool BatchRRT::reviseNearest(Expansion& e, const std::vector<Motion*>& added)
{
  const double distance = si_->distance(e.nearest->state, e.target);
  bool as_near = false;
  for (size_t m = e.drawn_after; m < added.size() && !as_near; ++m)
    as_near = si_->distance(added[m]->state, e.target) <= distance;
  if (!as_near)
    return false;
  Motion probe;
  probe.state = e.target;
  Motion* nearest = nn_->nearest(&probe);
  if (nearest == e.nearest)
    return false;
  e.nearest = nearest;
  for (auto* state : e.states)
    si_->freeState(state);
  e.states.clear();
  return true;
}

void BatchRRT::propagate(Expansion& e, const ompl::control::SpaceInformation& propagator) const
{
  if (intermediate_states_)
  {
    for (unsigned int s = 0; s < e.steps; ++s)
      e.states.push_back(si_->allocState());
    e.valid_steps = propagator.propagateWhileValid(e.nearest->state, e.control, static_cast<int>(e.steps), e.states,
                                                   false);
  }
  else
  {
    e.states.push_back(si_->allocState());
    e.valid_steps = propagator.propagateWhileValid(e.nearest->state, e.control, static_cast<int>(e.steps),
                                                   e.states.front());
  }
}

bool BatchRRT::add(Expansion& e, ompl::base::Goal& goal, control_tree::Progress<Motion>& progress,
                   std::vector<Motion*>& added)
{
  const bool valid = e.valid_steps >= siC_->getMinControlDuration();
  // one motion per kept state: the propagation's end, or with intermediate states every valid step's
  const size_t kept = !valid ? 0 : intermediate_states_ ? e.valid_steps : 1;
  bool solved = false;
  Motion* parent = e.nearest;
  size_t s = 0;
  for (; s < kept && !solved; ++s)
  {
    auto* motion = new Motion;
    motion->state = e.states[s];
    motion->control = siC_->allocControl();
    siC_->copyControl(motion->control, e.control);
    motion->steps = intermediate_states_ ? 1 : e.valid_steps;
    motion->parent = parent;
    parent = motion;
    nn_->add(motion);
    added.push_back(motion);
    double distance = 0.0;
    solved = progress.record(motion, goal.isSatisfied(motion->state, &distance), distance);
  }
  for (; s < e.states.size(); ++s)
    si_->freeState(e.states[s]);
  e.states.clear();
  return solved;
}

ompl::base::PlannerStatus BatchRRT::solve(const ompl::base::PlannerTerminationCondition& ptc)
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
    nn_->add(motion);
  }
  if (nn_->size() == 0)
    return control_tree::invalidStart(*this);
  if (!sampler_)
    sampler_ = si_->allocStateSampler();
  if (!control_sampler_)
    control_sampler_ = siC_->allocControlSampler();

  const ExpansionPipeline pipeline(propagators_, interchangeable_worlds_);
  std::vector<Expansion> slots(pipeline.slots());
  for (auto& e : slots)
  {
    e.control = siC_->allocControl();
    e.target = si_->allocState();
  }
  control_tree::Progress<Motion> progress;
  std::vector<Motion*> added;  // the motions the expansions added, in order
  ExpansionPipeline::Steps steps;
  steps.window = [&] { return pipeline.window(nn_->size()); };
  steps.draw = [&](size_t i, const ompl::control::SpaceInformation&) {
    draw(slots[i], goal_s);
    slots[i].drawn_after = added.size();
  };
  steps.propagate = [&](size_t i, const ompl::control::SpaceInformation& world) { propagate(slots[i], world); };
  steps.add = [&](size_t i) { return add(slots[i], *goal, progress, added); };
  if (state_free_controls_ && pipeline.worlds() > 1)
    steps.revise = [&](size_t i) { return reviseNearest(slots[i], added); };
  const size_t revised = pipeline.run(steps, ptc);
  for (auto& e : slots)  // expansions after the solution
  {
    for (auto* state : e.states)
      si_->freeState(state);
    e.states.clear();
  }
  for (auto& e : slots)
  {
    siC_->freeControl(e.control);
    si_->freeState(e.target);
  }

  const bool approximate = progress.solution == nullptr;
  Motion* end = progress.end();
  if (end == nullptr)
    return ompl::base::PlannerStatus::TIMEOUT;
  last_goal_motion_ = end;
  const auto path = control_tree::pathTo(std::static_pointer_cast<ompl::control::SpaceInformation>(si_), end);
  pdef_->addSolutionPath(path, approximate, progress.closest_distance, getName());
  OMPL_INFORM("%s: Created %u states (%zu expansions propagated again from a nearer state)", getName().c_str(),
              nn_->size(), revised);
  return {true, approximate};
}

void BatchRRT::getPlannerData(ompl::base::PlannerData& data) const
{
  ompl::base::Planner::getPlannerData(data);
  std::vector<Motion*> motions;
  if (nn_)
    nn_->list(motions);
  if (last_goal_motion_)
    data.addGoalVertex(ompl::base::PlannerDataVertex(last_goal_motion_->state));
  control_tree::addMotions(motions, siC_->getPropagationStepSize(), data);
}

}  // namespace ontological_planner::core
