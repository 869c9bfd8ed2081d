#ifndef ONTOLOGICAL_PLANNER_BATCH_PDST_H
#define ONTOLOGICAL_PLANNER_BATCH_PDST_H

#include "ontological_planner/control_tree.h"

#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/datastructures/BinaryHeap.h>

#include <atomic>
#include <memory>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The planner behind "PDST": Path-Directed Subdivision Trees (Ladd and Kavraki 2004), as OMPL's control PDST
 * grows them, whose motions remember where they went so that they are propagated once.
 *
 * Each iteration takes the motion segment of the lowest score (its priority over its cell's volume), doubles its
 * priority, picks a state along it, samples a control from there (and a target, with the goal bias the goal's, which a
 * single control sample does not use), propagates while valid, splits the new motion where it crosses cells of the
 * binary space partition of the projection, and halves the selected segment's cell, splitting the segments in it
 * again. OMPL's PDST propagates each motion again, a step at a time, every time it splits it (most of its time); here
 * a propagation keeps the projection of each state it passes, so splits are found without propagating, and a state
 * along a motion is propagated from the motion's start only when an expansion starts there (a motion propagated a
 * step at a time goes through the same states: gtest AMotionPropagatedAStepAtATimeGoesThroughTheSameStates). With
 * one world it grows OMPL's PDST tree, state for state.
 *
 * With n propagators (one per thread of PlannerParameters::threads) the threads grow the one tree
 * (ExpansionPipeline): each draws the next expansion (segment, state along it, target, and where controls do not
 * depend on the state the control and duration), propagates it in its world while the others draw and add, and the
 * motions join the tree, each followed by its subdivision, in the order drawn; a draw follows the addition of the
 * expansion a window before it, so the same seed and number of propagators give the same tree. Where the controls
 * depend on the state (knowledge), the draw reaches the state along the segment and samples the control from it.
 */
class BatchPDST : public ompl::base::Planner
{
public:
  /** \brief propagators: the SpaceInformation of each thread's world (none: si's own world, one thread);
   * interchangeable worlds: a propagation gives the same in any of them (ExpansionPipeline); state-free controls:
   * the control sampler ignores the state (the baseline's).
   * \throws std::invalid_argument for a propagator over another state space. */
  BatchPDST(const ompl::control::SpaceInformationPtr& si, std::vector<ompl::control::SpaceInformationPtr> propagators,
            bool interchangeable_worlds, bool state_free_controls);
  ~BatchPDST() override;

  /** \brief Bytes of the states along the motions a planner keeps, so that an expansion starting along a motion
   * copies its state instead of propagating to it; beyond it the motions keep their projections only. */
  static constexpr size_t kKeptStatesBudget = size_t{128} << 20;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  void setGoalBias(double goal_bias) { goal_bias_ = goal_bias; }
  double getGoalBias() const { return goal_bias_; }

private:
  /** One propagated control: its states' projections, one per step from its start (index 0) to its end, and while
   * the budget lasts its states' values after each step. */
  struct Trajectory
  {
    ompl::base::State* start{nullptr};
    ompl::base::State* end{nullptr};  ///< the start itself for a root
    ompl::control::Control* control{nullptr};  ///< none for a root
    unsigned int steps{0};
    std::vector<double> projections;
    std::vector<double> states;  ///< empty, or the values of the states after steps 1 to steps
    const Trajectory* parent{nullptr};
    unsigned int branch_step{0};  ///< start is the state branch_step steps along parent
  };

  struct Cell;
  struct Segment;
  /** The heap's order: a segment of lower score first. */
  struct LowerScore
  {
    bool operator()(const Segment* a, const Segment* b) const;
  };
  using Heap = ompl::BinaryHeap<Segment*, LowerScore>;

  /** OMPL's PDST motion: steps offset to offset + steps of a trajectory, whose states after the first and before the
   * last lie in one cell. */
  struct Segment
  {
    Trajectory* trajectory{nullptr};
    unsigned int offset{0};
    unsigned int steps{0};
    double priority{0.0};
    Cell* cell{nullptr};
    Heap::Element* heap_element{nullptr};

