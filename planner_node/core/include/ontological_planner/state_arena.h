#ifndef ONTOLOGICAL_PLANNER_STATE_ARENA_H
#define ONTOLOGICAL_PLANNER_STATE_ARENA_H

#include "ontological_planner/bump_arena.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cstddef>
#include <mutex>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The memory of the states of one real-vector state space: blocks of one size, each a state and its values,
 * carved from chunks that are mapped with their pages present, and reused once freed.
 *
 * A state of a world with many bodies spans pages (13 doubles a body: 6.8 kB with 64 bodies), and a planner touches
 * fresh ones as its tree grows. On a virtual machine a page fault costs about 10 us, while mapping a chunk with its
 * pages present costs under 1 us a page: the planner pays the second (the chunks of a BumpArena).
 *
 * Each block records its arena, so a state may be freed by another space than the one that allocated it (racing and
 * batch planners propagate with spaces of their own). The arena lives until the space has released it and the last
 * of its states is freed, and then gives its chunks back.
 */
class StateArena
{
public:
  /** \brief An arena for states of `dimension` values. */
  static StateArena* create(unsigned int dimension);

  /** \brief A state with uninitialised values. Thread-safe. */
  ompl::base::State* allocate();

  /** \brief Gives back a state that an arena allocated, to that arena. Thread-safe. */
  static void free(ompl::base::State* state);

  /** \brief The owner no longer allocates: the arena deletes itself with its last state. */
  void release();

  /** \brief Bytes mapped for states so far. */
  size_t mappedBytes() const;

  StateArena(const StateArena&) = delete;
  StateArena& operator=(const StateArena&) = delete;

private:
  explicit StateArena(unsigned int dimension);
  ~StateArena();

  void giveBack(char* block);
  bool finished() const { return released_ && live_ == 0; }

  const size_t block_bytes_;
  mutable std::mutex mutex_;
  std::vector<char*> free_;
  BumpArena chunks_;  ///< where blocks never handed out before are carved from
  size_t live_ = 0;
  bool released_ = false;
};

}  // namespace ontological_planner::core

#endif
