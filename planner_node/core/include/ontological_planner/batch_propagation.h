#ifndef ONTOLOGICAL_PLANNER_BATCH_PROPAGATION_H
#define ONTOLOGICAL_PLANNER_BATCH_PROPAGATION_H

#include <ompl/control/SpaceInformation.h>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ontological_planner::core
{
class ParallelJobs;

/**
 * \brief The worlds a batch planner (BatchRRT, BatchKPIECE1) propagates its expansions in, and who propagates
 * which expansion of a batch.
 *
 * The worlds are those of the propagators, the space informations of separate planning setups over the same
 * scene and knowledge; the first is the planner's own (propagators[0] the calling thread's, propagators[w]
 * worker thread w's). Propagation in
 * the others must touch nothing the planner's thread uses.
 *
 * Who propagates which expansion: with interchangeable worlds (a propagation's result is the same in any of
 * them), each thread takes the longest expansion not yet taken as it comes free; otherwise each thread gets a
 * fixed share, the longest first to the least loaded, by the drawn durations. Either way what an expansion
 * gives does not depend on the threads' timing.
 *
 * A batch holds one expansion per kTreeStatesPerExpansion tree states, at least one per world and at most
 * kExpansionsPerWorld per world: the draws of a batch miss each other's results, which matters less the larger
 * the tree (a tree that grows a path towards the goal, as knowledge leads it, is not slowed by 8 draws from
 * one tree state), and more expansions per world balance the threads better.
 *
 * An object starts the worker threads and stops them when it goes: make one for a solve(), not for a planner's
 * life (the workers spin between batches).
 */
class BatchPropagation
{
public:
  static constexpr unsigned int kExpansionsPerWorld = 4;       ///< at most, per batch
  static constexpr unsigned int kTreeStatesPerExpansion = 32;  ///< of a batch (chain_2/chain_3 runs: 32 beat 8, 16)

  BatchPropagation(const std::vector<ompl::control::SpaceInformationPtr>& propagators, bool interchangeable_worlds);

  /**
   * \brief A batch planner's worlds: propagators, or si's own world when there is none.
   * \throws std::invalid_argument for a propagator over another state space than si's (named by planner).
   */
  static std::vector<ompl::control::SpaceInformationPtr>
  worldsOf(const ompl::control::SpaceInformationPtr& si, std::vector<ompl::control::SpaceInformationPtr> propagators,
           const std::string& planner);
  /** \brief Sets up the worlds not set up yet (a planner's setup()). */
  static void setUp(const std::vector<ompl::control::SpaceInformationPtr>& worlds);
  ~BatchPropagation();
  BatchPropagation(const BatchPropagation&) = delete;
  BatchPropagation& operator=(const BatchPropagation&) = delete;

  unsigned int worlds() const { return static_cast<unsigned int>(worlds_.size()); }
  /** \brief The number of expansions of the next batch from a tree of tree_states states (1 with one world). */
  size_t batchSize(size_t tree_states) const;
  /** \brief The most expansions a batch holds. */
  size_t largestBatch() const;

  /**
   * \brief Runs propagate(i, world) once for each expansion i of a batch, steps[i] its drawn duration, at once
   * in the worlds; returns when all are done. The first exception thrown by one is thrown again.
   */
  void run(const std::vector<unsigned int>& steps,
           const std::function<void(size_t, const ompl::control::SpaceInformation&)>& propagate);

  /** \brief A batch's indices, longest duration first (the earliest drawn first on a tie). */
  static void longestFirst(const std::vector<unsigned int>& steps, std::vector<size_t>& order);
  /** \brief Fixed shares of a batch in that order, each expansion to the world with the fewest steps so far. */
  static void share(const std::vector<unsigned int>& steps, const std::vector<size_t>& order,
                    std::vector<std::vector<size_t>>& shares);

private:
  /** Thread w's part of the batch run() propagates. */
  void propagateIn(unsigned int w);

  std::vector<ompl::control::SpaceInformationPtr> worlds_;
  bool interchangeable_worlds_;
  const std::function<void(unsigned int)> job_;  ///< propagateIn, made once (ParallelJobs runs it per batch)
  std::vector<size_t> order_;
  std::vector<std::vector<size_t>> shares_;
  std::atomic<size_t> next_{0};  ///< with interchangeable worlds: the next expansion of order_ to propagate
  const std::function<void(size_t, const ompl::control::SpaceInformation&)>* propagate_{nullptr};  ///< run()'s
  std::unique_ptr<ParallelJobs> jobs_;  ///< last: its threads stop before what they use goes
};

}  // namespace ontological_planner::core

#endif
