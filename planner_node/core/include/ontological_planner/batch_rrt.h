#ifndef ONTOLOGICAL_PLANNER_BATCH_RRT_H
#define ONTOLOGICAL_PLANNER_BATCH_RRT_H

#include "ontological_planner/control_tree.h"

#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The planner behind "RRT": OMPL's control RRT whose expansions are propagated several at a time, spread
 * over its propagators' physics worlds (one per thread of PlannerParameters::threads; ExpansionPipeline).
 *
 * With one propagator it draws and adds one expansion at a time as OMPL's RRT does, and grows the same tree. With
 * n propagators the threads draw expansions one after the other (for each: a target, the nearest tree state, a
 * control from that state and a duration, in that order from the planner's own samplers), each propagating its
 * own while the others draw and add theirs; the valid ones join the tree in the order drawn, the run stopping at
 * the first that reaches the goal. A draw follows the addition of the expansion a window before it (the
 * pipeline's), so neither the draws nor what a propagation gives depend on the threads' timing: the same seed and
 * number of propagators give the same tree. Where the controls it samples do not depend on the state they start
 * from (no knowledge), it grows the very tree of one thread: right before an expansion is added its nearest state
 * is looked up again if a state added since its draw is as near to its target, and where that gives another
 * state the expansion is propagated again from it (its target, control and duration stay those drawn).
 */
class BatchRRT : public ompl::base::Planner
{
public:
  /** \brief propagators: the SpaceInformation of each thread's world (none: si's own world, one thread);
   * interchangeable worlds: a propagation gives the same in any of them (ExpansionPipeline); state_free_controls:
   * si's control sampler ignores the state it samples from, so the tree of one thread can be grown (needs
   * interchangeable worlds). \throws std::invalid_argument for a propagator over another state space. */
  BatchRRT(const ompl::control::SpaceInformationPtr& si, std::vector<ompl::control::SpaceInformationPtr> propagators,
           bool interchangeable_worlds, bool state_free_controls = false);
  ~BatchRRT() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  void setGoalBias(double goal_bias) { goal_bias_ = goal_bias; }
  double getGoalBias() const { return goal_bias_; }
  /** \brief Keep every propagation step's state in the tree (OMPL RRT's "intermediate_states"). */
  void setIntermediateStates(bool keep) { intermediate_states_ = keep; }
  bool getIntermediateStates() const { return intermediate_states_; }

private:
  struct Motion
  {
    ompl::base::State* state{nullptr};
    ompl::control::Control* control{nullptr};
    unsigned int steps{0};
    Motion* parent{nullptr};
  };

  /** One drawn expansion: towards target from nearest with control for steps; what propagation made of it. */
  struct Expansion
  {
    ompl::base::State* target{nullptr};
    size_t drawn_after{0};  ///< how many motions the expansions before had added to the tree when it was drawn
    Motion* nearest{nullptr};
    ompl::control::Control* control{nullptr};
    unsigned int steps{0};
    std::vector<ompl::base::State*> states;  ///< the propagated states (the last one only, unless intermediate)
    unsigned int valid_steps{0};             ///< steps propagated before the first invalid state
  };

  /** Draws expansion e from the tree as it stands. */
  void draw(Expansion& e, ompl::base::GoalSampleableRegion* goal);
  /** Looks e's nearest state up again where a motion added since its draw (added: in order) is as near to its
   * target; true when that gives another one (e's propagation is dropped). */
  bool reviseNearest(Expansion& e, const std::vector<Motion*>& added);
  /** Propagates e in the world of propagator (any thread). */
  void propagate(Expansion& e, const ompl::control::SpaceInformation& propagator) const;
  /** Adds e's valid states to the tree (and to added); the goal distance of the last; true when it satisfies the goal. */
  bool add(Expansion& e, ompl::base::Goal& goal, control_tree::Progress<Motion>& progress,
           std::vector<Motion*>& added);
  void freeMemory();

  const ompl::control::SpaceInformation* siC_;
  std::vector<ompl::control::SpaceInformationPtr> propagators_;
  ompl::base::StateSamplerPtr sampler_;
  ompl::control::ControlSamplerPtr control_sampler_;  ///< as OMPL's SimpleDirectedControlSampler uses it (one sample)
  std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;
  ompl::RNG rng_;
  double goal_bias_{0.05};
  bool interchangeable_worlds_;
  bool state_free_controls_;
  bool intermediate_states_{false};
  Motion* last_goal_motion_{nullptr};
};

}  // namespace ontological_planner::core

#endif
