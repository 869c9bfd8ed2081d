#include "ontological_planner/batch_pdst.h"

#include "ontological_planner/control_tree.h"
#include "ontological_planner/expansion_pipeline.h"
#include "ontological_planner/world_state_space.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/PlannerData.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>

#include <Eigen/Core>

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace ontological_planner::core
{
double BatchPDST::Segment::score() const { return priority / cell->volume; }

void BatchPDST::SegmentHeap::place(size_t position, const Entry& entry)
{
  entries_[position] = entry;
  entry.segment->heap_position = position;
}

void BatchPDST::SegmentHeap::insert(Segment* segment)
{
  entries_.push_back({segment->score(), segment});
  segment->heap_position = entries_.size() - 1;
  up(segment->heap_position);
}

void BatchPDST::SegmentHeap::update(Segment* segment)
{
  // as OMPL's BinaryHeap::update: up from the segment's position, then down from that same position
  const size_t position = segment->heap_position;
  entries_[position].score = segment->score();
  up(position);
  down(position);
}

void BatchPDST::SegmentHeap::up(size_t position)
{
  const Entry moving = entries_[position];
  size_t child = position;
  while (child > 0)
  {
    const size_t parent = (child - 1) / 2;
    if (!(moving.score < entries_[parent].score))
      break;
    place(child, entries_[parent]);
    child = parent;
  }
  if (child != position)
    place(child, moving);
}

void BatchPDST::SegmentHeap::down(size_t position)
{
  // OMPL's BinaryHeap::percolateDown: the right child unless the left is strictly lower, a lone left child last
  const size_t n = entries_.size();
  const Entry moving = entries_[position];
  size_t parent = position;
  size_t child = (position + 1) * 2;
  while (child < n)
  {
    if (entries_[child - 1].score < entries_[child].score)
      --child;
    if (!(entries_[child].score < moving.score))
      break;
    place(parent, entries_[child]);
    parent = child;
    child = (child + 1) * 2;
  }
  if (child == n && entries_[child - 1].score < moving.score)
  {
    place(parent, entries_[child - 1]);
    parent = child - 1;
  }
  if (parent != position)
    place(parent, moving);
}

const BatchPDST::Segment* BatchPDST::SegmentHeap::topOnce(const std::vector<Halving>& halvings) const
{
  // best first down the heap: a halving only raises a score and a segment's score is at most its descendants', so
  // the search ends at the first score no lower than the best found. Of equal scores the heap brings up the
  // shallower, of two children the right one (BinaryHeap's percolation): those are looked at first
  const auto later = [](const Candidate& a, const Candidate& b) {
    return a.score != b.score ? a.score > b.score : a.depth != b.depth ? a.depth > b.depth : a.position < b.position;
  };
  open_.assign(1, {entries_.front().score, 0, 0});
  const Segment* best = nullptr;
  double best_score = 0.0;
  while (!open_.empty())
  {
    std::pop_heap(open_.begin(), open_.end(), later);
    const auto [score, depth, position] = open_.back();
    open_.pop_back();
    if (best && score >= best_score)
      break;
    const Segment* segment = entries_[position].segment;
    double priority = segment->priority;
    double volume = segment->cell->volume;
    for (const auto& h : halvings)
    {
      if (segment == h.selected)
        priority = priority * 2.0 + 1.0;
      if (segment->cell == h.cell)
        volume *= 0.5;
    }
    if (!best || priority / volume < best_score)
    {
      best = segment;
      best_score = priority / volume;
    }
    for (size_t child = 2 * position + 1; child <= 2 * position + 2 && child < entries_.size(); ++child)
    {
      open_.push_back({entries_[child].score, depth + 1, child});
      std::push_heap(open_.begin(), open_.end(), later);
    }
  }
  return best;
}

BatchPDST::Cell::Cell(double volume, ompl::base::RealVectorBounds bounds, unsigned int split_dimension)
  : volume(volume), split_dimension(split_dimension), bounds(std::move(bounds))
{
}

void BatchPDST::Cell::subdivide(unsigned int dimensions)
{
  const unsigned int next = (split_dimension + 1) % dimensions;
  split_value = 0.5 * (bounds.low[split_dimension] + bounds.high[split_dimension]);
  left = std::make_unique<Cell>(0.5 * volume, bounds, next);
  left->bounds.high[split_dimension] = split_value;
  left->segments.reserve(segments.size());
  right = std::make_unique<Cell>(0.5 * volume, bounds, next);
  right->bounds.low[split_dimension] = split_value;
  right->segments.reserve(segments.size());
}

BatchPDST::Cell* BatchPDST::Cell::stab(const double* projection)
{
  Cell* cell = this;
  while (cell->left)
    cell = projection[cell->split_dimension] <= cell->split_value ? cell->left.get() : cell->right.get();
  return cell;
}

void BatchPDST::Cell::add(Segment* segment)
{
  segments.push_back(segment);
  segment->cell = this;
}

BatchPDST::BatchPDST(const ompl::control::SpaceInformationPtr& si,
                     std::vector<ompl::control::SpaceInformationPtr> propagators, bool interchangeable_worlds,
                     bool state_free_controls)
  : ompl::base::Planner(si, "PDST")
  , siC_(si.get())
  , propagators_(ExpansionPipeline::worldsOf(si, std::move(propagators), "BatchPDST"))
  , interchangeable_worlds_(interchangeable_worlds)
  , state_free_controls_(state_free_controls)
  , one_world_tree_(propagators_.size() > 1 && interchangeable_worlds && state_free_controls)
  , halves_at_draw_(propagators_.size() > 1 && !one_world_tree_)
{
  for (size_t w = 0; w < propagators_.size(); ++w)
    world_memory_.push_back(std::make_unique<BumpArena>());
  specs_.approximateSolutions = true;
  declareParam<double>("goal_bias", this, &BatchPDST::setGoalBias, &BatchPDST::getGoalBias, "0.:.05:1.");
}

BatchPDST::~BatchPDST() { freeMemory(); }

void BatchPDST::setup()
{
  ompl::base::Planner::setup();
  ompl::tools::SelfConfig config(si_, getName());
  config.configureProjectionEvaluator(projection_);
  if (!projection_->hasBounds())
    projection_->inferBounds();
  if (!projection_->hasBounds())
    throw ompl::Exception("PDST requires a projection evaluator that specifies bounds for the projected space");
  freeMemory();
  partition_ = std::make_unique<Cell>(1.0, projection_->getBounds(), 0);
  last_goal_ = nullptr;
  ExpansionPipeline::setUp(propagators_);
}

void BatchPDST::clear()
{
  ompl::base::Planner::clear();
  sampler_.reset();
  control_sampler_.reset();
  iteration_ = 1;
  last_goal_ = nullptr;
  freeMemory();
  partition_ = std::make_unique<Cell>(1.0, projection_->getBounds(), 0);
}

void BatchPDST::freeMemory()
{
  for (const Trajectory* t : trajectories_)
  {
    if (t->end != t->start)
      si_->freeState(t->end);
    si_->freeState(t->start);
    if (t->control)
      siC_->freeControl(t->control);
  }
  trajectories_.clear();
  kept_bytes_ = 0;
  keeping_states_ = true;
  heap_.clear();
  partition_.reset();
  tree_memory_.clear();
  for (auto& memory : world_memory_)
    memory->clear();
}

BatchPDST::Trajectory* BatchPDST::addRoot(const ompl::base::State* state)
{
  auto* root = tree_memory_.make<Trajectory>();
  root->start = si_->cloneState(state);
  root->end = root->start;
  const unsigned int dimensions = projection_->getDimension();
  auto* projection = static_cast<double*>(tree_memory_.allocate(dimensions * sizeof(double)));
  projection_->project(root->start, Eigen::Map<Eigen::VectorXd>(projection, dimensions));
  root->projections = projection;
  auto* segment = tree_memory_.make<Segment>();
  segment->trajectory = root;
  partition_->add(segment);  // as OMPL's PDST: the root cell, without stabbing
  heap_.insert(segment);
  trajectories_.push_back(root);
  return root;
}

void BatchPDST::updateHeap(Segment* segment)
{
  if (segment->heap_position != Segment::kNotInHeap)
    heap_.update(segment);
  else
    heap_.insert(segment);
}

void BatchPDST::addSegment(Segment* segment, Cell* cell)
{
  const unsigned int dimensions = projection_->getDimension();
  const auto projection = [&](unsigned int step) {
    return segment->trajectory->projections + static_cast<size_t>(step) * dimensions;
  };
  const unsigned int steps = segment->steps;
  if (steps <= 1)
  {
    cell->stab(projection(segment->offset + steps))->add(segment);
    updateHeap(segment);
    return;
  }
  // the cells of the states after its first step and before its last decide, as in OMPL's PDST, whose loop runs
  // while its step count stays below the remaining segment's steps
  const unsigned int first = segment->offset;
  Cell* previous = nullptr;
  for (unsigned int i = 0, duration = 0; i + 1 < segment->steps; ++i, ++duration)
  {
    Cell* here = cell->stab(projection(first + i + 1));
    if (duration > 0 && here != previous)
    {
      auto* piece = tree_memory_.make<Segment>();
      piece->trajectory = segment->trajectory;
      piece->offset = segment->offset;
      piece->steps = duration;
      piece->priority = segment->priority;
      previous->add(piece);
      updateHeap(piece);
      segment->offset += duration;
      segment->steps -= duration;
      duration = 0;
    }
    previous = here;
  }
  previous->add(segment);
  updateHeap(segment);
}

void BatchPDST::stateAlong(const Trajectory& trajectory, unsigned int steps, ompl::base::State* state,
                           const ompl::control::SpaceInformation& world) const
{
  if (steps == trajectory.steps)
    si_->copyState(state, trajectory.end);
  else if (steps > 0 && trajectory.states)
  {
    const size_t values = si_->getStateDimension();
    std::copy_n(trajectory.states + (steps - 1) * values, values, stateValues(state));
  }
  else
    world.propagate(trajectory.start, trajectory.control, static_cast<int>(steps), state);
}

void BatchPDST::sampleControl(Expansion& e)
{
  // as the directed control sampler of OMPL's PDST samples one: from the state, after the previous control
  const ompl::control::Control* previous = e.from->control;
  if (state_free_controls_)
    previous ? control_sampler_->sampleNext(e.control, previous) : control_sampler_->sample(e.control);
  else if (previous)
    control_sampler_->sampleNext(e.control, previous, e.branch);
  else
    control_sampler_->sample(e.control, e.branch);
  e.steps = control_sampler_->sampleStepCount(siC_->getMinControlDuration(), siC_->getMaxControlDuration());
}

void BatchPDST::select(Expansion& e)
{
  Segment* selected = heap_.top();
  selected->priority = selected->priority * 2.0 + 1.0;
  heap_.update(selected);
  e.selected = selected;
}

BatchPDST::Branch BatchPDST::drawAlong(const Segment& segment, bool goal_sampleable, RandomStream& random) const
{
  // OMPL's uniformInt, and the number of the goal bias by which OMPL's PDST picks its target: one uniform number each
  unsigned int along = segment.steps;
  if (segment.steps > 1)
  {
    along = static_cast<unsigned int>(random.rng.uniformInt(1, static_cast<int>(segment.steps)));
    ++random.count;
  }
  if (goal_sampleable)
  {
    random.rng.uniform01();
    ++random.count;
  }
  return {segment.trajectory, segment.offset + along};
}

void BatchPDST::draw(Expansion& e, bool goal_sampleable, const ompl::control::SpaceInformation& world)
{
  e.propagate_again = false;
  e.cut_short.store(false, std::memory_order_relaxed);
  if (one_world_tree_)
  {
    // the segment the expansions in flight will leave on top: each halves its segment's cell, and those not
    // selected yet double their segment's priority (their new motions are not known)
    halvings_.clear();
    for (const Expansion* f : in_flight_)
      halvings_.push_back(f->selected ? SegmentHeap::Halving{f->selected->cell, nullptr}
                                      : SegmentHeap::Halving{f->predicted->cell, f->predicted});
    e.predicted = heap_.topOnce(halvings_);
    e.selected = nullptr;
    static_cast<Branch&>(e) = drawAlong(*e.predicted, goal_sampleable, random_);
    e.count_after = random_.count;
    in_flight_.push_back(&e);
    if (in_flight_.size() == 1)
      selectInOrder(e, goal_sampleable);
  }
  else
  {
    select(e);
    static_cast<Branch&>(e) = drawAlong(*e.selected, goal_sampleable, random_);
  }
  if (!state_free_controls_)
    stateAlong(*e.from, e.branch_step, e.branch, world);
  sampleControl(e);
  if (halves_at_draw_)  // the draws that follow before this one is added see the cell halved
    subdivide(e.selected->cell);
}

void BatchPDST::redraw(Expansion& e, const Branch& branch)
{
  const Branch& drawn = e.propagate_again ? e.redrawn : static_cast<const Branch&>(e);
  if (branch == drawn)
    return;
  e.redrawn = branch;
  e.propagate_again = true;
  e.cut_short.store(true, std::memory_order_relaxed);
}

void BatchPDST::selectInOrder(Expansion& e, bool goal_sampleable)
{
  select(e);
  const Branch in_order = drawAlong(*e.selected, goal_sampleable, *in_order_);
  const bool as_drawn = e.selected == e.predicted && in_order_->count == e.count_after;
  redraw(e, in_order);
  if (as_drawn)
    return;
  // the draws in flight after e were predicted from another selection or random numbers: predicted again from e's,
  // with the random numbers that follow e's in one world's order
  RandomStream ahead = *in_order_;
  halvings_.assign(1, {e.selected->cell, nullptr});
  for (size_t i = 1; i < in_flight_.size(); ++i)
  {
    Expansion& f = *in_flight_[i];
    f.predicted = heap_.topOnce(halvings_);
    redraw(f, drawAlong(*f.predicted, goal_sampleable, ahead));
    f.count_after = ahead.count;
    halvings_.push_back({f.predicted->cell, f.predicted});
  }
  random_ = ahead;
}

bool BatchPDST::takeRedrawn(Expansion& e)
{
  if (!e.propagate_again)
    return false;
  static_cast<Branch&>(e) = e.redrawn;
  e.propagate_again = false;
  e.cut_short.store(false, std::memory_order_relaxed);
  return true;
}

void BatchPDST::subdivide(Cell* cell)
{
  cell->subdivide(projection_->getDimension());
  std::vector<Segment*> inside;
  inside.swap(cell->segments);
  for (Segment* s : inside)
    addSegment(s, cell);
}

void BatchPDST::propagate(Expansion& e, const ompl::control::SpaceInformation& world) const
{
  if (state_free_controls_)
    stateAlong(*e.from, e.branch_step, e.branch, world);
  // the projections and kept states go straight to the world's memory, where the motion keeps them once added
  const unsigned int dimensions = projection_->getDimension();
  const size_t values = si_->getStateDimension();
  const bool keeping = keeping_states_.load(std::memory_order_relaxed);
  const size_t projection_values = static_cast<size_t>(e.steps + 1) * dimensions;
  BumpArena& memory = worldMemory(world);
  auto* room = static_cast<double*>(
      memory.room((projection_values + (keeping ? static_cast<size_t>(e.steps) * values : 0)) * sizeof(double)));
  e.projections = room;
  e.states = keeping ? room + projection_values : nullptr;
  const auto project = [&](const ompl::base::State* state, unsigned int step) {
    projection_->project(state,
                         Eigen::Map<Eigen::VectorXd>(room + static_cast<size_t>(step) * dimensions, dimensions));
  };
  const auto keep = [&](const ompl::base::State* state, unsigned int step) {
    if (keeping)
      std::copy_n(stateValues(state), values, e.states + static_cast<size_t>(step - 1) * values);
  };
  project(e.branch, 0);
  // OMPL's propagateWhileValid, a step at a time, keeping each state's projection
  e.valid_steps = 0;
  const auto& propagator = *world.getStatePropagator();
  const double step = world.getPropagationStepSize();
  bool cut_short = false;
  if (e.steps > 0)
  {
    propagator.propagate(e.branch, e.control, step, e.end);
    if (world.isValid(e.end))
    {
      project(e.end, 1);
      keep(e.end, 1);
      e.valid_steps = 1;
      for (unsigned int i = 1; i < e.steps; ++i)
      {
        if (e.cut_short.load(std::memory_order_relaxed))
        {
          cut_short = true;
          break;
        }
        propagator.propagate(e.end, e.control, step, e.scratch);
        if (!world.isValid(e.scratch))
          break;
        std::swap(e.end, e.scratch);
        project(e.end, i + 1);
        keep(e.end, i + 1);
        e.valid_steps = i + 1;
      }
    }
  }
  if (e.valid_steps == 0)
    si_->copyState(e.end, e.branch);
  // cut short, it is propagated again; shorter than the shortest duration, it is not added: nothing reads what it
  // wrote, so its room is the next propagation's in this world
  const size_t written = projection_values + (keeping ? static_cast<size_t>(e.valid_steps) * values : 0);
  memory.keep(!cut_short && lastsTheShortestDuration(e) ? written * sizeof(double) : 0);
}

bool BatchPDST::lastsTheShortestDuration(const Expansion& e) const
{
  return e.valid_steps >= siC_->getMinControlDuration();
}

BumpArena& BatchPDST::worldMemory(const ompl::control::SpaceInformation& world) const
{
  for (size_t w = 0; w < propagators_.size(); ++w)
    if (propagators_[w].get() == &world)
      return *world_memory_[w];
  throw std::logic_error("BatchPDST: a propagation in a world that is not one of its propagators'");
}

bool BatchPDST::add(Expansion& e, ompl::base::Goal& goal, bool goal_sampleable, Progress& progress)
{
  if (!one_world_tree_)
    return addMotion(e, goal, progress);
  in_flight_.pop_front();
  const bool reached = addMotion(e, goal, progress);
  if (!reached && !in_flight_.empty() && !in_flight_.front()->selected)
    selectInOrder(*in_flight_.front(), goal_sampleable);
  return reached;
}

bool BatchPDST::addMotion(Expansion& e, ompl::base::Goal& goal, Progress& progress)
{
  if (!lastsTheShortestDuration(e))
    return false;
  auto* added = tree_memory_.make<Trajectory>();
  added->start = si_->cloneState(e.branch);
  added->end = si_->cloneState(e.end);
  added->control = siC_->cloneControl(e.control);
  added->steps = e.valid_steps;
  added->projections = e.projections;
  const size_t kept_bytes = static_cast<size_t>(e.valid_steps) * si_->getStateDimension() * sizeof(double);
  if (e.states && kept_bytes_ + kept_bytes <= kKeptStatesBudget)
  {
    added->states = e.states;
    kept_bytes_ += kept_bytes;
  }
  else if (e.states)
    keeping_states_.store(false, std::memory_order_relaxed);
  added->parent = e.from;
  added->branch_step = e.branch_step;
  trajectories_.push_back(added);

  auto* segment = tree_memory_.make<Segment>();
  segment->trajectory = added;
  segment->steps = added->steps;
  segment->priority = ++iteration_;
  addSegment(segment, partition_.get());

  double distance = 0.0;
  if (progress.record(added, goal.isSatisfied(added->end, &distance), distance))
    return true;
  if (!halves_at_draw_)  // as OMPL's PDST: the selected segment's cell halved after the addition
    subdivide(e.selected->cell);
  return false;
}

std::shared_ptr<ompl::control::PathControl> BatchPDST::pathTo(const Trajectory* end) const
{
  std::vector<const Trajectory*> chain;
  for (const Trajectory* t = end; t; t = t->parent)
    chain.push_back(t);
  const double dt = siC_->getPropagationStepSize();
  auto path = std::make_shared<ompl::control::PathControl>(
      std::static_pointer_cast<ompl::control::SpaceInformation>(si_));
  path->append(chain.back()->start);
  // from each trajectory's start along it to where the next one branches off, then along the last to its end
  for (size_t i = chain.size() - 1; i > 0; --i)
  {
    const Trajectory* along = chain[i];
    const Trajectory* next = chain[i - 1];
    if (along->parent)
      path->append(next->start, along->control, next->branch_step * dt);
  }
  if (end->parent)
    path->append(end->end, end->control, end->steps * dt);
  return path;
}

ompl::base::PlannerStatus BatchPDST::solve(const ompl::base::PlannerTerminationCondition& ptc)
{
  checkValidity();
  partition_->bounds = projection_->getBounds();
  ompl::base::Goal* goal = pdef_->getGoal().get();
  const bool goal_sampleable = dynamic_cast<ompl::base::GoalSampleableRegion*>(goal) != nullptr;
  if (!sampler_)  // as OMPL's PDST, whose targets it samples: the seed it takes comes before the control sampler's
    sampler_ = si_->allocStateSampler();
  if (!control_sampler_)
    control_sampler_ = siC_->allocControlSampler();

  Progress progress;
  if (last_goal_)
  {
    if (goal->isSatisfied(last_goal_->end, &progress.closest_distance))
      return ompl::base::PlannerStatus::EXACT_SOLUTION;
    progress.closest = last_goal_;
  }
  while (const ompl::base::State* start = pis_.nextStart())
    addRoot(start);
  if (heap_.empty())
    return control_tree::invalidStart(*this);

  const ExpansionPipeline pipeline(propagators_, interchangeable_worlds_);
  std::vector<Expansion> slots(pipeline.slots());
  for (auto& e : slots)
  {
    e.branch = si_->allocState();
    e.control = siC_->allocControl();
    e.end = si_->allocState();
    e.scratch = si_->allocState();
  }
  in_flight_.clear();
  if (one_world_tree_)
    in_order_ = random_;
  ExpansionPipeline::Steps steps;
  if (one_world_tree_)  // the expansions in flight, each drawn from the segment those before it leave on top
    steps.window = [&] { return kOneWorldTreeInFlightPerWorld * pipeline.worlds(); };
  else
    steps.window = [&] { return pipeline.window(trajectories_.size()); };
  steps.draw = [&](size_t i, const ompl::control::SpaceInformation& world) { draw(slots[i], goal_sampleable, world); };
  steps.propagate = [&](size_t i, const ompl::control::SpaceInformation& world) { propagate(slots[i], world); };
  steps.add = [&](size_t i) { return add(slots[i], *goal, goal_sampleable, progress); };
  if (one_world_tree_)
  {
    steps.revise = [&](size_t i) { return takeRedrawn(slots[i]); };
    steps.revise_within_window = true;
    steps.revise_ahead = steps.revise;
  }
  const size_t drawn_again = pipeline.run(steps, ptc);
  in_flight_.clear();
  if (one_world_tree_)  // the draws after the goal were not one world's
    random_ = *in_order_;
  for (auto& e : slots)
  {
    si_->freeState(e.branch);
    siC_->freeControl(e.control);
    si_->freeState(e.end);
    si_->freeState(e.scratch);
  }

  const bool approximate = progress.solution == nullptr;
  const Trajectory* end = progress.end();
  OMPL_INFORM("%s: Created %u motions of %u segments (%zu expansions drawn again)", getName().c_str(),
              static_cast<unsigned int>(trajectories_.size()), static_cast<unsigned int>(heap_.size()), drawn_again);
  if (!end)
    return ompl::base::PlannerStatus::TIMEOUT;
  last_goal_ = end;
  pdef_->addSolutionPath(pathTo(end), approximate, progress.closest_distance, getName());
  return {true, approximate};
}

void BatchPDST::getPlannerData(ompl::base::PlannerData& data) const
{
  ompl::base::Planner::getPlannerData(data);
  const double dt = siC_->getPropagationStepSize();
  if (last_goal_)
    data.addGoalVertex(ompl::base::PlannerDataVertex(last_goal_->end));
  // the vertices of OMPL's PDST: each motion's start and end; its edges but the root's zero-step ones
  for (const Trajectory* t : trajectories_)
  {
    if (!t->parent)
    {
      data.addStartVertex(ompl::base::PlannerDataVertex(t->end));
      continue;
    }
    const ompl::base::PlannerDataVertex start(t->start), end(t->end);
    if (data.hasControls())
      data.addEdge(start, end, ompl::control::PlannerDataEdgeControl(t->control, t->steps * dt));
    else
      data.addEdge(start, end);
    if (!t->parent->parent)
      continue;
    const ompl::base::PlannerDataVertex branch_from(t->parent->start);
    if (data.hasControls())
      data.addEdge(branch_from, start, ompl::control::PlannerDataEdgeControl(t->parent->control, t->branch_step * dt));
    else
      data.addEdge(branch_from, start);
  }
}

}  // namespace ontological_planner::core
