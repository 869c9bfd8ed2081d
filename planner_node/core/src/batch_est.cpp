#include "ontological_planner/batch_est.h"

#include "ontological_planner/control_tree.h"
#include "ontological_planner/expansion_pipeline.h"

#include <memory>
#include <utility>
#include <vector>

namespace ontological_planner::core
{
BatchEST::BatchEST(const ompl::control::SpaceInformationPtr& si,
                   std::vector<ompl::control::SpaceInformationPtr> propagators, bool interchangeable_worlds)
  : ompl::control::EST(si)
  , propagators_(ExpansionPipeline::worldsOf(si, std::move(propagators), "BatchEST"))
  , interchangeable_worlds_(interchangeable_worlds)
{
}

void BatchEST::setup()
{
  ompl::control::EST::setup();
  ExpansionPipeline::setUp(propagators_);
}

void BatchEST::clear()
{
  ompl::control::EST::clear();
  control_sampler_.reset();
  pending_.clear();
}

ompl::base::PlannerStatus BatchEST::solve(const ompl::base::PlannerTerminationCondition& ptc)
{
  if (propagators_.size() == 1 && propagators_.front().get() == siC_)
    return ompl::control::EST::solve(ptc);
  return solveInPipeline(ptc);
}

void BatchEST::draw(Expansion& e, const ompl::base::GoalSampleableRegion* goal)
{
  e.existing = selectMotion();
  // OMPL's EST samples its target here, the goal's sample with the goal bias, else a valid state near the motion;
  // a single control sample does not use it, and a state near a tree state is valid in the world state space (its
  // sampler clears the forbidden-contact flag and stays within the bounds), so the draw only takes the bias's number
  if (goal)
    rng_.uniform01();
  control_sampler_->sampleNext(e.control, e.existing->control, e.existing->state);
  e.steps = control_sampler_->sampleStepCount(siC_->getMinControlDuration(), siC_->getMaxControlDuration());
  // the draws that follow before it is added weigh its cell as if it held the motion it will add (near it)
  e.pending_in = cellOf(e.existing->state);
  ++pending_[e.pending_in];
  reweigh(e.pending_in);
}

BatchEST::GridCell* BatchEST::cellOf(const ompl::base::State* state) const
{
  ompl::Grid<MotionInfo>::Coord coord(projectionEvaluator_->getDimension());
  projectionEvaluator_->computeCoordinates(state, coord);
  return tree_.grid.getCell(coord);
}

void BatchEST::reweigh(GridCell* cell)
{
  const auto p = pending_.find(cell);
  const double expected = static_cast<double>(cell->data.size()) + (p == pending_.end() ? 0.0 : p->second);
  pdf_.update(cell->data.elem_, 1.0 / expected);
}

bool BatchEST::add(const Expansion& e, ompl::base::Goal& goal, Progress& progress)
{
  if (--pending_[e.pending_in] == 0)
    pending_.erase(e.pending_in);
  reweigh(e.pending_in);
  if (e.valid_steps < siC_->getMinControlDuration())
    return false;
  auto* motion = new Motion(siC_);
  si_->copyState(motion->state, e.end);
  siC_->copyControl(motion->control, e.control);
  motion->steps = e.valid_steps;
  motion->parent = e.existing;
  addMotion(motion);
  if (!pending_.empty())
    reweigh(cellOf(motion->state));
  double distance = 0.0;
  const bool solved = goal.isSatisfied(motion->state, &distance);
  return progress.record(motion, solved, distance);
}

ompl::base::PlannerStatus BatchEST::solveInPipeline(const ompl::base::PlannerTerminationCondition& ptc)
{
  checkValidity();
  ompl::base::Goal* goal = pdef_->getGoal().get();
  auto* goal_s = dynamic_cast<ompl::base::GoalSampleableRegion*>(goal);
  while (const ompl::base::State* start = pis_.nextStart())
  {
    auto* motion = new Motion(siC_);
    si_->copyState(motion->state, start);
    siC_->nullControl(motion->control);
    addMotion(motion);
  }
  if (tree_.grid.size() == 0)
    return control_tree::invalidStart(*this);
  if (!sampler_)
    sampler_ = si_->allocValidStateSampler();  // unused, allocated as OMPL's EST does for the seeds of the RNGs after it
  if (!control_sampler_)
    control_sampler_ = siC_->allocControlSampler();

  const ExpansionPipeline pipeline(propagators_, interchangeable_worlds_);
  std::vector<Expansion> slots(pipeline.slots());
  for (auto& e : slots)
  {
    e.control = siC_->allocControl();
    e.end = si_->allocState();
  }
  Progress progress;
  ExpansionPipeline::Steps steps;
  steps.window = [&] { return pipeline.window(tree_.size); };
  steps.draw = [&](size_t i, const ompl::control::SpaceInformation&) { draw(slots[i], goal_s); };
  steps.propagate = [&](size_t i, const ompl::control::SpaceInformation& world) {
    Expansion& e = slots[i];
    e.valid_steps = world.propagateWhileValid(e.existing->state, e.control, static_cast<int>(e.steps), e.end);
  };
  steps.add = [&](size_t i) { return add(slots[i], *goal, progress); };
  pipeline.run(steps, ptc);
  std::vector<GridCell*> pending_in;  // the expansions in flight when the goal was reached: not added
  for (const auto& [cell, expansions] : pending_)
    pending_in.push_back(cell);
  pending_.clear();
  for (GridCell* cell : pending_in)
    reweigh(cell);
  for (auto& e : slots)
  {
    siC_->freeControl(e.control);
    si_->freeState(e.end);
  }

  const bool approximate = progress.solution == nullptr;
  Motion* end = progress.end();
  if (!end)
    return ompl::base::PlannerStatus::TIMEOUT;
  lastGoalMotion_ = end;
  const auto path = control_tree::pathTo(std::static_pointer_cast<ompl::control::SpaceInformation>(si_), end);
  pdef_->addSolutionPath(path, approximate, progress.closest_distance, getName());
  OMPL_INFORM("%s: Created %u states in %u cells", getName().c_str(), tree_.size, tree_.grid.size());
  return {true, approximate};
}

}  // namespace ontological_planner::core
