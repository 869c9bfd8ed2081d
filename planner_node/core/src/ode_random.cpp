// ODE's random numbers, one sequence per thread.
//
// QuickStep reorders its constraint rows with dRandInt, whose state ODE keeps in one global variable. Planner
// instances racing in threads (MotionPlanner, PlanRequest::threads) would draw from that one sequence in an
// order set by the scheduler, so that a state's future would depend on the other threads. These definitions
// take the place of ODE's (libode calls them through its PLT, and op_core comes before libode in the lookup
// order of every program that links op_core): each thread has its own seed, which PhysicsWorld::writeState
// resets, so that a propagation depends on its own state alone.
#include "ontological_planner/physics_world.h"

#include <dlfcn.h>

#include <cstdint>

namespace
{
thread_local std::uint32_t ode_seed = 0;
}  // namespace

extern "C" {
unsigned long dRand()
{
  ode_seed = 1664525U * ode_seed + 1013904223U;  // the linear congruential generator of Numerical Recipes
  return ode_seed;
}

unsigned long dRandGetSeed() { return ode_seed; }

void dRandSetSeed(unsigned long s) { ode_seed = static_cast<std::uint32_t>(s); }

int dRandInt(int n)
{
  // 0 .. n-1 from the high bits, which are the random ones of an LCG
  return static_cast<int>((static_cast<std::uint64_t>(dRand()) * static_cast<std::uint32_t>(n)) >> 32);
}
}

namespace ontological_planner::core
{
bool odeRandomPerThread()
{
  return dlsym(RTLD_DEFAULT, "dRandInt") == reinterpret_cast<void*>(&dRandInt);
}
}  // namespace ontological_planner::core
