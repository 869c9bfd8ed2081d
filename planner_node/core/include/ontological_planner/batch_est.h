#ifndef ONTOLOGICAL_PLANNER_BATCH_EST_H
#define ONTOLOGICAL_PLANNER_BATCH_EST_H

#include "ontological_planner/control_tree.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/est/EST.h>

#include <map>
#include <unordered_map>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The planner behind "EST": OMPL's control EST whose expansions are propagated several at a time, spread
 * over its propagators' physics worlds (one per thread of PlannerParameters::threads; ExpansionPipeline).
 *
 * Each draw is OMPL's EST's: a motion of a grid cell, the cell picked in inverse proportion to its motions; the goal
 * bias's number, though the target it picks is not sampled (a single control sample does not use it, and a state near
 * a tree state is never invalid in the world state space); a control from the motion's state and a duration.
 *
 * Where the controls do not depend on the state (the baseline) the motion is picked from numbers keyed to the draw
 * (KeyedNumbers; with one world as with more): down a tree of the cells' weights, each branch taken with its share of
 * the weight, and in the cell the motion of the least keyed number. So a draw made again from a tree that grew
 * meanwhile picks another motion only where the growth changed a weight along its way down or added a motion to its
 * cell that comes first: with several interchangeable worlds the threads grow the tree of one world, each expansion
 * drawn again right before its addition and, where it picks another motion, propagated again (2-4 % of them on
 * scale_64, scale_256 and weak_push). Otherwise (knowledge) it is OMPL's EST with one world (its solve()); with n the
 * threads draw one after the other, each propagating its own while the others draw and add, the motions joining
 * the grid in the order drawn, the run stopping at the first that reaches the goal; until it is added, an expansion
 * counts as a motion of the cell it starts from, whose weight the draws in flight see. A draw follows the addition
 * of the expansion a window before it (the pipeline's), so the same seed and number of propagators give the same
 * tree.
 */
class BatchEST : public ompl::control::EST
{
public:
  /** \brief propagators: the SpaceInformation of each thread's world (none: si's own world, one thread);
   * interchangeable worlds: a propagation gives the same in any of them (ExpansionPipeline); state-free controls:
   * the control sampler ignores the state (the baseline's).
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
    GridCell* pending_in{nullptr};  ///< the cell of existing, whose weight counts the expansion until it is added
  };
  using Progress = control_tree::Progress<Motion>;

  ompl::base::PlannerStatus solveInPipeline(const ompl::base::PlannerTerminationCondition& ptc);
  /** Draws expansion e from the grid as it stands; goal: the problem's (its goal bias's number is drawn). */
  void draw(Expansion& e, const ompl::base::GoalSampleableRegion* goal);
  /** Adds e's motion if it lasted the shortest duration; true when it satisfies the goal. */
  bool add(const Expansion& e, ompl::base::Goal& goal, Progress& progress);

  std::vector<ompl::control::SpaceInformationPtr> propagators_;
  bool interchangeable_worlds_;
  /** The grid cell of state. */
  GridCell* cellOf(const ompl::base::State* state) const;
  /** Weighs cell in inverse proportion to its motions and the expansions in flight from it. */
  void reweigh(GridCell* cell);

  std::map<GridCell*, unsigned int> pending_;  ///< expansions in flight per cell (several worlds)

  /** State-free controls: the motion draw picks, from its keyed numbers and the tree as it stands. */
  Motion* keyedMotion(uint64_t draw) const;
  /** State-free controls: motion joined the grid; its cell weighs one over its motions. */
  void noteAdded(Motion* motion);
  /** State-free controls: the weight of the cell numbered index (in the order the cells were made). */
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
};

}  // namespace ontological_planner::core

#endif
