#ifndef ONTOLOGICAL_PLANNER_MOTION_PLANNER_H
#define ONTOLOGICAL_PLANNER_MOTION_PLANNER_H

#include "ontological_planner/knowledge_goal.h"

#include <ompl/base/Planner.h>

#include <atomic>
#include <functional>
#include <optional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief Lets another thread stop a plan before its time limit (a shutdown, a reasoner that is gone), with
 * the reason the result reports. The planner checks it at every iteration; thread-safe.
 */
class PlanCancellation
{
public:
  /** \brief Asks the plan to stop; the first reason given is the one reported. */
  void cancel(const std::string& reason)
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!cancelled_)
      reason_ = reason;
    cancelled_ = true;
  }
  bool cancelled() const { return cancelled_; }
  std::string reason() const
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    return reason_;
  }

private:
  std::atomic<bool> cancelled_{false};
  mutable std::mutex mutex_;
  std::string reason_;
};

/** \brief A planning request. */
struct PlanRequest
{
  std::string planner{"KPIECE1"};  ///< KPIECE1, RRT, PDST, SST or EST
  double time_limit{10.0};         ///< s
  unsigned int seed{1};            ///< >= 1 (OMPL cannot use 0): the same seed gives the same tree
  bool use_knowledge{true};
  PlannerParameters parameters;
  std::shared_ptr<const PlanCancellation> cancellation;  ///< none: the plan runs to its time limit or solution
  std::shared_ptr<PlanProgress> progress;                ///< none: nobody watches the tree grow
};

/** \brief A manipulation region as it stood at the start of a plan (for whoever draws the plan). */
struct StartRegion
{
  std::string object, element;
  size_t body{0};     ///< the owner, in Scene::bodies
  PlanarBox local;    ///< in the owner's frame
  PlanarBox world;    ///< in the scene frame, at the owner's start pose
  bool valid{false};  ///< valid_region/3 of the start
};

/** \brief A manipulation the re-simulated solution made: a body that moved, from where, why it could. */
struct ExplainedStep
{
  std::string body;
  std::string element;         ///< the region of body the robot was in when the body started to move ("" if none)
  std::string action{"push"};  ///< push, pick (grasped at t_start, carried until t_end) or place (put down at t_start)
  double t_start{0.0}, t_end{0.0};  ///< s
  double displacement{0.0};    ///< m, between the body's poses at t_start and t_end
  std::string reason;          ///< the knowledge that allowed it, or "no knowledge" in the baseline
};

/** \brief The outcome of Algorithm 1, with the re-simulated solution. */
struct PlanResult
{
  bool success{false};  ///< an exact solution that re-simulates to the goal without forbidden contact
  bool exact{false};    ///< the planner reported an exact solution
  bool attempted{false};  ///< the planner ran: false when the request, the scene or its knowledge was refused
  bool infeasible{false};  ///< with knowledge: the reasoner proved the goal cannot be freed (message says why)
  std::string message;
  unsigned int seed{0};  ///< the seed of the planner instance whose answer this is (PlannerParameters::threads)
  double planning_time{0.0};
  double solution_difference{0.0};  ///< goal distance of the best path's end (0 for an exact solution)
  double solution_length{0.0};      ///< length of the best path in the state space's metric
  unsigned int tree_states{0};
  size_t robot{0};                                ///< index of the robot in Scene::bodies
  std::vector<double> times;                      ///< time of each trajectory sample
  std::vector<std::vector<Pose2D>> trajectory;    ///< poses of all bodies (Scene::bodies order) per sample
  std::vector<std::pair<Pose2D, Pose2D>> tree;    ///< robot positions of each tree edge
  /// reasoner traffic of the answer's planner and of the worlds that propagated its tree (zeros in the baseline)
  KnowledgeInstantiator::Statistics knowledge;
  double goal_radius{0.0};                        ///< of the goal region (K)
  std::vector<StartRegion> start_regions;         ///< the manipulation regions at the start (both modes)
  std::vector<StartRegion> start_grasp_regions;   ///< the grasp regions at the start (a robot with a gripper)
  /// with knowledge: where kappa of the start lets the body to carry be put down (world boxes; none in the baseline)
  std::vector<PlanarBox> start_place_regions;
  /// per trajectory sample, the validity of each start region: with knowledge kappa of the sample (rule 4),
  /// in the baseline, which has no kappa, the start's
  std::vector<std::vector<bool>> region_validity;
  std::vector<std::string> manipulation_steps;  ///< per trajectory sample: what the guidance leads to there
  std::vector<int> held;  ///< per trajectory sample: the body the robot holds (Scene::bodies index), -1 for none
  std::vector<ExplainedStep> steps;  ///< the manipulations of the re-simulated solution, in the order they began
};

/** \brief True when body ends the trajectory elsewhere than it began it (by more than a millimetre or milliradian). */
bool bodyMoved(const PlanResult& result, size_t body);

/** \brief Names of the planners create() knows. */
const std::vector<std::string>& plannerNames();

/** \brief The values of PlannerParameters::parallel_mode. */
const std::vector<std::string>& parallelModes();

