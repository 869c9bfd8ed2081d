#ifndef ONTOLOGICAL_PLANNER_BATCH_PDST_H
#define ONTOLOGICAL_PLANNER_BATCH_PDST_H

#include "ontological_planner/bump_arena.h"
#include "ontological_planner/control_tree.h"

#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The planner behind "PDST": Path-Directed Subdivision Trees (Ladd and Kavraki 2004), as OMPL's control PDST
 * grows them, whose motions remember where they went so that they are propagated once.
 *
 * Each iteration takes the motion segment of the lowest score (its priority over its cell's volume), doubles its
 * priority, picks a state along it, samples a control from there (OMPL's PDST samples a target too, with the goal
 * bias the goal's, which a single control sample does not use: here only the goal bias's number is drawn, so that
 * the planner's random numbers stay in OMPL's order), propagates while valid, splits the new motion where it crosses cells of the
 * binary space partition of the projection, and halves the selected segment's cell, splitting the segments in it
 * again. OMPL's PDST propagates each motion again, a step at a time, every time it splits it (most of its time); here
 * a propagation keeps the projection of each state it passes, so splits are found without propagating, and a state
 * along a motion is propagated from the motion's start only when an expansion starts there (a motion propagated a
 * step at a time goes through the same states: gtest AMotionPropagatedAStepAtATimeGoesThroughTheSameStates). With
 * one world it grows OMPL's PDST tree, state for state.
 *
 * With n propagators (one per thread of PlannerParameters::threads) the threads grow the one tree
 * (ExpansionPipeline). Where the controls do not depend on the state (the baseline) and the worlds are
 * interchangeable, it is the tree of one world, with two expansions in flight: while one is propagated the next is
 * drawn from the segment that its addition will leave on top, predicted (the selected segment's cell halved, the
 * new motion not known yet); the addition then selects the segment on top as one world does, and where that is
 * another (the new motion took the top, about 2-14 % of the draws on the suite's scenes) the draw is made again
 * from the same random numbers and propagated again, the first propagation cut short. Otherwise each thread draws
 * the next expansion (segment, state along it, control and duration; where the controls depend on the state,
 * knowledge, from the state along the segment, reached in the drawing thread's world), the draw halving the
 * selected cell for the draws in flight, and the motions join the tree in the order drawn, a draw following the
 * addition of the expansion a window before it: the same seed and number of propagators give the same tree.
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
   * copies its state instead of propagating to it; beyond it the motions keep their projections only. It counts
   * the motions added. A propagation cut short (drawn again while in flight) or shorter than the shortest duration
   * leaves its room to the next propagation in its world; one drawn again once it had ended leaves what it wrote
   * in its world's memory, uncounted, until the tree is cleared. */
  static constexpr size_t kKeptStatesBudget = size_t{128} << 20;
  /** Expansions in flight at most per world in one world's tree with several worlds (2 worlds without knowledge,
   * weak_push, chain_3, scale_64, 2 seeds each: 2, 3 and 4 within 4 % of each other; 1 was about 10 % slower). */
  static constexpr size_t kOneWorldTreeInFlightPerWorld = 3;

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
    const double* projections{nullptr};  ///< steps + 1 projections, in the planner's tree memory
    const double* states{nullptr};       ///< none, or the values of the states after steps 1 to steps
    const Trajectory* parent{nullptr};
    unsigned int branch_step{0};  ///< start is the state branch_step steps along parent
  };

  struct Cell;

  /** OMPL's PDST motion: steps offset to offset + steps of a trajectory, whose states after the first and before the
   * last lie in one cell. */
  struct Segment
  {
    static constexpr size_t kNotInHeap = ~size_t{0};

    Trajectory* trajectory{nullptr};
    unsigned int offset{0};
    unsigned int steps{0};
    double priority{0.0};
    Cell* cell{nullptr};
    size_t heap_position{kNotInHeap};

    double score() const;
  };

  /** The segments by score, the lowest on top: a binary heap that moves its segments as OMPL's BinaryHeap does, so
   * that segments of equal score come on top in the order of OMPL's PDST. It keeps each segment's score next to it
   * (a percolation reads scores only), taken when the segment is inserted or updated: every change of a segment's
   * priority or cell is followed by its update. */
  class SegmentHeap
  {
  public:
    void insert(Segment* segment);
    /** After segment's score changed. */
    void update(Segment* segment);
    Segment* top() const { return entries_.front().segment; }
    bool empty() const { return entries_.empty(); }
    size_t size() const { return entries_.size(); }
    void clear() { entries_.clear(); }
    /** What the additions in flight do before the next selection: halve a segment's cell, the segment selected
     * (its priority doubled; none: it is already). */
    struct Halving
    {
      const Cell* cell;
      const Segment* selected;
    };
    /** The segment of the lowest score once the halvings are made. */
    const Segment* topOnce(const std::vector<Halving>& halvings) const;

  private:
    struct Entry
    {
      double score;
      Segment* segment;
    };

    void up(size_t position);
    void down(size_t position);
    void place(size_t position, const Entry& entry);

    std::vector<Entry> entries_;
    /** A position topOnce looks at. */
    struct Candidate
    {
      double score;
      unsigned int depth;
      size_t position;
    };
    mutable std::vector<Candidate> open_;  ///< topOnce's positions to look at, in the order the heap brings them up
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

  /** Where an expansion starts: branch_step steps along from's trajectory. */
  struct Branch
  {
    const Trajectory* from{nullptr};
    unsigned int branch_step{0};

    bool operator==(const Branch& other) const { return from == other.from && branch_step == other.branch_step; }
  };

  /** The planner's random numbers in one order, and how many it gave. */
  struct RandomStream
  {
    ompl::RNG rng;
    uint64_t count{0};
  };

  /** One drawn expansion: from the state branch_step steps along from's trajectory, with control for steps. */
  struct Expansion : Branch
  {
    Segment* selected{nullptr};  ///< once selected (right after the addition before it, when that was in flight)
    const Segment* predicted{nullptr};  ///< one world's tree: the segment the additions in flight leave on top
    uint64_t count_after{0};            ///< one world's tree: random numbers drawn by the end of its draw
    Branch redrawn;  ///< the branch of one world's tree where the prediction was not, propagated before the addition
    bool propagate_again{false};
    std::atomic<bool> cut_short{false};  ///< the propagation in flight is of a branch drawn again
    ompl::base::State* branch{nullptr};  ///< the state it starts from (drawn where controls depend on it)
    ompl::control::Control* control{nullptr};
    unsigned int steps{0};
    unsigned int valid_steps{0};  ///< steps propagated before the first invalid state
    ompl::base::State* end{nullptr};
    ompl::base::State* scratch{nullptr};
    /// the projections of the states from the branch (index 0) to the end, in the propagating world's memory
    double* projections{nullptr};
    double* states{nullptr};  ///< none, or the values of the states after each step (while the budget lasts)
  };

  using Progress = control_tree::Progress<const Trajectory>;

  /** Draws e: the segment of the lowest score (its priority doubled; with expansions in flight in one world's tree:
   * the segment predicted on top once they are added), the state along it, the control and duration, where they
   * depend on the state reaching the state along it in world, the drawing thread's. */
  void draw(Expansion& e, bool goal_sampleable, const ompl::control::SpaceInformation& world);
  /** Selects the segment on top for e: its priority doubled. */
  void select(Expansion& e);
  /** The planner's random numbers of a draw from segment, from random: the state along it, and where the goal can be
   * sampled the goal bias's. */
  Branch drawAlong(const Segment& segment, bool goal_sampleable, RandomStream& random) const;
  /** One world's tree, once the expansions before e are added: selects the segment on top and draws from it with
   * the random numbers in one world's order; where that gives another branch than e's draw, e is drawn again (its
   * propagation cut short), and where the selection or the count of random numbers is not the draw's, the draws in
   * flight after it are predicted again. */
  void selectInOrder(Expansion& e, bool goal_sampleable);
  /** e to start from branch: where e was drawn from another, e is to be propagated again (its propagation in
   * flight cut short). */
  void redraw(Expansion& e, const Branch& branch);
  /** Where e's branch was drawn again: puts it in place; true (e is propagated again). */
  bool takeRedrawn(Expansion& e);
  /** Reaches e's branch state in world (where the draw did not) and propagates e's control while valid, keeping the
   * projection of each state. */
  void propagate(Expansion& e, const ompl::control::SpaceInformation& world) const;
  /** True when e's motion lasted the shortest duration: it is added (unless propagated again). */
  bool lastsTheShortestDuration(const Expansion& e) const;
  /** The memory of world's propagations. \throws std::logic_error for a world that is not a propagator. */
  BumpArena& worldMemory(const ompl::control::SpaceInformation& world) const;
  /** The state steps along trajectory, into state. */
  void stateAlong(const Trajectory& trajectory, unsigned int steps, ompl::base::State* state,
                  const ompl::control::SpaceInformation& world) const;
  /** Samples e's control from e.branch and its duration. */
  void sampleControl(Expansion& e);
  /** Adds e's motion if it lasted the shortest duration, then subdivides the selected segment's cell; true when the
   * motion satisfies the goal (nothing is subdivided then). Then selects for the expansion in flight after e. */
  bool add(Expansion& e, ompl::base::Goal& goal, bool goal_sampleable, Progress& progress);
  /** add()'s motion and subdivision. */
  bool addMotion(Expansion& e, ompl::base::Goal& goal, Progress& progress);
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
  ompl::base::StateSamplerPtr sampler_;  ///< allocated as OMPL's PDST allocates it (its seed), never drawn from
  ompl::control::ControlSamplerPtr control_sampler_;
  BumpArena tree_memory_;  ///< the trajectories and segments (under the order lock)
  /// per propagator, written by the thread propagating in it only: the projections and kept states of its motions
  std::vector<std::unique_ptr<BumpArena>> world_memory_;
  std::vector<Trajectory*> trajectories_;
  std::unique_ptr<Cell> partition_;
  SegmentHeap heap_;
  RandomStream random_;  ///< the draws' random numbers, in the order of the draws
  /// the tree of one world with several: controls independent of the state, interchangeable worlds
  bool one_world_tree_{false};
  /// windowed tree of several worlds (knowledge): a draw halves the selected cell, not the addition
  bool halves_at_draw_{false};
  /// one world's tree: the random numbers in one world's order (a copy of random_ at each solve; optional, since
  /// constructing an ompl::RNG takes a seed of OMPL's sequence, which would change one world's tree)
  std::optional<RandomStream> in_order_;
  std::deque<Expansion*> in_flight_;    ///< one world's tree: drawn and not added, in order
  std::vector<SegmentHeap::Halving> halvings_;
  double goal_bias_{0.05};
  unsigned int iteration_{1};
  size_t kept_bytes_{0};
  std::atomic<bool> keeping_states_{true};  ///< read by the propagating threads: the budget is not spent
  const Trajectory* last_goal_{nullptr};
};

}  // namespace ontological_planner::core

#endif
