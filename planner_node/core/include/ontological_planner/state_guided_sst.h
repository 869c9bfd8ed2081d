#ifndef ONTOLOGICAL_PLANNER_STATE_GUIDED_SST_H
#define ONTOLOGICAL_PLANNER_STATE_GUIDED_SST_H

#include "ontological_planner/drawn_numbers.h"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <ompl/control/PathControl.h>

#include <deque>
#include <limits>
#include <memory>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The planner behind "SST": Stable Sparse RRT (Li, Littlefield, Bekris 2016) whose controls are sampled
 * from the state they start from, so that knowledge guides it as it guides the other planners.
 *
 * Each iteration samples a target (the goal's sample with probability goal_bias), selects the cheapest active tree
 * state within selection_radius of it (else the nearest active one), samples a control from that state and a
 * duration, and propagates while valid; a motion of at least the shortest duration is kept up to its first
 * invalid state (OMPL's SST drops a motion that turns invalid midway, and samples controls without the state).
 * A kept motion enters the tree if no tree state lies within pruning_radius of its end (a new witness) or if it
 * reaches the witness's ball more cheaply than the witness's representative, or, with knowledge, nearer the goal
 * (the goal's distance follows the clearing plan, so a push that got further along it is not pruned for a cheaper
 * state that did not), which then turns inactive; inactive leaves are removed. Costs are those of the problem's optimisation objective (path length unless set); the
 * search ends when a solution's cost satisfies it.
 *
 * With n propagators (one per thread of PlannerParameters::threads) the threads grow the one tree: each draws the
 * next expansion (target, selection, control, duration), propagates it in its world while the others draw and
 * add, and the motions are judged against the witnesses and join the tree in the order drawn (ExpansionPipeline:
 * the same seed and number of propagators give the same tree). A state an expansion in flight starts from
 * counts as one of its children until the expansion is added, so it is not removed meanwhile (those drawn after the
 * expansion that reaches the goal are let go when the search ends, so the tree is the same whatever the threads'
 * timing). Over interchangeable
 * worlds it grows the very tree of one thread where its draws can be made again from another state with the same
 * numbers: controls that do not depend on the state (no knowledge), or a RedrawableControlSampler's (knowledge's).
 * Right before an expansion is judged, if motions joined the tree since its draw, its target is sampled again from
 * the same numbers where it was a RedrawableGoalSampler's goal sample (knowledge's: from the best state so far),
 * its state is selected again, and where that gives another state the expansion is propagated again from it, with
 * the control its numbers give from that state (its duration stays the one drawn).
 */
class StateGuidedSST : public ompl::base::Planner
{
public:
  /** \brief propagators: the SpaceInformation of each thread's world (none: si's own world, one thread);
   * interchangeable worlds: a propagation gives the same in any of them (ExpansionPipeline).
   * \throws std::invalid_argument for a propagator over another state space. */
  explicit StateGuidedSST(const ompl::control::SpaceInformationPtr& si,
                          std::vector<ompl::control::SpaceInformationPtr> propagators = {},
                          bool interchangeable_worlds = true, bool state_free_controls = false);
  ~StateGuidedSST() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  void setGoalBias(double goal_bias) { goal_bias_ = goal_bias; }
  double getGoalBias() const { return goal_bias_; }
  void setSelectionRadius(double radius) { selection_radius_ = radius; }
  double getSelectionRadius() const { return selection_radius_; }
  void setPruningRadius(double radius) { pruning_radius_ = radius; }
  double getPruningRadius() const { return pruning_radius_; }

private:
  struct Motion
  {
    ompl::base::State* state{nullptr};
    ompl::control::Control* control{nullptr};
    unsigned int steps{0};
    Motion* parent{nullptr};
    ompl::base::Cost cost;
    unsigned int children{0};
    bool inactive{false};
    double goal_distance{0.0};  ///< with knowledge: the goal's distance of state (0 without)
  };

  /** A point of the sparse set and the tree state representing its ball (the cheapest that reached it). */
  struct Witness
  {
    ompl::base::State* state{nullptr};
    Motion* representative{nullptr};
  };

