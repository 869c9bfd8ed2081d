// gtest (ROS-free): the order ExpansionPipeline draws, propagates and adds a one-tree planner's expansions in,
// whatever its threads' timing.
#include "ontological_planner/expansion_pipeline.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <gtest/gtest.h>

#include <algorithm>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using ontological_planner::core::ExpansionPipeline;

namespace
{
std::vector<ompl::control::SpaceInformationPtr> worlds(unsigned int n)
{
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(1);
  space->setBounds(0.0, 1.0);
  auto controls = std::make_shared<ompl::control::RealVectorControlSpace>(space, 1);
  std::vector<ompl::control::SpaceInformationPtr> si;
  for (unsigned int w = 0; w < n; ++w)
    si.push_back(std::make_shared<ompl::control::SpaceInformation>(space, controls));
  return si;
}

/** A planner's view of a run: which expansion each slot holds, and what each step saw. */
struct Recorder
{
  explicit Recorder(const std::vector<ompl::control::SpaceInformationPtr>& worlds, size_t window, size_t draws)
    : worlds(worlds), window(window), draws(draws)
  {
  }

  ExpansionPipeline::Steps steps()
  {
    ExpansionPipeline::Steps s;
    s.window = [this] { return window; };
    s.draw = [this](size_t slot, const ompl::control::SpaceInformation&) {
      in_slot.at(slot) = drawn;
      added_before_draw.push_back(added.size());
      ++drawn;
    };
    s.propagate = [this](size_t slot, const ompl::control::SpaceInformation& world) {
      const size_t k = in_slot[slot];
      // uneven durations, so that threads finish out of order
      std::this_thread::sleep_for(std::chrono::microseconds(20 + 37 * (k % 7)));
      for (size_t w = 0; w < worlds.size(); ++w)
        if (worlds[w].get() == &world)
          propagated_in[k] = static_cast<int>(w);
      ++propagations[k];
    };
    s.add = [this](size_t slot) {
      added.push_back(in_slot[slot]);
      return added.back() == goal_at;
    };
    return s;
  }

  /** Holds once draws expansions are drawn (asked before each draw). */
  ompl::base::PlannerTerminationCondition allDrawn()
  {
    return ompl::base::PlannerTerminationCondition([this] { return drawn == draws; });
  }

  std::vector<ompl::control::SpaceInformationPtr> worlds;
  size_t window;
  size_t draws;
  size_t goal_at{static_cast<size_t>(-1)};
  size_t drawn{0};
  std::vector<size_t> in_slot = std::vector<size_t>(64);  ///< sized once: propagations read it meanwhile
  std::vector<size_t> added_before_draw;
  std::vector<size_t> added;
  std::vector<int> propagated_in = std::vector<int>(1000, -1);
  std::vector<int> propagations = std::vector<int>(1000, 0);
};
}  // namespace

TEST(ExpansionPipeline, EachDrawFollowsTheAdditionOfTheExpansionAWindowBeforeIt)
{
  for (const unsigned int n : {2u, 3u})
    for (const bool interchangeable : {true, false})
      for (const size_t window : {size_t{1}, size_t{2}, size_t{5}})
      {
        const std::string what = std::to_string(n) + " worlds, window " + std::to_string(window) +
                                 (interchangeable ? ", interchangeable" : ", fixed");
        const auto si = worlds(n);
        const ExpansionPipeline pipeline(si, interchangeable);
        Recorder recorder(si, window, 120);
        pipeline.run(recorder.steps(), recorder.allDrawn());
        ASSERT_EQ(recorder.drawn, 120u) << what;
        for (size_t k = 0; k < recorder.drawn; ++k)
          EXPECT_EQ(recorder.added_before_draw[k], k < window ? 0 : k - window + 1) << what << ", draw " << k;
        ASSERT_EQ(recorder.added.size(), 120u) << what << ": after the last draw the rest is added";
        for (size_t k = 0; k < recorder.added.size(); ++k)
          EXPECT_EQ(recorder.added[k], k) << what;
        for (size_t k = 0; k < recorder.drawn; ++k)
        {
          ASSERT_GE(recorder.propagated_in[k], 0) << what << ", expansion " << k;
          if (!interchangeable)
          {
            EXPECT_EQ(recorder.propagated_in[k], static_cast<int>(k % n)) << what << ", expansion " << k;
          }
        }
      }
}

TEST(ExpansionPipeline, OneWorldDrawsPropagatesAndAddsOneExpansionAtATime)
{
  const auto si = worlds(1);
  const ExpansionPipeline pipeline(si, true);
  EXPECT_EQ(pipeline.slots(), 1u);
  EXPECT_EQ(pipeline.window(10000), 1u);
  Recorder recorder(si, 1, 30);
  pipeline.run(recorder.steps(), recorder.allDrawn());
  for (size_t k = 0; k < 30; ++k)
  {
    EXPECT_EQ(recorder.added_before_draw[k], k);
    EXPECT_EQ(recorder.propagated_in[k], 0);
  }
}

TEST(ExpansionPipeline, TheWindowGrowsWithTheTreeFromOneExpansionPerWorldToItsSlots)
{
  const ExpansionPipeline pipeline(worlds(2), true);
  EXPECT_EQ(pipeline.slots(), 2u * ExpansionPipeline::kExpansionsPerWorld);
  EXPECT_EQ(pipeline.window(1), 2u);
  EXPECT_EQ(pipeline.window(5 * ExpansionPipeline::kTreeStatesPerExpansion), 5u);
  EXPECT_EQ(pipeline.window(1000000), pipeline.slots());
}

