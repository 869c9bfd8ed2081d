// gtest (ROS-free): the ODE world and the knowledge-aware propagation on the paper's scene.
#include "core_fixture.h"

#include "ontological_planner/bump_arena.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>

using namespace test_support;

TEST(Physics, PushAlongTheCarAxisMovesIt)
{
  PushExperiment e(true);
  // robot in the car's rear manipulation region, driving forwards
  const auto end = e.run(0.45, 0.6, 1.0, 0.0, 1.0);
  EXPECT_TRUE(e.valid(end));
  EXPECT_GT(e.bodyCoordinate(end, "car", 0), 1.2 + 0.2);
  EXPECT_NEAR(e.bodyCoordinate(end, "car", 1), 0.6, 1e-6);
}

TEST(Physics, LateralPushDoesNotMoveTheCar)
{
  for (const bool knowledge : {true, false})
  {
    PushExperiment e(knowledge);
    const auto end = e.run(1.2, 0.13, 0.0, 1.0, 1.0);
    EXPECT_NEAR(e.bodyCoordinate(end, "car", 0), 1.2, 1e-3) << "knowledge " << knowledge;
    // the slider's joint compliance (CFM) lets it give 15 um under the 30 N push
    EXPECT_NEAR(e.bodyCoordinate(end, "car", 1), 0.6, 1e-4) << "knowledge " << knowledge;
  }
}

TEST(Physics, LateralContactIsForbiddenWithKnowledgeOnly)
{
  PushExperiment with(true);
  EXPECT_FALSE(with.valid(with.run(1.2, 0.13, 0.0, 1.0, 1.0)));
  PushExperiment without(false);
  EXPECT_TRUE(without.valid(without.run(1.2, 0.13, 0.0, 1.0, 1.0)));
}

TEST(Physics, RobotWallContactIsInvalid)
{
  for (const bool knowledge : {true, false})
  {
    PushExperiment e(knowledge);
    EXPECT_FALSE(e.valid(e.run(-2.7, 0.0, -1.0, 0.0, 0.5))) << "knowledge " << knowledge;
    EXPECT_TRUE(e.valid(e.run(-2.0, 0.0, 1.0, 0.0, 0.5))) << "knowledge " << knowledge;
  }
}

TEST(Physics, StateCopyRestoreIsBitIdentical)
{
  PushExperiment e(true);
  const auto moved = e.run(0.45, 0.6, 1.0, 0.3, 0.7);
  PhysicsWorld& physics = e.setup->physics();
  const double* written = moved->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  std::vector<double> read(physics.stateDimension());
  physics.writeState(written);
  physics.readState(read.data());
  EXPECT_EQ(std::memcmp(written, read.data(), read.size() * sizeof(double)), 0);
}

TEST(Physics, SameStateAndControlsGiveTheSameTrajectory)
{
  PushExperiment e(true);
  const auto a = e.run(0.45, 0.6, 0.8, 0.1, 1.5);
  e.run(-1.0, -1.0, -0.5, 0.5, 0.5);  // something else in between
  const auto b = e.run(0.45, 0.6, 0.8, 0.1, 1.5);
  EXPECT_EQ(std::memcmp(a->as<ompl::base::RealVectorStateSpace::StateType>()->values,
                        b->as<ompl::base::RealVectorStateSpace::StateType>()->values,
                        e.setup->physics().stateDimension() * sizeof(double)),
            0);
}

TEST(Physics, FreeRobotMotionReachesTheCommandedSpeed)
{
  PushExperiment e(false);
  const auto end = e.run(-2.0, -1.0, 1.0, 0.0, 1.0);
  EXPECT_NEAR(e.bodyCoordinate(end, "robot", 7), 1.0, 1e-3);
  EXPECT_GT(e.bodyCoordinate(end, "robot", 0), -2.0 + 0.8);
}

namespace
{
const Scene& scaleScene(int bodies)
{
  static std::map<int, Scene> scenes;
  if (!scenes.count(bodies))
    scenes.emplace(bodies, loadScene(kSource + "/scenes/scale_" + std::to_string(bodies) + "/scene.yaml"));
  return scenes.at(bodies);
}
}  // namespace

TEST(Physics, BodiesAtRestSleep)
{
  PushExperiment e(true, scaleScene(16));
  PhysicsWorld& physics = e.setup->physics();
  const auto start = e.setup->initialState();
  physics.writeState(start->as<ompl::base::RealVectorStateSpace::StateType>()->values);
  EXPECT_EQ(physics.sleepingBodies(), 16u);  // the car and the 15 crates; the robot never sleeps
}