    double score() const;
  };

  /** A cell of the binary space partition of the projection; segments are kept in leaves. */
  struct Cell
  {
    Cell(double volume, ompl::base::RealVectorBounds bounds, unsigned int split_dimension);

    /** Halves the cell across its split dimension. */
    void subdivide(unsigned int dimensions);
    /** The leaf under this cell holding the projection. */
    Cell* stab(const double* projection);
    void add(Segment* segment);

    double volume;
    unsigned int split_dimension;
    double split_value{0.0};
    std::unique_ptr<Cell> left, right;
    ompl::base::RealVectorBounds bounds;
    std::vector<Segment*> segments;
  };

  /** One drawn expansion: from the state branch_step steps along from's trajectory, with control for steps. */
  struct Expansion
  {
    Segment* selected{nullptr};
    const Trajectory* from{nullptr};
    unsigned int branch_step{0};
    ompl::base::State* branch{nullptr};  ///< the state it starts from (drawn where controls depend on it)
    ompl::base::State* target{nullptr};
    ompl::control::Control* control{nullptr};
    unsigned int steps{0};
    unsigned int valid_steps{0};  ///< steps propagated before the first invalid state
    ompl::base::State* end{nullptr};
    ompl::base::State* scratch{nullptr};
    std::vector<double> projections;  ///< of the states from the branch (index 0) to the end
    std::vector<double> states;       ///< the values of the states after each step, while the budget lasts
  };

  using Progress = control_tree::Progress<const Trajectory>;

  /** Draws e: the segment of the lowest score (its priority doubled), the state along it, the target, the control
   * and duration, where they depend on the state reaching the state along it in world, the drawing thread's. */
  void draw(Expansion& e, ompl::base::GoalSampleableRegion* goal, const ompl::control::SpaceInformation& world);
  /** Reaches e's branch state in world (where the draw did not) and propagates e's control while valid, keeping the
   * projection of each state. */
  void propagate(Expansion& e, const ompl::control::SpaceInformation& world) const;
  /** The state steps along trajectory, into state. */
  void stateAlong(const Trajectory& trajectory, unsigned int steps, ompl::base::State* state,
                  const ompl::control::SpaceInformation& world) const;
  /** Samples e's control from e.branch and its duration. */
  void sampleControl(Expansion& e);
  /** Adds e's motion if it lasted the shortest duration, then subdivides the selected segment's cell; true when the
   * motion satisfies the goal (nothing is subdivided then). */
  bool add(Expansion& e, ompl::base::Goal& goal, Progress& progress);
  /** Puts segment into the leaves under cell, split where its states cross from one leaf into another. */
  void addSegment(Segment* segment, Cell* cell);
  void updateHeap(Segment* segment);
  /** Halves cell and splits its segments across the halves. */
  void subdivide(Cell* cell);
  Trajectory* addRoot(const ompl::base::State* state);
  std::shared_ptr<ompl::control::PathControl> pathTo(const Trajectory* end) const;
  void freeMemory();

  const ompl::control::SpaceInformation* siC_;
  std::vector<ompl::control::SpaceInformationPtr> propagators_;
  bool interchangeable_worlds_;
  bool state_free_controls_;
  ompl::base::ProjectionEvaluatorPtr projection_;
  ompl::base::StateSamplerPtr sampler_;
  ompl::control::ControlSamplerPtr control_sampler_;
  std::vector<std::unique_ptr<Trajectory>> trajectories_;
  std::vector<std::unique_ptr<Segment>> segments_;
  std::unique_ptr<Cell> partition_;
  Heap heap_;
  ompl::RNG rng_;
  double goal_bias_{0.05};
  unsigned int iteration_{1};
  size_t kept_bytes_{0};
  std::atomic<bool> keeping_states_{true};  ///< read by the propagating threads: the budget is not spent
  const Trajectory* last_goal_{nullptr};
};

}  // namespace ontological_planner::core

#endif