  /** One drawn expansion: from a tree state with control for steps; what propagation made of it. */
  struct Expansion
  {
    ompl::base::State* target{nullptr};
    bool goal_target{false};      ///< target is a goal sample
    DrawnNumbers target_numbers;  ///< a redrawable goal sample's
    size_t drawn_after{0};        ///< how many expansions had been judged when it was drawn
    Motion* from{nullptr};
    double from_distance{0.0};  ///< from's distance to target
    bool outdated{false};       ///< a motion added since the draw might be selected from target instead of from
    ompl::control::Control* control{nullptr};
    DrawnNumbers control_numbers;  ///< a redrawable control's
    unsigned int steps{0};
    ompl::base::State* end{nullptr};
    unsigned int valid_steps{0};  ///< steps propagated before the first invalid state
  };

  /** What the additions came to: the solution, else the path nearest the goal. */
  struct Progress
  {
    std::shared_ptr<ompl::control::PathControl> solution;
    std::shared_ptr<ompl::control::PathControl> approximation;
    ompl::base::Cost solution_cost;
    double approximation_distance{std::numeric_limits<double>::infinity()};
  };

  /** Draws e from the tree as it stands; e.from counts it as a child until add(). */
  void draw(Expansion& e, ompl::base::GoalSampleableRegion* goal);
  /** Draws e again from the tree and knowledge as they stand: its target where redrawable, its state where the
   * target moved, e is outdated or its state turned inactive, then its control where redrawable (from the same state
   * too: knowledge may have changed); true when that gives another state (e's child count moves to it, and the
   * state drawn is removed if it has turned an inactive leaf) or another control. scratch, scratch_control: a state
   * and a control of the planner's. */
  bool redraw(Expansion& e, ompl::base::State* scratch, ompl::control::Control* scratch_control);
  /** Marks the expansions in flight whose selection the motion just added might change (outdated). */
  void outdate(const Motion* added, const std::deque<Expansion*>& in_flight) const;
  /** Judges e's motion against the witnesses and adds it (outdating those in flight it concerns); true when the
   * search is over (the cost satisfied). */
  bool add(Expansion& e, ompl::base::Goal& goal, Progress& progress, const std::deque<Expansion*>& in_flight);
  Motion* selectNode(const ompl::base::State* target) const;
  /** With knowledge the goal region's distance of state (the guidance's, which follows the clearing plan); 0 without. */
  double goalDistance(const ompl::base::Goal& goal, const ompl::base::State* state) const;
  /** The witness whose ball holds state, or nullptr when none lies within pruning_radius. */
  Witness* witnessOf(const ompl::base::State* state) const;
  /** Makes motion the representative of witness (a new one at motion's state if witness is nullptr). */
  void represent(Witness* witness, Motion* motion);
  /** An expansion from this state is added, dropped or redrawn from another: one child less, and the state is
   * removed (retire) if it turned inactive meanwhile and is a leaf now. */
  void release(Motion* from);
  /** Turns motion inactive and removes it, and then its ancestors, while it is an inactive leaf. */
  void retire(Motion* motion);
  void freeMemory();

  const ompl::control::SpaceInformation* siC_;
  std::vector<ompl::control::SpaceInformationPtr> propagators_;
  bool interchangeable_worlds_;
  bool state_free_controls_;
  ompl::base::StateSamplerPtr sampler_;
  ompl::control::ControlSamplerPtr control_sampler_;
  RedrawableControlSampler* redrawable_controls_{nullptr};     ///< control_sampler_'s draws made again, if it can
  const RedrawableGoalSampler* redrawable_goal_{nullptr};      ///< the goal's samples drawn again, if it can
  std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;         ///< the active and inactive tree states
  std::shared_ptr<ompl::NearestNeighbors<Witness*>> witnesses_;
  ompl::base::OptimizationObjectivePtr objective_;
  ompl::RNG rng_;
  double goal_bias_{0.05};
  double selection_radius_{0.2};
  double pruning_radius_{0.1};
  Motion* last_goal_motion_{nullptr};
};

}  // namespace ontological_planner::core

#endif
