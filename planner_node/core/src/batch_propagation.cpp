#include "ontological_planner/batch_propagation.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace ontological_planner::core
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

BatchPropagation::BatchPropagation(const std::vector<ompl::control::SpaceInformationPtr>& propagators,
                                   bool interchangeable_worlds)
  : worlds_(propagators)
  , interchangeable_worlds_(interchangeable_worlds)
  , job_([this](unsigned int w) { propagateIn(w); })
{
  if (worlds_.empty())
    throw std::invalid_argument("BatchPropagation: no world to propagate in");
  shares_.resize(worlds_.size());
  jobs_ = std::make_unique<ParallelJobs>(worlds());
}

BatchPropagation::~BatchPropagation() = default;

std::vector<ompl::control::SpaceInformationPtr>
BatchPropagation::worldsOf(const ompl::control::SpaceInformationPtr& si,
                           std::vector<ompl::control::SpaceInformationPtr> propagators, const std::string& planner)
{
  if (propagators.empty())
    propagators.push_back(si);
  for (const auto& propagator : propagators)
    if (!propagator || propagator->getStateDimension() != si->getStateDimension() ||
        propagator->getControlSpace()->getDimension() != si->getControlSpace()->getDimension())
      throw std::invalid_argument(planner + ": a propagator over another world (states of " +
                                  std::to_string(propagator ? propagator->getStateDimension() : 0) +
                                  " values, the planner's of " + std::to_string(si->getStateDimension()) + ")");
  return propagators;
}

void BatchPropagation::setUp(const std::vector<ompl::control::SpaceInformationPtr>& worlds)
{
  for (const auto& world : worlds)
    if (!world->isSetup())
      world->setup();
}

size_t BatchPropagation::batchSize(size_t tree_states) const
{
  if (worlds() == 1)
    return 1;
  return std::clamp<size_t>(tree_states / kTreeStatesPerExpansion, worlds(), largestBatch());
}

size_t BatchPropagation::largestBatch() const { return worlds() == 1 ? 1 : worlds() * kExpansionsPerWorld; }

void BatchPropagation::run(const std::vector<unsigned int>& steps,
                           const std::function<void(size_t, const ompl::control::SpaceInformation&)>& propagate)
{
  if (worlds() == 1)
  {
    for (size_t i = 0; i < steps.size(); ++i)
      propagate(i, *worlds_.front());
    return;
  }
  longestFirst(steps, order_);
  if (!interchangeable_worlds_)
    share(steps, order_, shares_);
  next_ = 0;
  propagate_ = &propagate;
  jobs_->run(job_);
}

void BatchPropagation::propagateIn(unsigned int w)
{
  const auto& world = *worlds_[w];
  if (!interchangeable_worlds_)
    for (const size_t i : shares_[w])
      (*propagate_)(i, world);
  else
    for (size_t i = next_.fetch_add(1); i < order_.size(); i = next_.fetch_add(1))
      (*propagate_)(order_[i], world);
}

void BatchPropagation::longestFirst(const std::vector<unsigned int>& steps, std::vector<size_t>& order)
{
  order.resize(steps.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return steps[a] > steps[b]; });
}

void BatchPropagation::share(const std::vector<unsigned int>& steps, const std::vector<size_t>& order,
                             std::vector<std::vector<size_t>>& shares)
{
  // longest first, each to the least loaded world (the lowest on a tie): a balance set by the draws alone
  std::vector<unsigned int> load(shares.size(), 0);
  for (auto& share : shares)
    share.clear();
  for (const size_t i : order)
  {
    const auto w = static_cast<size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    shares[w].push_back(i);
    load[w] += steps[i];
  }
}

}  // namespace ontological_planner::core