/** \brief Whether a request for the planner in that parallel_mode, with knowledge or not, grows one tree whose
 * expansions several worlds propagate at once (BatchKPIECE1, BatchRRT, StateGuidedSST, BatchEST, BatchPDST), else it
 * races instances. */
bool growsOneTree(const std::string& planner, const std::string& parallel_mode, bool use_knowledge);

/**
 * \brief Creates a planner by name with its parameters (goal_bias, then ompl_parameters through its ParamSet).
 * KPIECE1 is BatchKPIECE1, RRT BatchRRT and SST StateGuidedSST, propagating in each of propagators at once (none:
 * in si's world alone), whose worlds are interchangeable when a propagation gives the same in each;
 * state_free_controls: si's controls are sampled whatever the state (no knowledge), so RRT, SST and PDST grow the
 * tree of one thread with any number (SST with knowledge too: its controls and goal samples are drawn again from
 * another state with the same numbers).
 * \throws std::invalid_argument for an unknown planner, an unknown OMPL parameter or a value it refuses.
 */
ompl::base::PlannerPtr createPlanner(const std::string& name, const ompl::control::SpaceInformationPtr& si,
                                     const PlannerParameters& parameters,
                                     const std::vector<ompl::control::SpaceInformationPtr>& propagators = {},
                                     bool interchangeable_worlds = false, bool state_free_controls = false);

/** \brief Makes the planner of a problem, once its goal and controls are set. */
using PlannerFactory = std::function<ompl::base::PlannerPtr(const ompl::control::SpaceInformationPtr&)>;

/**
 * \brief The OMPL problem of a request on setup, as Algorithm 1 poses it: the start, the goal region
 * (KnowledgeGoal with the request's seed and progress), with knowledge the guided control sampler
 * (KnowledgeControlSampler with the request's heading_bias and heading_spread), the planner make_planner gives,
 * and the path-length objective that stops at the first solution; set up.
 */
void setUpPlanningProblem(PlanningSetup& setup, const PlanRequest& request, const PlannerFactory& make_planner);

/**
 * \brief The smart motion planner (Algorithm 1) for one scene: ReadTheWorld was loadScene, FormulateOntology
 * happens per request; OMPL grows the tree through KnowledgePropagator and KnowledgeGoal; the solution is
 * re-simulated from the start in a fresh physics world before it is reported.
 */
class MotionPlanner
{
public:
  MotionPlanner(const Scene& scene, Reasoner& reasoner) : scene_(scene), reasoner_(reasoner) {}
  /** The planner keeps a reference to the scene: a temporary one would be gone before the first plan. */
  MotionPlanner(Scene&& scene, Reasoner& reasoner) = delete;

  /** \brief Plans; bad requests and reasoner failures give success=false with a message (no throw). */
  PlanResult plan(const PlanRequest& request);
  /**
   * \brief The start of a plan without planning (for whoever draws the scene as soon as it is loaded): the
   * robot, goal radius and regions with their validity at the start; attempted stays false, message says
   * what was wrong if the scene or its knowledge was refused.
   */
  PlanResult describe(const PlanRequest& request);

private:
  /** The options of the request's planning setups: with several threads they share reasoner_lock_. */
  PlanningOptions optionsOf(const PlanRequest& request);
  /** With knowledge: whether the reasoner proves that the goal cannot be freed (goal_infeasible/2); says why. */
  bool provenInfeasible(PlanResult& result);
  /** What the plan started from: the robot, the goal radius and the regions with their validity. */
  void describeStart(const PlanningSetup& setup, PlanResult& result);
  /** setUpPlanningProblem with the request's planner (a batch planner propagating in propagators), its samplers
   * allocated. */
  static void setUpInstance(PlanningSetup& setup, const PlanRequest& request,
                            const std::vector<ompl::control::SpaceInformationPtr>& propagators);
  /** Has the planner allocate its samplers now, while OMPL's seed sequence is this instance's alone. */
  static void allocateSamplers(ompl::control::SimpleSetup& ss);
  /** One planner instance's run on its own setup: grows the tree, and re-simulates and explains a solution;
   *  stops early when stop() turns true (another instance has won). */
  void runInstance(PlanningSetup& setup, const PlanRequest& request, const std::function<bool()>& stop,
                   PlanResult& result);
  /** Lets the planner grow its tree until a solution, the time limit, the cancellation or stop(); times it. */
  static ompl::base::PlannerStatus growTree(PlanningSetup& setup, const PlanRequest& request,
                                            const std::function<bool()>& stop, PlanResult& result);
  /** The tree's size and robot edges, and the best path's goal distance and length. */
  static void readTree(PlanningSetup& setup, PlanResult& result);
  /** Re-simulates controls from the start in a fresh world (same K); fills the trajectory; "" or what went wrong. */
  std::string resimulate(const PlanRequest& request, const AbstractKnowledge& knowledge,
                         const ompl::control::PathControl& path, PlanResult& result);

  const Scene& scene_;
  Reasoner& reasoner_;
  std::mutex reasoner_lock_;  ///< held by racing planner instances while they ask the reasoner (one world)
};

}  // namespace ontological_planner::core

#endif