TEST(Physics, SleepingBodiesChangeNothing)
{
  // the same push of the car in the same room, once without and once with 15 crates at rest in the hall
  PushExperiment alone(true, scaleScene(1)), crowded(true, scaleScene(16));
  const auto a = alone.run(0.45, 0.6, 1.0, 0.0, 1.5);
  const auto b = crowded.run(0.45, 0.6, 1.0, 0.0, 1.5);
  EXPECT_GT(alone.bodyCoordinate(a, "car", 0), 1.2 + 0.3);
  for (const char* body : {"robot", "car"})
    EXPECT_EQ(alone.bodyBlock(a, body), crowded.bodyBlock(b, body)) << body;
  EXPECT_EQ(crowded.bodyBlock(b, "crate_8"), crowded.bodyBlock(crowded.setup->initialState(), "crate_8"));
}

TEST(Physics, ASleepingBodyWakesBeforeItIsTouchedAndWakesWhatItPushes)
{
  // crate_8 (-0.18, 1.6) pushed up from below, into crate_24 of the next row 6 cm above it, and that one into
  // crate_40 and crate_56 of the rows above; crate_7 and crate_9 stand 6 cm beside crate_8
  PushExperiment e(false, scaleScene(64));
  const auto start = e.setup->initialState();
  const auto end = e.run(-0.18, 1.6 - 0.15 - 0.2 - 0.05, 0.0, 0.8, 1.2);
  EXPECT_TRUE(e.valid(end));
  EXPECT_GT(e.bodyCoordinate(end, "crate_8", 1), 1.6 + 0.3);
  EXPECT_GT(e.bodyCoordinate(end, "crate_24", 1), 1.96 + 0.3);
  EXPECT_GT(e.bodyCoordinate(end, "crate_40", 1), 2.32 + 0.3);
  for (const char* untouched : {"crate_7", "crate_9", "crate_23", "crate_1", "car"})
    EXPECT_EQ(e.bodyBlock(end, untouched), e.bodyBlock(start, untouched)) << untouched;
}

TEST(Physics, WithSleepersTheSameStateHasTheSameFuture)
{
  PushExperiment e(false, scaleScene(64));
  const auto first = e.run(-0.18, 1.2, 0.0, 0.8, 1.2);
  const auto onward = e.propagate(first, 0.3, 0.8, 0.5);
  e.run(0.45, 0.6, 1.0, 0.0, 1.0);  // something else in between: the car wakes, the crates sleep again
  const auto again = e.propagate(first, 0.3, 0.8, 0.5);
  EXPECT_EQ(std::memcmp(onward->as<ompl::base::RealVectorStateSpace::StateType>()->values,
                        again->as<ompl::base::RealVectorStateSpace::StateType>()->values,
                        e.setup->physics().stateDimension() * sizeof(double)),
            0);
}

TEST(Physics, AMotionPropagatedAStepAtATimeGoesThroughTheSameStates)
{
  // a planner may split a motion anywhere (PDST) and find its states again from any of them
  const Scene chain = loadScene(kSource + "/scenes/chain_3/scene.yaml");
  for (const bool knowledge : {false, true})
  {
    PushExperiment e(knowledge, chain);
    const auto& si = e.setup->spaceInformation();
    const size_t bytes = e.setup->physics().stateDimension() * sizeof(double);
    ompl::control::Control* control = si->allocControl();
    double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
    struct Push
    {
      double x, y, vx, vy;
      const char* body;
    };
    for (const Push& p : {Push{1.45, 0.6, 0.8, 0.0, "cart_1"}, Push{1.55, 1.05, 0.0, 0.8, "crate_2"}})
    {
      const auto start = e.startWithRobotAt(p.x, p.y);
      u[0] = p.vx;
      u[1] = p.vy;
      const unsigned int steps = 60;
      ompl::base::ScopedState<> whole(si->getStateSpace()), stepwise(start), next(si->getStateSpace());
      for (unsigned int k = 1; k <= steps; ++k)
      {
        si->propagate(start.get(), control, static_cast<int>(k), whole.get());
        si->propagate(stepwise.get(), control, 1, next.get());
        stepwise = next;
        ASSERT_EQ(std::memcmp(stateValues(whole.get()), stateValues(stepwise.get()), bytes), 0)
            << (knowledge ? "knowledge" : "baseline") << ", push of " << p.body << ", step " << k;
      }
      EXPECT_NE(e.bodyBlock(whole, p.body), e.bodyBlock(start, p.body)) << p.body << " did not move";
    }
    si->freeControl(control);
  }
}

