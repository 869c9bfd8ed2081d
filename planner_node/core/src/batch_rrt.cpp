#include "ontological_planner/batch_rrt.h"

#include "ontological_planner/control_tree.h"

#include <ompl/tools/config/SelfConfig.h>

#include <algorithm>
#include <atomic>
#include <numeric>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

namespace ontological_planner::core
{
namespace
{
/**
 * Runs job(0) .. job(n - 1) at once: job 0 on the calling thread, job w on worker thread w. The workers live as
 * long as the object and spin between batches with the CPU's pause (a batch takes a fraction of a millisecond,
 * about what waking a sleeping thread costs, and a yield is a system call); they yield when no batch comes for a
 * few milliseconds. The first exception a job throws is thrown again by run().
 */
class ParallelJobs
{
public:
  explicit ParallelJobs(unsigned int n)
  {
    for (unsigned int w = 1; w < n; ++w)
      threads_.emplace_back([this, w] { serve(w); });
  }

  ~ParallelJobs()
  {
    stopping_ = true;
    for (auto& thread : threads_)
      thread.join();
  }

  ParallelJobs(const ParallelJobs&) = delete;
  ParallelJobs& operator=(const ParallelJobs&) = delete;

  void run(const std::function<void(unsigned int)>& job)
  {
    job_ = &job;
    pending_.store(static_cast<unsigned int>(threads_.size()));
    batch_.fetch_add(1);
    guarded(job, 0);
    for (unsigned int spins = 0; pending_.load() != 0;)
      pause(spins);
    if (failure_)
      std::rethrow_exception(std::exchange(failure_, nullptr));
  }

private:
  /** A wait of a spin loop: the CPU's pause while a batch is likely to come soon, then the scheduler's yield. */
  static void pause(unsigned int& spins)
  {
    static_cast<void>(spins);  // counted where the CPU has a pause
#if defined(__x86_64__) || defined(__i386__)
    if (++spins < kSpinsBeforeYield)
    {
      __builtin_ia32_pause();
      return;
    }
#endif
    std::this_thread::yield();
  }

  static constexpr unsigned int kSpinsBeforeYield = 1U << 16;  ///< a few milliseconds of pauses

  void serve(unsigned int w)
  {
    unsigned long seen = 0;
    while (true)
    {
      unsigned long batch = batch_.load();
      for (unsigned int spins = 0; batch == seen && !stopping_; batch = batch_.load())
        pause(spins);
      if (stopping_)
        return;
      seen = batch;
      guarded(*job_, w);
      pending_.fetch_sub(1);
    }
  }

  void guarded(const std::function<void(unsigned int)>& job, unsigned int w)
  {
    try
    {
      job(w);
    }
    catch (...)
    {
      const std::lock_guard<std::mutex> lock(failure_mutex_);
      if (!failure_)
        failure_ = std::current_exception();
    }
  }

  std::vector<std::thread> threads_;
  std::atomic<const std::function<void(unsigned int)>*> job_{nullptr};
  std::atomic<unsigned long> batch_{0};
  std::atomic<unsigned int> pending_{0};
  std::atomic<bool> stopping_{false};
  std::mutex failure_mutex_;
  std::exception_ptr failure_;
};
}  // namespace

void BatchRRT::longestFirst(const std::vector<Expansion>& batch, size_t size, std::vector<size_t>& order)
{
  order.resize(size);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return batch[a].steps > batch[b].steps; });
}

void BatchRRT::share(const std::vector<Expansion>& batch, const std::vector<size_t>& order,
                     std::vector<std::vector<size_t>>& shares)
{
  // longest first, each to the least loaded worker (the lowest on a tie): a balance set by the draws alone
  std::vector<unsigned int> load(shares.size(), 0);
  for (auto& share : shares)
    share.clear();
  for (const size_t i : order)
  {
    const auto w = static_cast<size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    shares[w].push_back(i);
    load[w] += batch[i].steps;
  }
}

