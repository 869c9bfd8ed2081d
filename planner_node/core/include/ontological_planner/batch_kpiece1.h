#ifndef ONTOLOGICAL_PLANNER_BATCH_KPIECE1_H
#define ONTOLOGICAL_PLANNER_BATCH_KPIECE1_H

#include "ontological_planner/control_tree.h"

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>

#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The planner behind "KPIECE1": OMPL's control KPIECE1 whose expansions are propagated several at a time,
 * spread over its propagators' physics worlds (one per thread of PlannerParameters::threads; ExpansionPipeline).
 *
 * With one propagator it is OMPL's KPIECE1 (its solve()). With n propagators the threads draw expansions one after
 * the other from the grid as it stands, as OMPL's KPIECE1 draws one (a motion of the most important cell, or
 * with the goal bias one of the motions closest to the goal; a control from its state and a duration), except
 * that a draw's selection lowers its cell's importance before the next draw; each propagates its own while the
 * others draw and add, and the expansions join the grid in the order drawn as KPIECE1 adds one (split at cell
 * borders, kept if they reach new or sparse cells, the cell's score raised or lowered), the run stopping at the
 * first that reaches the goal. A draw follows the addition of the expansion a window before it (the pipeline's),
 * so neither the draws nor what a propagation gives depend on the threads' timing: the same seed and number of
 * propagators give the same tree.
 */
class BatchKPIECE1 : public ompl::control::KPIECE1
{
public:
  /** \brief propagators: the SpaceInformation of each thread's world (none: si's own world, one thread);
   * interchangeable worlds: a propagation gives the same in any of them (ExpansionPipeline).
   * \throws std::invalid_argument for a propagator over another state space. */
  BatchKPIECE1(const ompl::control::SpaceInformationPtr& si,
               std::vector<ompl::control::SpaceInformationPtr> propagators, bool interchangeable_worlds);

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void setup() override;

private:
  /** One drawn expansion: from a motion of a cell with control for steps; what propagation made of it. */
  struct Expansion
  {
    Motion* from{nullptr};
    Grid::Cell* cell{nullptr};
    ompl::control::Control* control{nullptr};
    unsigned int steps{0};
    unsigned int iteration{0};               ///< the tree's iteration the expansion was drawn in
    std::vector<ompl::base::State*> states;  ///< every propagation step's state (allocated once)
    unsigned int valid_steps{0};             ///< steps propagated before the first invalid state
  };

  using Progress = control_tree::Progress<Motion>;

  ompl::base::PlannerStatus solveInPipeline(const ompl::base::PlannerTerminationCondition& ptc);
  /** Draws expansion e from the grid as it stands. */
  void draw(Expansion& e, CloseSamples& close_samples);
  /** Adds e's motions to the grid and scores its cell; true when one satisfies the goal. */
  bool add(const Expansion& e, ompl::base::Goal& goal, CloseSamples& close_samples, Progress& progress);
  /** add() at the iteration e was drawn in. */
  bool addDrawn(const Expansion& e, ompl::base::Goal& goal, CloseSamples& close_samples, Progress& progress);

  std::vector<ompl::control::SpaceInformationPtr> propagators_;
  bool interchangeable_worlds_;
  std::vector<Grid::Coord> coords_;  ///< of an added expansion's states
};

}  // namespace ontological_planner::core

#endif
