#include "ontological_planner/batch_est.h"

#include "ontological_planner/control_tree.h"
#include "ontological_planner/drawn_numbers.h"
#include "ontological_planner/expansion_pipeline.h"

#include <algorithm>
#include <climits>
#include <memory>
#include <utility>
#include <vector>

namespace ontological_planner::core
{
BatchEST::BatchEST(const ompl::control::SpaceInformationPtr& si,
                   std::vector<ompl::control::SpaceInformationPtr> propagators, bool interchangeable_worlds,
                   bool state_free_controls)
  : ompl::control::EST(si)
  , propagators_(ExpansionPipeline::worldsOf(si, std::move(propagators), "BatchEST"))
  , interchangeable_worlds_(interchangeable_worlds)
  , state_free_controls_(state_free_controls)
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
  draws_ = 0;
  cell_index_.clear();
  cells_.clear();
  motions_added_ = 0;
  weight_sums_.clear();
  leaves_ = 0;
}

void BatchEST::setWeight(size_t index, double weight)
{
  if (index >= leaves_)  // twice as many leaves: the tree so far is the left half, each node keeps its range
  {
    size_t leaves = std::max<size_t>(1, leaves_);
    while (index >= leaves)
      leaves *= 2;
    std::vector<double> sums(2 * leaves, 0.0);
    for (size_t i = 0; i < leaves_; ++i)
      sums[leaves + i] = weight_sums_[leaves_ + i];
    for (size_t node = leaves - 1; node >= 1; --node)
      sums[node] = sums[2 * node] + sums[2 * node + 1];
    weight_sums_.swap(sums);
    leaves_ = leaves;
  }
  size_t node = leaves_ + index;
  weight_sums_[node] = weight;
  for (node /= 2; node >= 1; node /= 2)
    weight_sums_[node] = weight_sums_[2 * node] + weight_sums_[2 * node + 1];
}

void BatchEST::noteAdded(Motion* motion)
{
  const GridCell* cell = cellOf(motion->state);
  const auto [known, made] = cell_index_.emplace(cell, cells_.size());
  if (made)
    cells_.push_back({cell, {}});
  cells_[known->second].motions.push_back(motions_added_++);  // addMotion appended motion to the cell's motions
  setWeight(known->second, 1.0 / cell->data.size());  // as OMPL's EST weighs its cells
}

BatchEST::Motion* BatchEST::keyedMotion(uint64_t draw) const
{
  // down the tree: a node is the range of cells [first, first + size), its numbers keyed by the draw and the range,
  // which the node keeps when the tree doubles
  size_t node = 1, first = 0, size = leaves_;
  while (size > 1)
  {
    const double left = weight_sums_[2 * node], right = weight_sums_[2 * node + 1];
    size /= 2;
    if (KeyedNumbers(draw_seed_, draw, first << 32 | size).uniform01() * (left + right) < left)
      node = 2 * node;
    else
    {
      node = 2 * node + 1;
      first += size;
    }
  }
  // in the cell, the motion of the least number: a motion added to it changes the pick only where it comes first
  const NumberedCell& picked_cell = cells_[first];
  size_t picked = 0;
  double least = 2.0;
  for (size_t i = 0; i < picked_cell.motions.size(); ++i)
  {
    const double number = KeyedNumbers(~draw_seed_, draw, picked_cell.motions[i]).uniform01();
    if (number < least)
    {
      least = number;
      picked = i;
    }
  }
  return picked_cell.cell->data.motions_[picked];
}

ompl::base::PlannerStatus BatchEST::solve(const ompl::base::PlannerTerminationCondition& ptc)
{
  if (!state_free_controls_ && propagators_.size() == 1 && propagators_.front().get() == siC_)
    return ompl::control::EST::solve(ptc);
  return solveInPipeline(ptc);
}

void BatchEST::draw(Expansion& e, const ompl::base::GoalSampleableRegion* goal)
{
  e.draw = draws_++;
  e.existing = state_free_controls_ ? keyedMotion(e.draw) : selectMotion();
  // OMPL's EST samples its target here, the goal's sample with the goal bias, else a valid state near the motion;
  // a single control sample does not use it, and a state near a tree state is valid in the world state space (its
  // sampler clears the forbidden-contact flag and stays within the bounds), so the draw only takes the bias's number
  if (goal)
    rng_.uniform01();
  control_sampler_->sampleNext(e.control, e.existing->control, e.existing->state);
  e.steps = control_sampler_->sampleStepCount(siC_->getMinControlDuration(), siC_->getMaxControlDuration());
  if (state_free_controls_)
    return;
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
  if (!state_free_controls_)
  {
    if (--pending_[e.pending_in] == 0)
      pending_.erase(e.pending_in);
    reweigh(e.pending_in);
  }
  if (e.valid_steps < siC_->getMinControlDuration())
    return false;
  auto* motion = new Motion(siC_);
  si_->copyState(motion->state, e.end);
  siC_->copyControl(motion->control, e.control);
  motion->steps = e.valid_steps;
  motion->parent = e.existing;
  addMotion(motion);
  if (state_free_controls_)
    noteAdded(motion);
  else if (!pending_.empty())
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
    if (state_free_controls_)
      noteAdded(motion);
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
  if (state_free_controls_)
  {
    draw_seed_ = static_cast<uint64_t>(rng_.uniformInt(0, INT_MAX)) << 31 ^
                 static_cast<uint64_t>(rng_.uniformInt(0, INT_MAX));
    // right before its addition a draw is made again from the tree as one world has it, and where that picks another
    // motion, propagated again from it (its control and duration do not depend on the state)
    if (pipeline.worlds() > 1 && interchangeable_worlds_)
      steps.revise = [&](size_t i) {
        Motion* picked = keyedMotion(slots[i].draw);
        if (picked == slots[i].existing)
          return false;
        slots[i].existing = picked;
        return true;
      };
  }
  const size_t drawn_again = pipeline.run(steps, ptc);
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
  OMPL_INFORM("%s: Created %u states in %u cells (%zu expansions propagated again from another motion)",
              getName().c_str(), tree_.size, tree_.grid.size(), drawn_again);
  return {true, approximate};
}

}  // namespace ontological_planner::core