BatchRRT::BatchRRT(const ompl::control::SpaceInformationPtr& si,
                   std::vector<ompl::control::SpaceInformationPtr> propagators, bool interchangeable_worlds)
  : ompl::base::Planner(si, "RRT")
  , siC_(si.get())
  , propagators_(std::move(propagators))
  , interchangeable_worlds_(interchangeable_worlds)
{
  if (propagators_.empty())
    propagators_.push_back(si);
  if (propagators_.front() != si)
    throw std::invalid_argument("BatchRRT: the first propagator must be the planner's own space information");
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
    nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
  nn_->setDistanceFunction([this](const Motion* a, const Motion* b) { return si_->distance(a->state, b->state); });
  for (const auto& propagator : propagators_)
    if (!propagator->isSetup())
      propagator->setup();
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

void BatchRRT::draw(Expansion& e, ompl::base::State* target, ompl::base::GoalSampleableRegion* goal)
{
  if (goal && rng_.uniform01() < goal_bias_ && goal->canSample())
    goal->sampleGoal(target);
  else
    sampler_->sampleUniform(target);
  Motion probe;
  probe.state = target;
  e.nearest = nn_->nearest(&probe);
  control_sampler_->sampleNext(e.control, e.nearest->control, e.nearest->state);
  e.steps = control_sampler_->sampleStepCount(siC_->getMinControlDuration(), siC_->getMaxControlDuration());
}

void BatchRRT::propagate(Expansion& e, unsigned int worker) const
{
  const auto& propagator = *propagators_[worker];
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

bool BatchRRT::add(Expansion& e, ompl::base::Goal& goal, Motion*& solution, Motion*& closest, double& closest_distance)
{
  const bool added = e.valid_steps >= siC_->getMinControlDuration();
  // one motion per kept state: the propagation's end, or with intermediate states every valid step's
  const size_t kept = !added ? 0 : intermediate_states_ ? e.valid_steps : 1;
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
    double distance = 0.0;
    solved = goal.isSatisfied(motion->state, &distance);
    if (solved)
    {
      solution = motion;
      closest_distance = distance;
    }
    else if (distance < closest_distance)
    {
      closest_distance = distance;
      closest = motion;
    }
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
  {
    OMPL_ERROR("%s: There are no valid initial states!", getName().c_str());
    return ompl::base::PlannerStatus::INVALID_START;
  }
  if (!sampler_)
    sampler_ = si_->allocStateSampler();
  if (!control_sampler_)
    control_sampler_ = siC_->allocControlSampler();

  const auto workers = static_cast<unsigned int>(propagators_.size());
  const size_t largest = workers == 1 ? 1 : workers * kExpansionsPerWorker;
  std::vector<Expansion> batch(largest);
  size_t size = 1;  // of this iteration's batch
  for (auto& e : batch)
    e.control = siC_->allocControl();
  std::vector<std::vector<size_t>> shares(workers);
  std::vector<size_t> order;
  ompl::base::State* target = si_->allocState();
  Motion* solution = nullptr;
  Motion* closest = nullptr;
  double closest_distance = std::numeric_limits<double>::infinity();
  ParallelJobs jobs(workers);
  std::atomic<size_t> next{0};  // with interchangeable worlds: the next expansion of `order` to propagate
  const std::function<void(unsigned int)> propagateShare = [&](unsigned int w) {
    if (!interchangeable_worlds_)
      for (const size_t i : shares[w])
        propagate(batch[i], w);
    else
      for (size_t i = next.fetch_add(1); i < order.size(); i = next.fetch_add(1))
        propagate(batch[order[i]], w);
  };
  while (!ptc && !solution)
  {
    if (workers > 1)
      size = std::clamp<size_t>(nn_->size() / kTreeStatesPerExpansion, workers, largest);
    for (size_t i = 0; i < size; ++i)
      draw(batch[i], target, goal_s);
    if (workers == 1)
      propagate(batch.front(), 0);
    else
    {
      longestFirst(batch, size, order);
      if (!interchangeable_worlds_)
        share(batch, order, shares);
      next = 0;
      jobs.run(propagateShare);
    }
    for (size_t i = 0; i < size; ++i)
      if (add(batch[i], *goal, solution, closest, closest_distance))
        break;
    for (auto& e : batch)  // expansions after the solution
    {
      for (auto* state : e.states)
        si_->freeState(state);
      e.states.clear();
    }
  }
  for (auto& e : batch)
    siC_->freeControl(e.control);
  si_->freeState(target);

  const bool approximate = solution == nullptr;
  Motion* end = approximate ? closest : solution;
  if (end == nullptr)
    return ompl::base::PlannerStatus::TIMEOUT;
  last_goal_motion_ = end;
  const auto path = control_tree::pathTo(std::static_pointer_cast<ompl::control::SpaceInformation>(si_), end);
  pdef_->addSolutionPath(path, approximate, closest_distance, getName());
  OMPL_INFORM("%s: Created %u states", getName().c_str(), nn_->size());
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
