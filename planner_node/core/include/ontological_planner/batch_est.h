#ifndef ONTOLOGICAL_PLANNER_BATCH_EST_H
#define ONTOLOGICAL_PLANNER_BATCH_EST_H

#include "ontological_planner/control_tree.h"
#include "ontological_planner/drawn_numbers.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/est/EST.h>

#include <unordered_map>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The planner behind "EST": OMPL's control EST whose expansions are propagated several at a time, spread
 * over its propagators' physics worlds (one per thread of PlannerParameters::threads; ExpansionPipeline).
 *
 * Each draw is OMPL's EST's in distribution: a motion of a grid cell, the cell picked in inverse proportion to its
 * motions; the goal bias's number, though the target it picks is not sampled (a single control sample does not use
 * it, and a state near a tree state is never invalid in the world state space); a control from the motion's state
 * and a duration.
 *
 * The motion is picked from numbers keyed to the draw (KeyedNumbers), with one world as with more: down a tree of
 * the cells' weights, each branch taken with its share of the weight, and in the cell the motion of the least keyed
 * number. So a draw made again from a tree that grew meanwhile picks another motion only where the growth changed a
 * weight along its way down or added to its cell a motion that comes first. With several interchangeable worlds
 * the threads grow the tree of one world: right before its addition each expansion is drawn again, and where that
 * picks another motion, its control is drawn again from that motion's state with the numbers it drew (controls that
 * ignore the state, the baseline's, stay as they are; a RedrawableControlSampler's, knowledge's, are drawn again)
 * and it is propagated again (2-4 % of the expansions without knowledge on scale_64, scale_256 and weak_push).
 * With worlds that are not interchangeable (knowledge with a gripper) expansion k is world k mod n's and is drawn
 * a window after the addition of the one a window before it (the pipeline's), so the same seed and number of
 * propagators give the same tree.
 */
class BatchEST : public ompl::control::EST
{
public:
  /** \brief propagators: the SpaceInformation of each thread's world (none: si's own world, one thread);
   * interchangeable worlds: a propagation gives the same in any of them (ExpansionPipeline); state-free controls:
   * the control sampler ignores the state (the baseline's), so a draw made again keeps its control.
   * \throws std::invalid_argument for a propagator over another state space. */
  BatchEST(const ompl::control::SpaceInformationPtr& si, std::vector<ompl::control::SpaceInformationPtr> propagators,
           bool interchangeable_worlds, bool state_free_controls);

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void setup() override;
  void clear() override;

private:
  /** One drawn expansion: from existing with control for steps. */
  struct Expansion
  {
    uint64_t draw{0};  ///< its place in the order of the draws
    Motion* existing{nullptr};
    ompl::control::Control* control{nullptr};
    unsigned int steps{0};
    ompl::base::State* end{nullptr};
    unsigned int valid_steps{0};  ///< steps propagated before the first invalid state
    DrawnNumbers control_numbers;  ///< a redrawable control's
  };
  using Progress = control_tree::Progress<Motion>;

  /** Draws expansion e from the grid as it stands; goal: the problem's (its goal bias's number is drawn). */
  void draw(Expansion& e, const ompl::base::GoalSampleableRegion* goal);
  /** Right before e's addition: draws e again from the tree and knowledge as they stand; true when that picked
   * another motion or drew another control (scratch: a control of the planner's). */
  bool redraw(Expansion& e, ompl::control::Control* scratch);
  /** Adds e's motion if it lasted the shortest duration; true when it satisfies the goal. */
  bool add(const Expansion& e, ompl::base::Goal& goal, Progress& progress);

  std::vector<ompl::control::SpaceInformationPtr> propagators_;
  bool interchangeable_worlds_;
  /** The grid cell of state. */
  const GridCell* cellOf(const ompl::base::State* state) const;

  /** The motion draw picks, from its keyed numbers and the tree as it stands. */
  Motion* keyedMotion(uint64_t draw) const;
  /** Motion joined the grid; its cell weighs one over its motions. */
  void noteAdded(Motion* motion);
  /** The weight of the cell numbered index (in the order the cells were made). */
  void setWeight(size_t index, double weight);

  bool state_free_controls_;
  uint64_t draw_seed_{0};
  uint64_t draws_{0};
  /** A grid cell and the numbers (in the order added) of its motions, in the order of its motions. */
  struct NumberedCell
  {
    const GridCell* cell;
    std::vector<uint64_t> motions;
  };
  std::unordered_map<const GridCell*, size_t> cell_index_;  ///< the cells, numbered as made
  std::vector<NumberedCell> cells_;
  uint64_t motions_added_{0};
  /// the cells' weights (leaves, a power of two of them) and their sums, a node's children at 2 i and 2 i + 1
  std::vector<double> weight_sums_;
  size_t leaves_{0};
  /// the controls of the draws, as the directed control sampler of OMPL's EST samples one (one sample, no target)
  ompl::control::ControlSamplerPtr control_sampler_;
  RedrawableControlSampler* redrawable_controls_{nullptr};  ///< control_sampler_'s draws made again, if it can
};

}  // namespace ontological_planner::core

#endif
