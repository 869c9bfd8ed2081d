#include "ontological_planner/expansion_pipeline.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

namespace ontological_planner::core
{
namespace
{
constexpr unsigned int kSpinsBeforeYield = 1U << 12;  ///< about a millisecond of pauses

/** A wait of a spin loop: the CPU's pause for a while (an expansion takes a fraction of a millisecond, about what
 * waking a sleeping thread costs), then the scheduler's yield. */
void pause(unsigned int& spins)
{
#if defined(__x86_64__) || defined(__i386__)
  if (++spins < kSpinsBeforeYield)
  {
    __builtin_ia32_pause();
    return;
  }
#else
  static_cast<void>(spins);
#endif
  std::this_thread::yield();
}

/** The order lock. It is held for a draw or an addition, microseconds, so a thread that wants it waits in pause()
 * instead of sleeping in the kernel, whose wake-up costs about as much as a propagation (a virtual machine's
 * halted core). */
class OrderLock
{
public:
  void lock()
  {
    for (unsigned int spins = 0; locked_.exchange(true, std::memory_order_acquire);)
      while (locked_.load(std::memory_order_relaxed))
        pause(spins);
  }
  void unlock() { locked_.store(false, std::memory_order_release); }

private:
  std::atomic<bool> locked_{false};
};

/** One run(): what its threads share. */
class Pipeline
{
public:
  Pipeline(const ExpansionPipeline::Steps& steps, const ompl::base::PlannerTerminationCondition& ptc,
           const std::vector<ompl::control::SpaceInformationPtr>& worlds, bool interchangeable_worlds, size_t slots)
    : steps_(steps)
    , ptc_(ptc)
    , worlds_(worlds)
    , interchangeable_worlds_(interchangeable_worlds)
    , slots_(slots)
    , slot_states_(slots)
  {
  }

  /** Runs the threads; returns how many expansions were propagated again. */
  size_t run()
  {
    std::vector<std::thread> threads;
    for (unsigned int w = 1; w < worlds_.size(); ++w)
      threads.emplace_back([this, w] { guarded(w); });
    guarded(0);
    for (auto& thread : threads)
      thread.join();
    if (failure_)
      std::rethrow_exception(failure_);
    for (; !reached_ && added_ < drawn_; ++added_)  // the expansions in flight when ptc stopped the draws
      reached_ = revisedAndAdded(added_ % slots_, *worlds_.front());
    return revised_;
  }

private:
  enum SlotState : int
  {
    kInFlight,
    kPropagated,
    kFailed
  };

  void guarded(unsigned int w)
  {
    try
    {
      work(w);
    }
    catch (...)
    {
      const std::lock_guard<std::mutex> lock(failure_mutex_);
      if (!failure_)
        failure_ = std::current_exception();
      stopping_ = true;
    }
  }

  /** Thread w's loop: the next draw (after the additions it must follow), then its propagation. */
  void work(unsigned int w)
  {
    const ompl::control::SpaceInformation& world = *worlds_[w];
    const auto n = static_cast<unsigned int>(worlds_.size());
    while (true)
    {
      size_t slot = 0;
      {
        std::unique_lock<OrderLock> lock(order_);
        for (unsigned int spins = 0; !interchangeable_worlds_ && !stopping_ && drawn_ % n != w;)
        {
          lock.unlock();  // expansion k is world k mod n's
          pause(spins);
          lock.lock();
        }
        std::optional<size_t> again;
        if (stopping_ || !addUpTo(drawn_, again))
          return;
        if (again)
          slot = *again;  // a revised draw, propagated again by this thread while the others go on
        else
        {
          if (ptc_)
          {
            stopping_ = true;
            return;
          }
          slot = drawn_ % slots_;
          steps_.draw(slot, world);
          slot_states_[slot].store(kInFlight, std::memory_order_relaxed);
          ++drawn_;
        }
      }
      try
      {
        steps_.propagate(slot, world);
      }
      catch (...)
      {
        slot_states_[slot].store(kFailed, std::memory_order_release);
        throw;
      }
      slot_states_[slot].store(kPropagated, std::memory_order_release);
    }
  }

  /** While the expansion to add next is in flight: a propagated one after it that the planner drew again ahead of
   * its turn (again: its slot, in flight again); false if none. */
  bool revisedAhead(std::optional<size_t>& again)
  {
    if (!steps_.revise_ahead)
      return false;
    for (size_t k = added_ + 1; k < drawn_; ++k)
    {
      const size_t slot = k % slots_;
      if (slot_states_[slot].load(std::memory_order_acquire) == kPropagated && steps_.revise_ahead(slot))
      {
        slot_states_[slot].store(kInFlight, std::memory_order_relaxed);
        ++revised_;
        again = slot;
        return true;
      }
    }
    return false;
  }

