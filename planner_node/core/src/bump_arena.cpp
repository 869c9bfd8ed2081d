#include "ontological_planner/bump_arena.h"

#include <sys/mman.h>

#include <algorithm>

namespace ontological_planner::core
{
void* mapWithPagesPresent(size_t bytes)
{
  void* chunk = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
  if (chunk == MAP_FAILED)
    throw std::bad_alloc();
  return chunk;
}

void unmapPages(void* address, size_t bytes) { munmap(address, bytes); }

BumpArena::~BumpArena() { clear(); }

namespace
{
size_t rounded(size_t bytes) { return (bytes + BumpArena::kAlignment - 1) / BumpArena::kAlignment * BumpArena::kAlignment; }
}  // namespace

void* BumpArena::room(size_t bytes)
{
  const size_t needed = std::max(rounded(bytes), kAlignment);
  if (static_cast<size_t>(end_ - next_) < needed)
  {
    const size_t chunk_bytes = std::max(next_chunk_bytes_, needed);
    void* chunk = mapWithPagesPresent(chunk_bytes);
    chunks_.emplace_back(chunk, chunk_bytes);
    next_ = static_cast<char*>(chunk);
    end_ = next_ + chunk_bytes;
    next_chunk_bytes_ = std::min(2 * next_chunk_bytes_, kLargestChunkBytes);
  }
  room_bytes_ = needed;
  return next_;
}

void BumpArena::keep(size_t bytes)
{
  const size_t kept = std::min(rounded(bytes), room_bytes_);
  next_ += kept;
  room_bytes_ = 0;
}

void* BumpArena::allocate(size_t bytes)
{
  void* block = room(bytes);
  keep(std::max<size_t>(bytes, 1));
  return block;
}

void BumpArena::clear()
{
  for (const auto& [address, bytes] : chunks_)
    unmapPages(address, bytes);
  chunks_.clear();
  next_ = end_ = nullptr;
  room_bytes_ = 0;
  next_chunk_bytes_ = kFirstChunkBytes;
}

size_t BumpArena::mappedBytes() const
{
  size_t bytes = 0;
  for (const auto& chunk : chunks_)
    bytes += chunk.second;
  return bytes;
}

}  // namespace ontological_planner::core
