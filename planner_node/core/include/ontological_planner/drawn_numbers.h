#ifndef ONTOLOGICAL_PLANNER_DRAWN_NUMBERS_H
#define ONTOLOGICAL_PLANNER_DRAWN_NUMBERS_H

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/State.h>
#include <ompl/control/Control.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The uniform numbers one draw took, in order, so that the same draw can be made again from another state
 * without taking new ones (a one-tree planner's revise step, ExpansionPipeline): the draws after it then take the
 * numbers they would have taken had it been made from that state in the first place.
 *
 * As constructed, each number is drawn from the generator given and not noted (a draw nobody makes again);
 * recording (after record()), each number drawn is noted; replaying (after replay()), the noted numbers are given
 * again in their order and the generator is not touched.
 */
class DrawnNumbers
{
public:
  /** \brief Forgets the numbers noted and notes those of the next draw. */
  void record()
  {
    numbers_.clear();
    next_ = 0;
    mode_ = Mode::Record;
  }
  /** \brief Gives the noted numbers again, from the first. */
  void replay()
  {
    next_ = 0;
    mode_ = Mode::Replay;
  }
  bool replaying() const { return mode_ == Mode::Replay; }

  /** \brief A number in [lower, upper) as ompl::RNG::uniformReal makes it (the same arithmetic: the same bits).
   * \throws std::logic_error when a draw made again asks for more numbers than it drew. */
  double uniformReal(ompl::RNG& rng, double lower, double upper) { return (upper - lower) * next(rng) + lower; }
  double uniform01(ompl::RNG& rng) { return next(rng); }

private:
  enum class Mode
  {
    Draw,
    Record,
    Replay
  };

  double next(ompl::RNG& rng)
  {
    if (mode_ == Mode::Draw)
      return rng.uniform01();
    if (mode_ == Mode::Record)
    {
      numbers_.push_back(rng.uniform01());
      return numbers_.back();
    }
    if (next_ >= numbers_.size())
      throw std::logic_error("DrawnNumbers: a draw made again asks for more numbers than it drew");
    return numbers_[next_++];
  }

  std::vector<double> numbers_;
  size_t next_{0};
  Mode mode_{Mode::Draw};
};

/**
 * \brief The uniform numbers of one draw as a function of its key: whatever was drawn before it, a draw with the same
 * seed and key takes the same numbers (splitmix64 over the key). BatchEST keys the choices of a state-free draw by the
 * draw's place in the order and what it chooses among, so that the same draw made again from a tree that grew
 * meanwhile changes only where the growth touches what it chose.
 */
class KeyedNumbers
{
public:
  KeyedNumbers(uint64_t seed, uint64_t first, uint64_t second)
    : state_(mix(seed ^ mix(first + 0x632BE59BD9B4E019ULL) ^ mix(second + 0x9E3779B97F4A7C15ULL)))
  {
  }
  /** \brief In [0, 1), 53 random bits. */
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

private:
  static uint64_t mix(uint64_t z)
  {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  uint64_t next() { return mix(state_ += 0x9E3779B97F4A7C15ULL); }

  uint64_t state_;
};

/** \brief A control sampler whose draw from a state can be made again from another with the same numbers. */
class RedrawableControlSampler
{
public:
  virtual ~RedrawableControlSampler() = default;
  /** \brief Recording: draws a control from state as ControlSampler::sample(control, state) does, noting its numbers;
   * replaying: the control those numbers give from state (a control they gave whatever the state is kept). */
  virtual void sample(ompl::control::Control* control, const ompl::base::State* state, DrawnNumbers& numbers) = 0;

  /** \brief Draws control again from state with the numbers noted when it was drawn, the control it was in scratch
   * (a control of si); true when that changed it. */
  bool sampleAgain(ompl::control::Control* control, const ompl::base::State* state, DrawnNumbers& numbers,
                   ompl::control::Control* scratch, const ompl::control::SpaceInformation& si)
  {
    si.copyControl(scratch, control);
    numbers.replay();
    sample(control, state, numbers);
    return !si.equalControls(scratch, control);
  }
};

/** \brief A goal whose samples depend on what the planner's tree holds, and can be drawn again with the same numbers
 * once it holds more (KnowledgeGoal: from the best state so far). */
class RedrawableGoalSampler
{
public:
  virtual ~RedrawableGoalSampler() = default;
  /** \brief Recording: a goal sample, its numbers noted; replaying: the sample they give from the tree as it stands. */
  virtual void sampleGoal(ompl::base::State* state, DrawnNumbers& numbers) const = 0;

  /** \brief Samples target again with the numbers noted when it was drawn, in scratch first (a state of si); true
   * when that moved it. */
  bool sampleGoalAgain(ompl::base::State* target, DrawnNumbers& numbers, ompl::base::State* scratch,
                       const ompl::base::SpaceInformation& si) const
  {
    numbers.replay();
    sampleGoal(scratch, numbers);
    if (si.equalStates(scratch, target))
      return false;
    si.copyState(target, scratch);
    return true;
  }
};

}  // namespace ontological_planner::core

#endif