  /** Adds a propagated slot's expansion, propagated again in world first if the planner revises its draw; true
   * when it reaches the goal. After the threads. */
  bool revisedAndAdded(size_t slot, const ompl::control::SpaceInformation& world)
  {
    if (steps_.revise && steps_.revise(slot))
    {
      steps_.propagate(slot, world);
      ++revised_;
    }
    return steps_.add(slot);
  }

  /** Adds, in order, the expansions the draw of expansion k follows; false when the run is to stop. Holds the
   * order lock; waits for expansions other threads still propagate; stops at an expansion whose draw the planner
   * revises, to be propagated again (again: its slot, in flight again) before it is added. */
  bool addUpTo(size_t k, std::optional<size_t>& again)
  {
    // with revised draws the tree does not depend on when a draw happens: every propagated expansion is added
    // as soon as those before it are, and a draw waits for a free slot only
    const bool revised = static_cast<bool>(steps_.revise);
    const size_t window =
        revised && !steps_.revise_within_window ? slots_ : std::clamp<size_t>(steps_.window(), 1, slots_);
    for (; added_ < k; ++added_)
    {
      const size_t slot = added_ % slots_;
      const bool needed = added_ + window <= k;
      int state = kInFlight;
      for (unsigned int spins = 0; (state = slot_states_[slot].load(std::memory_order_acquire)) == kInFlight;)
      {
        if (!needed)
          return true;
        if (revisedAhead(again))
          return true;
        pause(spins);
      }
      if (!needed && !revised)
        return true;
      if (state == kFailed)
      {
        stopping_ = true;
        return false;
      }
      if (steps_.revise && steps_.revise(slot))
      {
        slot_states_[slot].store(kInFlight, std::memory_order_relaxed);
        ++revised_;
        again = slot;
        return true;
      }
      if (steps_.add(slot))
      {
        ++added_;
        reached_ = true;
        stopping_ = true;
        return false;
      }
    }
    return true;
  }

  const ExpansionPipeline::Steps& steps_;
  const ompl::base::PlannerTerminationCondition& ptc_;  ///< asked under the order lock, before each draw
  const std::vector<ompl::control::SpaceInformationPtr>& worlds_;
  const bool interchangeable_worlds_;
  const size_t slots_;
  std::vector<std::atomic<int>> slot_states_;
  OrderLock order_;  ///< held while drawing and adding; guards what follows
  size_t drawn_{0};
  size_t added_{0};
  size_t revised_{0};  ///< expansions propagated again
  bool reached_{false};
  std::atomic<bool> stopping_{false};
  std::mutex failure_mutex_;
  std::exception_ptr failure_;
};
}  // namespace

ExpansionPipeline::ExpansionPipeline(const std::vector<ompl::control::SpaceInformationPtr>& propagators,
                                     bool interchangeable_worlds)
  : worlds_(propagators), interchangeable_worlds_(interchangeable_worlds)
{
  if (worlds_.empty())
    throw std::invalid_argument("ExpansionPipeline: no world to propagate in");
}

std::vector<ompl::control::SpaceInformationPtr>
ExpansionPipeline::worldsOf(const ompl::control::SpaceInformationPtr& si,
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

void ExpansionPipeline::setUp(const std::vector<ompl::control::SpaceInformationPtr>& worlds)
{
  for (const auto& world : worlds)
    if (!world->isSetup())
      world->setup();
}

size_t ExpansionPipeline::window(size_t tree_states) const
{
  if (worlds() == 1)
    return 1;
  return std::clamp<size_t>(tree_states / kTreeStatesPerExpansion, worlds(), slots());
}

size_t ExpansionPipeline::slots() const { return worlds() == 1 ? 1 : worlds() * kExpansionsPerWorld; }

size_t ExpansionPipeline::run(const Steps& steps, const ompl::base::PlannerTerminationCondition& ptc) const
{
  if (steps.revise && !interchangeable_worlds_)  // expansion k is world k mod n's: the adding thread's is another
    throw std::invalid_argument("ExpansionPipeline: revised draws need interchangeable worlds");
  return Pipeline(steps, ptc, worlds_, interchangeable_worlds_, slots()).run();
}

}  // namespace ontological_planner::core
