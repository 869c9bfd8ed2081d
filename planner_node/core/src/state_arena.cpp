#include "ontological_planner/state_arena.h"

#include <new>

namespace ontological_planner::core
{
namespace
{
using StateType = ompl::base::RealVectorStateSpace::StateType;

constexpr size_t kAlignment = BumpArena::kAlignment;
constexpr size_t kHeaderBytes = kAlignment;  ///< the arena's address, before the state
constexpr size_t kStateBytes = (sizeof(StateType) + kAlignment - 1) / kAlignment * kAlignment;

StateArena*& arenaOf(char* block) { return *reinterpret_cast<StateArena**>(block); }

char* blockOf(ompl::base::State* state) { return reinterpret_cast<char*>(state) - kHeaderBytes; }
}  // namespace

StateArena* StateArena::create(unsigned int dimension) { return new StateArena(dimension); }

StateArena::StateArena(unsigned int dimension)
  : block_bytes_(kHeaderBytes + kStateBytes + (dimension * sizeof(double) + kAlignment - 1) / kAlignment * kAlignment)
{
}

StateArena::~StateArena() = default;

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
      block = static_cast<char*>(chunks_.allocate(block_bytes_));
    ++live_;
  }
  arenaOf(block) = this;
  auto* state = new (block + kHeaderBytes) StateType();
  state->values = reinterpret_cast<double*>(block + kHeaderBytes + kStateBytes);
  return state;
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
  return chunks_.mappedBytes();
}

}  // namespace ontological_planner::core
