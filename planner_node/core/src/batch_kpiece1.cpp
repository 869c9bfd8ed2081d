#include "ontological_planner/batch_kpiece1.h"

#include "ontological_planner/control_tree.h"
#include "ontological_planner/expansion_pipeline.h"

#include <functional>
#include <stdexcept>
#include <utility>

namespace ontological_planner::core
{
BatchKPIECE1::BatchKPIECE1(const ompl::control::SpaceInformationPtr& si,
                           std::vector<ompl::control::SpaceInformationPtr> propagators, bool interchangeable_worlds)
  : ompl::control::KPIECE1(si)
  , propagators_(ExpansionPipeline::worldsOf(si, std::move(propagators), "BatchKPIECE1"))
  , interchangeable_worlds_(interchangeable_worlds)
{
}

void BatchKPIECE1::setup()
{
  ompl::control::KPIECE1::setup();
  ExpansionPipeline::setUp(propagators_);
}

ompl::base::PlannerStatus BatchKPIECE1::solve(const ompl::base::PlannerTerminationCondition& ptc)
{
  if (propagators_.size() == 1 && propagators_.front().get() == siC_)
    return ompl::control::KPIECE1::solve(ptc);
  return solveInPipeline(ptc);
}

void BatchKPIECE1::draw(Expansion& e, CloseSamples& close_samples)
{
  e.iteration = ++tree_.iteration;
  e.from = nullptr;
  e.cell = nullptr;
  if (close_samples.canSample() && rng_.uniform01() < goalBias_)
  {
    if (!close_samples.selectMotion(e.from, e.cell))
      selectMotion(e.from, e.cell);
  }
  else
    selectMotion(e.from, e.cell);
  if (!e.from)
    throw std::logic_error("BatchKPIECE1: the grid's most important cell holds no motion");
  tree_.grid.update(e.cell);  // one more selection: the next draw sees the cell less important
  controlSampler_->sampleNext(e.control, e.from->control, e.from->state);
  e.steps = controlSampler_->sampleStepCount(siC_->getMinControlDuration(), siC_->getMaxControlDuration());
}

bool BatchKPIECE1::add(const Expansion& e, ompl::base::Goal& goal, CloseSamples& close_samples, Progress& progress)
{
  // a cell the expansion creates scores by the iteration it was drawn in; the next draw follows the last drawn
  const unsigned int drawn = tree_.iteration;
  tree_.iteration = e.iteration;
  const bool solved = addDrawn(e, goal, close_samples, progress);
  tree_.iteration = drawn;
  return solved;
}

bool BatchKPIECE1::addDrawn(const Expansion& e, ompl::base::Goal& goal, CloseSamples& close_samples,
                            Progress& progress)
{
  const unsigned int steps = e.valid_steps;
  if (steps < siC_->getMinControlDuration())
  {
    e.cell->data->score *= badScoreFactor_;
    tree_.grid.update(e.cell);
    return false;
  }
  // kept if a state reaches a new cell or one with at most two thirds of the average motions per cell
  const size_t sparse = (2 * tree_.size) / (3 * tree_.grid.size());
  bool interesting = false;
  for (unsigned int s = 0; s < steps; ++s)
  {
    projectionEvaluator_->computeCoordinates(e.states[s], coords_[s]);
    const Grid::Cell* cell = tree_.grid.getCell(coords_[s]);
    interesting = interesting || !cell || cell->data->motions.size() <= sparse;
  }
  if (interesting || rng_.uniform01() < 0.05)
  {
    // one motion per stretch within a cell, each the parent of the next
    Motion* parent = e.from;
    for (unsigned int index = 0; index < steps;)
    {
      const unsigned int last = findNextMotion(coords_, index, steps);
      auto* motion = new Motion(siC_);
      si_->copyState(motion->state, e.states[last]);
      siC_->copyControl(motion->control, e.control);
      motion->steps = last - index + 1;
      motion->parent = parent;
      double distance = 0.0;
      const bool solved = goal.isSatisfied(motion->state, &distance);
      Grid::Cell* cell = addMotion(motion, distance);
      if (progress.record(motion, solved, distance))
        return true;
      close_samples.consider(cell, motion, distance);
      parent = motion;
      index = last + 1;
    }
  }
  e.cell->data->score *= goodScoreFactor_;
  tree_.grid.update(e.cell);
  return false;
}

ompl::base::PlannerStatus BatchKPIECE1::solveInPipeline(const ompl::base::PlannerTerminationCondition& ptc)
{
  checkValidity();
  ompl::base::Goal* goal = pdef_->getGoal().get();
  while (const ompl::base::State* start = pis_.nextStart())
  {
    auto* motion = new Motion(siC_);
    si_->copyState(motion->state, start);
    siC_->nullControl(motion->control);
    addMotion(motion, 1.0);
  }
  if (tree_.grid.size() == 0)
    return control_tree::invalidStart(*this);
  if (!controlSampler_)
    controlSampler_ = siC_->allocControlSampler();

  const unsigned int most_steps = siC_->getMaxControlDuration() + 1;
  coords_.assign(most_steps, Grid::Coord(projectionEvaluator_->getDimension()));
  const ExpansionPipeline pipeline(propagators_, interchangeable_worlds_);
  std::vector<Expansion> slots(pipeline.slots());
  for (auto& e : slots)
  {
    e.control = siC_->allocControl();
    e.states.resize(most_steps);
    for (auto& state : e.states)
      state = si_->allocState();
  }
  CloseSamples close_samples(nCloseSamples_);
  Progress progress;
  ExpansionPipeline::Steps steps;
  steps.window = [&] { return pipeline.window(tree_.size); };
  steps.draw = [&](size_t i, const ompl::control::SpaceInformation&) { draw(slots[i], close_samples); };
  steps.propagate = [&](size_t i, const ompl::control::SpaceInformation& world) {
    Expansion& e = slots[i];
    e.valid_steps = world.propagateWhileValid(e.from->state, e.control, static_cast<int>(e.steps), e.states, false);
  };
  steps.add = [&](size_t i) { return add(slots[i], *goal, close_samples, progress); };
  pipeline.run(steps, ptc);
  for (auto& e : slots)
  {
    siC_->freeControl(e.control);
    for (auto* state : e.states)
      si_->freeState(state);
  }

  const bool approximate = progress.solution == nullptr;
  Motion* end = progress.end();
  if (end == nullptr)
    return ompl::base::PlannerStatus::TIMEOUT;
  lastGoalMotion_ = end;
  const auto path = control_tree::pathTo(std::static_pointer_cast<ompl::control::SpaceInformation>(si_), end);
  pdef_->addSolutionPath(path, approximate, progress.closest_distance, getName());
  OMPL_INFORM("%s: Created %u states in %u cells", getName().c_str(), tree_.size, tree_.grid.size());
  return {true, approximate};
}

}  // namespace ontological_planner::core
