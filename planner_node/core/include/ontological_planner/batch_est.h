#ifndef ONTOLOGICAL_PLANNER_BATCH_EST_H
#define ONTOLOGICAL_PLANNER_BATCH_EST_H

#include "ontological_planner/control_tree.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/est/EST.h>

#include <map>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The planner behind "EST": OMPL's control EST whose expansions are propagated several at a time, spread
 * over its propagators' physics worlds (one per thread of PlannerParameters::threads; ExpansionPipeline).
 *
 * With one propagator it is OMPL's EST (its solve()). With n propagators the threads draw expansions one after the
 * other as OMPL's EST draws one (a motion of a grid cell, picked in inverse proportion to the cell's motions;
 * the goal bias's number, though the target it picks is not sampled: a single control sample does not use it, and
 * a state near a tree state is never invalid in the world state space; a control from the motion's state and a
 * duration), each propagating its own while the others draw and add; the motions
 * join the grid in the order drawn, the run stopping at the first that reaches the goal; until it is added, an
 * expansion counts as a motion of the cell it starts from, whose weight the draws in flight see. A draw follows the
 * addition of the expansion a window before it (the pipeline's), so the same seed and number of propagators give
 * the same tree.
 */
class BatchEST : public ompl::control::EST
{
public:
  /** \brief propagators: the SpaceInformation of each thread's world (none: si's own world, one thread);
   * interchangeable worlds: a propagation gives the same in any of them (ExpansionPipeline).
   * \throws std::invalid_argument for a propagator over another state space. */
  BatchEST(const ompl::control::SpaceInformationPtr& si, std::vector<ompl::control::SpaceInformationPtr> propagators,
           bool interchangeable_worlds);

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void setup() override;
  void clear() override;

private:
  /** One drawn expansion: from existing with control for steps. */
  struct Expansion
  {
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
  /// the controls of the draws, as the directed control sampler of OMPL's EST samples one (one sample, no target)
  ompl::control::ControlSamplerPtr control_sampler_;
};

}  // namespace ontological_planner::core

#endif
