#ifndef ONTOLOGICAL_PLANNER_PLANNING_SETUP_H
#define ONTOLOGICAL_PLANNER_PLANNING_SETUP_H

#include "ontological_planner/knowledge_propagator.h"

#include <ompl/control/SimpleSetup.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief Parameters of the control planners: the one place of their defaults (the planner node's
 * ~parameters of the same names override them).
 */
struct PlannerParameters
{
  double goal_bias{0.05};             ///< probability of expanding towards the goal (all five planners)
  /// with knowledge: probability that a control sampled from a state (all five planners) heads as the guidance
  /// says at that state
  double heading_bias{0.9};
  double heading_spread{0.35};        ///< rad, largest deviation of a guided control from the heading
  double propagation_step{0.05};      ///< s per propagation step (a multiple of the scene's physics step)
  unsigned int min_control_steps{1};  ///< shortest control duration, in propagation steps
  unsigned int max_control_steps{20}; ///< longest control duration, in propagation steps
  double projection_cell{0.25};       ///< m, cell size of the projection (robot position, push displacement)
  /// threads a request plans with, each with its own ODE world. 1: the same seed gives the same tree. More: as
  /// parallel_mode says
  unsigned int threads{1};
  /// how more than one thread plans. "one_tree" (any planner): one tree whose expansions the threads propagate at
  /// once (BatchKPIECE1, BatchRRT, StateGuidedSST, BatchEST, BatchPDST over ExpansionPipeline): the same seed and
  /// number of threads give the same tree; RRT, SST, PDST and EST without knowledge grow the tree of one thread with
  /// any number.
  /// "race": the planner's instances with seeds seed, seed + 1, ... race; the first
  /// exact, re-simulated solution wins: the answer is the winner's (PlanResult::seed names it), which one wins
  /// depends on the scheduler, and a run of 1 thread with the winner's seed gives the same answer. "auto":
  /// one_tree but for PDST with knowledge, which races (the faster for each on the benchmark,
  /// doc/benchmark/RESULTS.md "Scale and speed")
  std::string parallel_mode{"auto"};
  /** OMPL parameters of the planner by name (its ParamSet, e.g. {"range", "0.5"}), set after the above. */
  std::vector<std::pair<std::string, std::string>> ompl_parameters;
};

/** \brief Options of a physics-based planning problem. */
struct PlanningOptions
{
  bool use_knowledge{true};  ///< false: the paper's baseline (same physics, no kappa)
  KnowledgeInstantiator::Mode knowledge_mode{KnowledgeInstantiator::Mode::Cached};
  PlannerParameters parameters;
  std::mutex* reasoner_lock{nullptr};  ///< shared by setups planning at once over one reasoner (KnowledgeInstantiator)
  /// shared by setups planning one request at once: the situations their worlds have met (KnowledgeInstantiator)
  SharedSituations* shared_situations{nullptr};
  /// the setup's world propagates for another setup's planner (a thread of one tree): kappa without clearing plans
  bool propagation_only{false};
};

/**
 * \brief Everything one planning problem over a scene needs: K from the reasoner, the ODE world, the
 * instantiator of kappa, and an OMPL control SimpleSetup wired with the world state space, planar
 * velocity controls bounded by the robot's speed, the knowledge-aware propagator and the validity checker.
 */
class PlanningSetup
{
public:
  /** \brief \throws ReasonerError or SceneError when the scene and its knowledge cannot be set up. */
  PlanningSetup(const Scene& scene, Reasoner& reasoner, const PlanningOptions& options);

  /** \brief The same, with K already formulated for this scene (a fresh world for the same knowledge). */
  PlanningSetup(const Scene& scene, Reasoner& reasoner, const PlanningOptions& options,
                const AbstractKnowledge& knowledge);

  ompl::control::SimpleSetup& simpleSetup() { return *setup_; }
  const ompl::control::SpaceInformationPtr& spaceInformation() const { return setup_->getSpaceInformation(); }
  PhysicsWorld& physics() { return *physics_; }
  const AbstractKnowledge& knowledge() const { return knowledge_; }
  const Scene& scene() const { return scene_; }
  const WorldStateSpace& stateSpace() const { return *space_; }
  /** \brief nullptr in the baseline. */
  KnowledgeInstantiator* instantiator() { return instantiator_.get(); }
  const KnowledgePropagator& propagator() const { return *propagator_; }
  /** \brief A state holding the scene's initial world. */
  ompl::base::ScopedState<> initialState() const;

private:
  const Scene& scene_;
  AbstractKnowledge knowledge_;
  std::unique_ptr<PhysicsWorld> physics_;
  std::unique_ptr<KnowledgeInstantiator> instantiator_;
  std::shared_ptr<WorldStateSpace> space_;
  std::shared_ptr<KnowledgePropagator> propagator_;
  std::unique_ptr<ompl::control::SimpleSetup> setup_;
};

}  // namespace ontological_planner::core

#endif
