#include "ontological_planner/state_arena.h"

#include <sys/mman.h>

#include <algorithm>
#include <new>

namespace ontological_planner::core
{
namespace
{
using StateType = ompl::base::RealVectorStateSpace::StateType;

constexpr size_t kAlignment = 16;
constexpr size_t kHeaderBytes = kAlignment;  ///< the arena's address, before the state
constexpr size_t kStateBytes = (sizeof(StateType) + kAlignment - 1) / kAlignment * kAlignment;
constexpr size_t kFirstChunkBytes = size_t{64} << 10;
constexpr size_t kLargestChunkBytes = size_t{8} << 20;

StateArena*& arenaOf(char* block) { return *reinterpret_cast<StateArena**>(block); }

char* blockOf(ompl::base::State* state) { return reinterpret_cast<char*>(state) - kHeaderBytes; }
}  // namespace

StateArena* StateArena::create(unsigned int dimension) { return new StateArena(dimension); }

StateArena::StateArena(unsigned int dimension)
  : block_bytes_(kHeaderBytes + kStateBytes + (dimension * sizeof(double) + kAlignment - 1) / kAlignment * kAlignment)
  , next_chunk_bytes_(kFirstChunkBytes)
{
}

StateArena::~StateArena()
{
  for (const auto& [address, bytes] : chunks_)
    munmap(address, bytes);
}

ompl::base::State* StateArena::allocate()
{
  char* block = nullptr;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!free_.empty())
    {
      block = free_.back();
      free_.pop_back();
    }
    else
    {
      if (static_cast<size_t>(end_ - next_) < block_bytes_)
        mapChunk();
      block = next_;
      next_ += block_bytes_;
    }
    ++live_;
  }
  arenaOf(block) = this;
  auto* state = new (block + kHeaderBytes) StateType();
  state->values = reinterpret_cast<double*>(block + kHeaderBytes + kStateBytes);
  return state;
}

void StateArena::mapChunk()
{
  const size_t bytes = std::max(next_chunk_bytes_, block_bytes_);
  void* chunk = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
  if (chunk == MAP_FAILED)
    throw std::bad_alloc();
  chunks_.emplace_back(chunk, bytes);
  next_ = static_cast<char*>(chunk);
  end_ = next_ + bytes;
  next_chunk_bytes_ = std::min(2 * next_chunk_bytes_, kLargestChunkBytes);
}

void StateArena::free(ompl::base::State* state)
{
  state->as<StateType>()->~StateType();
  char* block = blockOf(state);
  arenaOf(block)->giveBack(block);
}

void StateArena::giveBack(char* block)
{
  bool last = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(block);
    --live_;
    last = finished();
  }
  if (last)
    delete this;
}

void StateArena::release()
{
  bool last = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    released_ = true;
    last = finished();
  }
  if (last)
    delete this;
}

size_t StateArena::mappedBytes() const
{
  const std::lock_guard<std::mutex> lock(mutex_);
  size_t bytes = 0;
  for (const auto& chunk : chunks_)
    bytes += chunk.second;
  return bytes;
}

}  // namespace ontological_planner::core