TEST(ExpansionPipeline, TheGoalStopsTheRunAndWhatIsInFlightIsNotAdded)
{
  const auto si = worlds(2);
  const ExpansionPipeline pipeline(si, true);
  Recorder recorder(si, 4, 500);
  recorder.goal_at = 57;
  pipeline.run(recorder.steps(), recorder.allDrawn());
  ASSERT_EQ(recorder.added.size(), 58u);
  EXPECT_EQ(recorder.added.back(), 57u);
  EXPECT_LE(recorder.drawn, 58u + 4u);
}

TEST(ExpansionPipeline, AStepThatThrowsInAnyThreadEndsTheRunWithItsError)
{
  const auto si = worlds(2);
  const ExpansionPipeline pipeline(si, true);
  for (const std::string step : {"draw", "propagate", "add"})
  {
    Recorder recorder(si, 3, 400);
    auto steps = recorder.steps();
    const auto draw = steps.draw;
    const auto propagate = steps.propagate;
    const auto add = steps.add;
    if (step == "draw")
      steps.draw = [&](size_t slot, const ompl::control::SpaceInformation& world) {
        if (recorder.drawn == 41)
          throw std::runtime_error("draw failed");
        draw(slot, world);
      };
    else if (step == "propagate")
      steps.propagate = [&](size_t slot, const ompl::control::SpaceInformation& world) {
        propagate(slot, world);
        if (recorder.in_slot[slot] % 50 == 33)
          throw std::runtime_error("propagate failed");
      };
    else
      steps.add = [&](size_t slot) {
        if (recorder.in_slot[slot] == 77)
          throw std::runtime_error("add failed");
        return add(slot);
      };
    try
    {
      pipeline.run(steps, recorder.allDrawn());
      ADD_FAILURE() << step << ": no error";
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_EQ(std::string(e.what()), step + " failed");
    }
    EXPECT_LT(recorder.drawn, 400u) << step << ": the run went on";
  }
}

TEST(ExpansionPipeline, ARevisedExpansionIsPropagatedAgainBeforeItIsAdded)
{
  // a planner that redraws every fifth expansion when its turn to be added comes, and is asked again after the
  // propagation again (nothing changed then)
  const auto si = worlds(2);
  for (const bool within_window : {false, true})
  {
    const std::string what = within_window ? "within the window" : "eager";
    const ExpansionPipeline pipeline(si, true);
    Recorder recorder(si, 3, 200);
    auto steps = recorder.steps();
    steps.revise_within_window = within_window;
    std::vector<size_t> revised;
    steps.revise = [&](size_t slot) {
      const size_t k = recorder.in_slot[slot];
      const bool again = k % 5 == 0 && std::count(revised.begin(), revised.end(), k) == 0;
      revised.push_back(k);
      return again;
    };
    pipeline.run(steps, recorder.allDrawn());
    ASSERT_EQ(recorder.added.size(), 200u) << what;
    std::vector<size_t> expected;
    for (size_t k = 0; k < 200; ++k)
    {
      expected.insert(expected.end(), k % 5 == 0 ? 2 : 1, k);
      EXPECT_EQ(recorder.added[k], k) << what;
      EXPECT_EQ(recorder.propagations[k], k % 5 == 0 ? 2 : 1) << what << ", expansion " << k;
      if (within_window)  // draw k follows the addition of k - 3
        EXPECT_GE(recorder.added_before_draw[k] + 3, k + 1) << what << ", draw " << k;
      else  // the draws no longer follow the window: only a free slot
        EXPECT_GE(recorder.added_before_draw[k] + pipeline.slots(), k + 1) << what << ", draw " << k;
    }
    EXPECT_EQ(revised, expected) << what << ": each expansion revised right before its addition, and after its "
                                             "propagation again";
  }
}

TEST(ExpansionPipeline, AnExpansionDrawnAgainAheadOfItsTurnIsPropagatedAgainOnce)
{
  // a planner that draws every seventh expansion again once it is drawn: propagated again while a thread waits for
  // an earlier one, or else at its turn
  const auto si = worlds(2);
  const ExpansionPipeline pipeline(si, true);
  Recorder recorder(si, 4, 300);
  auto steps = recorder.steps();
  std::vector<bool> drawn_again(300, false);
  const auto draw = steps.draw;
  steps.draw = [&](size_t slot, const ompl::control::SpaceInformation& world) {
    draw(slot, world);
    drawn_again[recorder.in_slot[slot]] = recorder.in_slot[slot] % 7 == 3;
  };
  steps.revise = [&](size_t slot) {
    const bool again = drawn_again[recorder.in_slot[slot]];
    drawn_again[recorder.in_slot[slot]] = false;
    return again;
  };
  steps.revise_within_window = true;
  steps.revise_ahead = steps.revise;
  pipeline.run(steps, recorder.allDrawn());
  ASSERT_EQ(recorder.added.size(), 300u);
  for (size_t k = 0; k < 300; ++k)
  {
    EXPECT_EQ(recorder.added[k], k);
    EXPECT_EQ(recorder.propagations[k], k % 7 == 3 ? 2 : 1) << "expansion " << k;
  }
}

TEST(ExpansionPipeline, RevisedDrawsNeedInterchangeableWorlds)
{
  const auto si = worlds(2);
  const ExpansionPipeline pipeline(si, false);
  Recorder recorder(si, 2, 10);
  auto steps = recorder.steps();
  steps.revise = [](size_t) { return false; };
  EXPECT_THROW(pipeline.run(steps, recorder.allDrawn()), std::invalid_argument);
}
