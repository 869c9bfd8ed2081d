#ifndef ONTOLOGICAL_PLANNER_BUMP_ARENA_H
#define ONTOLOGICAL_PLANNER_BUMP_ARENA_H

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace ontological_planner::core
{
/** \brief bytes of fresh memory mapped with its pages present (a page fault on a virtual machine costs about 10 us,
 * a page mapped present under 1 us). \throws std::bad_alloc */
void* mapWithPagesPresent(size_t bytes);
/** \brief Gives back what mapWithPagesPresent mapped. */
void unmapPages(void* address, size_t bytes);

/**
 * \brief Memory handed out in order and given back all at once: what a planner's tree keeps until it is cleared
 * (BatchPDST's motions and segments, and the projections and states along them), and the chunks a StateArena carves
 * its blocks from.
 *
 * It is carved from chunks mapped with their pages present (mapWithPagesPresent), doubling from 256 kB to 8 MB; a
 * request larger than the next chunk gets a chunk of its own. Everything is 16-byte aligned. Not thread-safe.
 */
class BumpArena
{
public:
  BumpArena() = default;
  ~BumpArena();
  BumpArena(const BumpArena&) = delete;
  BumpArena& operator=(const BumpArena&) = delete;

  /** \brief bytes of uninitialised memory, valid until clear(). \throws std::bad_alloc */
  void* allocate(size_t bytes);

  /** \brief A T made from args; clear() does not destroy it, so T must need no destructor. */
  template <class T, class... Args>
  T* make(Args&&... args)
  {
    static_assert(std::is_trivially_destructible_v<T>, "BumpArena::make: clear() runs no destructor");
    static_assert(alignof(T) <= kAlignment, "BumpArena::make: over-aligned type");
    return new (allocate(sizeof(T))) T(std::forward<Args>(args)...);
  }

  /** \brief Room for up to bytes, uninitialised and not handed out until keep(): a request whose final size is
   * known only once it is written. The next room() or allocate() starts where keep() left off. */
  void* room(size_t bytes);
  /** \brief Hands out the first bytes of the last room() (at most its size). */
  void keep(size_t bytes);

  /** \brief Gives every chunk back; what was handed out is gone. */
  void clear();

  /** \brief Bytes mapped so far. */
  size_t mappedBytes() const;

  static constexpr size_t kAlignment = 16;

private:
  std::vector<std::pair<void*, size_t>> chunks_;
  char* next_ = nullptr;  ///< the unused rest of the last chunk
  char* end_ = nullptr;
  size_t room_bytes_ = 0;  ///< of the last room(), until keep()
  size_t next_chunk_bytes_ = kFirstChunkBytes;

  static constexpr size_t kFirstChunkBytes = size_t{256} << 10;
  static constexpr size_t kLargestChunkBytes = size_t{8} << 20;
};

}  // namespace ontological_planner::core

#endif