TEST(StateArena, StatesAreDistinctAlignedAndReusedOnceFreed)
{
  using ontological_planner::core::StateArena;
  using StateType = ompl::base::RealVectorStateSpace::StateType;
  constexpr unsigned int kDimension = 847;  // a 64-body world: 13 values a body and the flag
  StateArena* arena = StateArena::create(kDimension);
  std::vector<ompl::base::State*> states;
  for (int i = 0; i < 100; ++i)
  {
    states.push_back(arena->allocate());
    double* values = states.back()->as<StateType>()->values;
    EXPECT_EQ(reinterpret_cast<uintptr_t>(values) % 16, 0u);
    for (unsigned int k = 0; k < kDimension; ++k)
      values[k] = i * 10000.0 + k;
  }
  for (int i = 0; i < 100; ++i)  // no state wrote over another
    for (unsigned int k = 0; k < kDimension; k += 97)
      ASSERT_EQ(states[static_cast<size_t>(i)]->as<StateType>()->values[k], i * 10000.0 + k);
  const size_t mapped = arena->mappedBytes();
  EXPECT_GE(mapped, 100 * kDimension * sizeof(double));
  for (size_t i = 0; i < states.size(); i += 2)
    StateArena::free(states[i]);
  for (size_t i = 0; i < states.size(); i += 2)
    states[i] = arena->allocate();
  EXPECT_EQ(arena->mappedBytes(), mapped) << "freed blocks are reused before new memory is mapped";
  arena->release();  // the owner is gone; the states stay usable until freed, the last free deletes the arena
  states[1]->as<StateType>()->values[0] = 1.0;
  for (auto* state : states)
    StateArena::free(state);
}

TEST(BumpArena, BlocksAreAlignedDistinctAndKeepTheirValuesAcrossChunks)
{
  ontological_planner::core::BumpArena arena;
  std::vector<double*> blocks;
  for (int i = 0; i < 400; ++i)  // 400 blocks of 1 to 4000 values: more than the first chunks
  {
    const size_t count = 1 + static_cast<size_t>(i * 37 % 4000);
    auto* block = static_cast<double*>(arena.allocate(count * sizeof(double)));
    ASSERT_EQ(reinterpret_cast<uintptr_t>(block) % ontological_planner::core::BumpArena::kAlignment, 0u);
    for (size_t k = 0; k < count; ++k)
      block[k] = i * 10000.0 + static_cast<double>(k);
    blocks.push_back(block);
  }
  for (int i = 0; i < 400; ++i)  // no block wrote over another
  {
    const size_t count = 1 + static_cast<size_t>(i * 37 % 4000);
    ASSERT_EQ(blocks[static_cast<size_t>(i)][0], i * 10000.0);
    ASSERT_EQ(blocks[static_cast<size_t>(i)][count - 1], i * 10000.0 + static_cast<double>(count - 1));
  }
  EXPECT_GT(arena.mappedBytes(), size_t{256} << 10);
  auto* large = static_cast<char*>(arena.allocate(size_t{20} << 20));  // beyond the largest chunk: one of its own
  large[(size_t{20} << 20) - 1] = 1;
  arena.clear();
  EXPECT_EQ(arena.mappedBytes(), 0u);
}

TEST(BumpArena, RoomIsHandedOutOnlyAsFarAsKept)
{
  ontological_planner::core::BumpArena arena;
  auto* room = static_cast<double*>(arena.room(100 * sizeof(double)));
  room[0] = 1.0;
  arena.keep(10 * sizeof(double));  // a propagation that stopped after 10 of its 100 values
  auto* next = static_cast<double*>(arena.allocate(sizeof(double)));
  EXPECT_EQ(next, room + 10) << "what was not kept is handed out again";
  auto* dropped = static_cast<double*>(arena.room(50 * sizeof(double)));
  arena.keep(0);
  EXPECT_EQ(arena.room(8), dropped) << "a room kept with nothing is the next one";
  EXPECT_EQ(room[0], 1.0);
}

TEST(StateArena, WorldStatesOfOneSpaceMayBeFreedByAnother)
{
  // racing and batch planners propagate with spaces of their own: a state goes back to the arena that made it
  PushExperiment a(true);
  PushExperiment b(true);
  const ontological_planner::core::WorldStateSpace& space_a = a.setup->stateSpace();
  const ontological_planner::core::WorldStateSpace& space_b = b.setup->stateSpace();
  ompl::base::State* state = space_a.allocState();
  space_a.copyState(state, a.setup->initialState().get());
  space_b.freeState(state);
  ompl::base::State* again = space_a.allocState();
  EXPECT_EQ(again, state) << "the block went back to a's arena, which hands it out again";
  space_a.freeState(again);
}
