#ifndef ONTOLOGICAL_PLANNER_EXPANSION_PIPELINE_H
#define ONTOLOGICAL_PLANNER_EXPANSION_PIPELINE_H

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/SpaceInformation.h>

#include <functional>
#include <string>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The worlds a one-tree planner (BatchRRT, BatchKPIECE1, StateGuidedSST, BatchEST, BatchPDST) propagates
 * its expansions in, and the order its threads draw, propagate and add them in.
 *
 * The worlds are those of the propagators, the space informations of separate planning setups over the same
 * scene and knowledge (one per thread; world 0 the calling thread's). Propagation in them must touch nothing
 * the planner's drawing and adding use.
 *
 * run() is a pipeline without rounds: each thread, as it comes free, draws the next expansion, propagates it in
 * its world while the other threads draw, add and propagate, and comes back for the next. Draws and additions
 * happen one at a time (under a lock a waiting thread spins for, since a draw or an addition takes microseconds and
 * a thread put to sleep and woken again about a propagation's time), in the order of the expansions: expansion k is
 * drawn right after expansion k - w is added, w the window of the tree as it stands (window()), so the draw of k
 * sees exactly the results of the expansions before k - w + 1, whatever the threads' timing. With interchangeable
 * worlds (a propagation gives the same in any of them) any thread propagates any expansion; otherwise expansion k
 * is world k mod n's. Either way the same draws give the same tree. With one world it is the planner's plain loop:
 * draw, propagate, add.
 *
 * A planner whose draws take their random part whatever the tree holds (RRT without knowledge: target, control,
 * duration) can grow exactly the tree of its plain loop: its revise step, right before an addition, redraws the
 * part that depends on the tree (RRT: the nearest state) from the tree as the plain loop would have seen it, and
 * where that changed the expansion is propagated again. Since the tree then does not depend on what a draw saw,
 * the window gives way to eagerness (unless the planner keeps it, Steps::revise_within_window): each propagated
 * expansion is added as soon as those before it are, and a draw waits for a free slot only.
 */
class ExpansionPipeline
{
public:
  static constexpr unsigned int kExpansionsPerWorld = 4;       ///< in flight at most, per world
  static constexpr unsigned int kTreeStatesPerExpansion = 16;  ///< of the window (chain_2/chain_3/weak_push runs)

  /** What run() asks of its planner: each call but propagate one at a time, in the expansions' order. */
  struct Steps
  {
    std::function<size_t()> window;  ///< how many expansions may be in flight when the next is drawn
    /// draws the next expansion into a slot; world: the drawing thread's, for a draw that propagates
    std::function<void(size_t slot, const ompl::control::SpaceInformation& world)> draw;
    std::function<void(size_t slot, const ompl::control::SpaceInformation& world)> propagate;  ///< any thread
    std::function<bool(size_t slot)> add;  ///< adds a slot's expansion to the tree; true: the goal is reached
    /// optional, right before add: the planner redraws what the additions since the draw change of it; true: the
    /// redrawn expansion is propagated again (by the thread that revised it, in its world, while the other threads
    /// draw and propagate within the window), then asked again (false once nothing changed) before it is added
    std::function<bool(size_t slot)> revise;
    /// with revise: the draws keep to the window instead of being eager (a planner that predicts its draws from the
    /// additions in flight, BatchPDST)
    bool revise_within_window{false};
    /// optional, with revise: asked of a propagated expansion after the next to add while a thread waits for that
    /// one: true: the planner drew it again ahead of its turn (it is still revised at its turn); the waiting thread
    /// propagates it again now
    std::function<bool(size_t slot)> revise_ahead;
  };

  /** \throws std::invalid_argument without a world. */
  ExpansionPipeline(const std::vector<ompl::control::SpaceInformationPtr>& propagators, bool interchangeable_worlds);

  /**
   * \brief A one-tree planner's worlds: propagators, or si's own world when there is none.
   * \throws std::invalid_argument for a propagator over another state space than si's (named by planner).
   */
  static std::vector<ompl::control::SpaceInformationPtr>
  worldsOf(const ompl::control::SpaceInformationPtr& si, std::vector<ompl::control::SpaceInformationPtr> propagators,
           const std::string& planner);
  /** \brief Sets up the worlds not set up yet (a planner's setup()). */
  static void setUp(const std::vector<ompl::control::SpaceInformationPtr>& worlds);

  unsigned int worlds() const { return static_cast<unsigned int>(worlds_.size()); }
  /** \brief The window of a tree of tree_states states: one expansion per kTreeStatesPerExpansion, at least one
   * per world, at most slots() (1 with one world). */
  size_t window(size_t tree_states) const;
  /** \brief How many expansions can be in flight, the slots a planner keeps them in. */
  size_t slots() const;

  /**
   * \brief Draws, propagates and adds expansions until ptc holds before a draw or add reaches the goal; returns
   * when every thread is done. After ptc the expansions in flight are added too (in order, until the goal);
   * after the goal they are not. The first exception a step throws in any thread is thrown again, once all have
   * stopped. Returns how many expansions a revise step had propagated again.
   * \throws std::invalid_argument for a revise step over worlds that are not interchangeable.
   */
  size_t run(const Steps& steps, const ompl::base::PlannerTerminationCondition& ptc) const;

private:
  std::vector<ompl::control::SpaceInformationPtr> worlds_;
  bool interchangeable_worlds_;
};

}  // namespace ontological_planner::core

#endif
