// Shared by the core gtests: the paper's scene and the in-process reasoner (one Prolog per process).
#ifndef ONTOLOGICAL_PLANNER_TEST_CORE_FIXTURE_H
#define ONTOLOGICAL_PLANNER_TEST_CORE_FIXTURE_H

#include "ontological_planner/motion_planner.h"
#include "ontological_planner/planning_setup.h"
#include "ontological_planner/prolog_reasoner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/control/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace test_support
{
using namespace ontological_planner::core;

inline const std::string kSource = SOURCE_DIR;

inline PrologReasoner& reasoner()
{
  static PrologReasoner instance(kSource + "/reasoner", {kSource + "/owl/manipulation.owl"});
  return instance;
}

inline const Scene& paperRoom()
{
  static const Scene scene = loadScene(kSource + "/scenes/paper_room/scene.yaml");
  return scene;
}

inline size_t bodyIndex(const Scene& scene, const std::string& name)
{
  for (size_t i = 0; i < scene.bodies.size(); ++i)
    if (scene.bodies[i].name == name)
      return i;
  return scene.bodies.size();
}

/**
 * Expects of every edge of the tree the setup's planner grew (at least min_edges) that it is its control propagated
 * from the parent for its duration, valid to the child's state exactly. Returns how many edges one step more
 * would have made invalid (motions kept up to their first invalid state).
 */
inline unsigned int expectEdgesArePropagations(PlanningSetup& setup, unsigned int min_edges, const std::string& what)
{
  const auto& si = setup.spaceInformation();
  ompl::control::PlannerData data(si);  // with the controls of the edges
  setup.simpleSetup().getPlannerData(data);
  EXPECT_GE(data.numEdges(), min_edges) << what;
  const size_t bytes = setup.physics().stateDimension() * sizeof(double);
  ompl::base::ScopedState<> end(si->getStateSpace()), further(si->getStateSpace());
  unsigned int truncated = 0;
  for (unsigned int v = 0; v < data.numVertices(); ++v)
  {
    std::vector<unsigned int> children;
    data.getEdges(v, children);
    for (const unsigned int w : children)
    {
      const auto& edge = static_cast<const ompl::control::PlannerDataEdgeControl&>(data.getEdge(v, w));
      const auto steps = static_cast<unsigned int>(std::lround(edge.getDuration() / si->getPropagationStepSize()));
      const auto* from = data.getVertex(v).getState();
      EXPECT_GE(steps, si->getMinControlDuration()) << what;
      EXPECT_EQ(si->propagateWhileValid(from, edge.getControl(), static_cast<int>(steps), end.get()), steps) << what;
      EXPECT_TRUE(si->isValid(data.getVertex(w).getState())) << what;
      EXPECT_EQ(std::memcmp(stateValues(end.get()), stateValues(data.getVertex(w).getState()), bytes), 0)
          << what << ": edge " << v << " -> " << w;
      truncated += si->propagateWhileValid(from, edge.getControl(), static_cast<int>(steps + 1), further.get()) == steps;
    }
  }
  return truncated;
}

/** Both answers succeeded with the same tree and robot path. */
inline void expectSameAnswer(const PlanResult& first, const PlanResult& second, const std::string& what)
{
  ASSERT_TRUE(first.success) << what << ": " << first.message;
  ASSERT_TRUE(second.success) << what << ": " << second.message;
  EXPECT_EQ(second.tree_states, first.tree_states) << what;
  ASSERT_EQ(second.trajectory.size(), first.trajectory.size()) << what;
  for (size_t i = 0; i < first.trajectory.size(); ++i)
    ASSERT_EQ(second.trajectory[i][first.robot].x, first.trajectory[i][first.robot].x) << what << " sample " << i;
}

/** With knowledge and without, two threads of a request for the planner over scene (growing one tree: the planner's
 * auto, or one_tree) answer with its seed, the same tree and path twice. */
inline void expectTwoThreadsAnswerTheSameTwice(const Scene& scene, const std::string& planner_name, unsigned int seed,
                                               const std::string& parallel_mode = "auto")
{
  MotionPlanner planner(scene, reasoner());
  for (const bool knowledge : {true, false})
  {
    PlanRequest request;
    request.planner = planner_name;
    request.use_knowledge = knowledge;
    request.seed = seed;
    request.parameters.threads = 2;
    request.parameters.parallel_mode = parallel_mode;
    const auto first = planner.plan(request);
    EXPECT_EQ(first.seed, seed);
    expectSameAnswer(first, planner.plan(request), planner_name + (knowledge ? " knowledge" : " baseline"));
  }
}

/** In each scene (scenes/NAME) and for seeds 1 to 3, the planner without knowledge plans with one thread, then with
 * two, three and eight: each answers with its seed, one thread's tree and path. With knowledge it plans with two
 * threads, then three, four and eight: the same tree and path (one thread's draws; a world that propagates for the
 * planner's meets situations first in the states it propagates through, so one thread's kappa, clearing plans
 * included, is met otherwise). Eight threads on fewer cores leave many expansions in flight, in an order of the
 * scheduler's, when the goal is reached. */
inline void expectTheTreeOfOneThreadWithMore(const std::string& planner_name, const std::vector<std::string>& scenes,
                                             bool use_knowledge = false)
{
  const unsigned int fewest = use_knowledge ? 2 : 1;
  for (const auto& name : scenes)
  {
    const Scene scene = loadScene(kSource + "/scenes/" + name + "/scene.yaml");
    MotionPlanner planner(scene, reasoner());
    for (const unsigned int seed : {1u, 2u, 3u})
    {
      PlanRequest request;
      request.planner = planner_name;
      request.use_knowledge = use_knowledge;
      request.seed = seed;
      request.parameters.threads = fewest;
      const auto one = planner.plan(request);
      for (const unsigned int threads : {fewest + 1, fewest + 2, 8u})
      {
        const std::string what = name + (use_knowledge ? " knowledge" : " baseline") + " seed " +
                                 std::to_string(seed) + ", " + std::to_string(threads) + " threads";
        request.parameters.threads = threads;
        const auto more = planner.plan(request);
        EXPECT_EQ(more.seed, seed) << what;
        expectSameAnswer(one, more, what);
      }
    }
  }
}

/**
 * A planning problem over scene as MotionPlanner poses it, its planner made by make from the setup's worlds, solved
 * at once (OMPL's seed sequence and the reasoner's world belong to one problem at a time).
 */
struct TreeProblem
{
  using Make = std::function<ompl::base::PlannerPtr(const ompl::control::SpaceInformationPtr& si,
                                                    const std::vector<ompl::control::SpaceInformationPtr>& propagators)>;

  TreeProblem(const Scene& scene, bool knowledge, unsigned int seed, unsigned int worlds, const Make& make)
  {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
    PlanningOptions options;
    options.use_knowledge = knowledge;
    options.reasoner_lock = &reasoner_lock;  // the worlds' threads ask the one reasoner in turn
    const AbstractKnowledge abstract = formulateOntology(reasoner(), scene);  // once, as MotionPlanner does
    // the planner's own setup, and with more than one world one per thread (as MotionPlanner sets them up)
    for (unsigned int w = 0; w < (worlds > 1 ? worlds + 1 : 1); ++w)
      setups.push_back(std::make_unique<PlanningSetup>(scene, reasoner(), options, abstract));
    PlanRequest request;
    request.seed = seed;
    setUpPlanningProblem(*setups.front(), request, [&](const ompl::control::SpaceInformationPtr& si) {
      std::vector<ompl::control::SpaceInformationPtr> propagators;
      for (size_t w = 1; w < setups.size(); ++w)
        propagators.push_back(setups[w]->spaceInformation());
      return make(si, propagators);
    });
    status = setups.front()->simpleSetup().solve(10.0);
  }

  unsigned int treeStates() const
  {
    ompl::base::PlannerData data(setups.front()->spaceInformation());
    setups.front()->simpleSetup().getPlannerData(data);
    return data.numVertices();
  }

  std::vector<double> path() const
  {
    std::vector<double> values;
    const auto& ss = setups.front()->simpleSetup();
    if (ss.haveSolutionPath())
      for (const auto* state : ss.getSolutionPath().getStates())
        for (unsigned int i = 0; i < setups.front()->spaceInformation()->getStateDimension(); ++i)
          values.push_back(stateValues(state)[i]);
    return values;
  }

  std::mutex reasoner_lock;
  std::vector<std::unique_ptr<PlanningSetup>> setups;
  ompl::base::PlannerStatus status;
};

/** Without knowledge, two and three worlds of a planner from make grow the tree and path of one world (seeds 1 and 2
 * of each scene). */
inline void expectSeveralWorldsGrowTheTreeOfOne(const TreeProblem::Make& make, const std::vector<std::string>& scenes)
{
  ASSERT_TRUE(odeRandomPerThread());
  for (const std::string& name : scenes)
  {
    const Scene scene = loadScene(kSource + "/scenes/" + name + "/scene.yaml");
    for (const unsigned int seed : {1u, 2u})
    {
      TreeProblem one(scene, false, seed, 1, make);
      ASSERT_EQ(one.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << name << " seed " << seed;
      for (const unsigned int worlds : {2u, 3u})
      {
        const std::string what = name + " seed " + std::to_string(seed) + ", " + std::to_string(worlds) + " worlds";
        TreeProblem several(scene, false, seed, worlds, make);
        EXPECT_EQ(several.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << what;
        EXPECT_EQ(several.treeStates(), one.treeStates()) << what;
        EXPECT_EQ(several.path(), one.path()) << what;
      }
    }
  }
}

/** Propagates from a state holding the robot at (x, y), commanding (vx, vy) for duration seconds. */
struct PushExperiment
{
  explicit PushExperiment(bool use_knowledge, const Scene& scene = paperRoom()) : scene(scene)
  {
    PlanningOptions options;
    options.use_knowledge = use_knowledge;
    setup = std::make_unique<PlanningSetup>(scene, reasoner(), options);
  }

  /** Propagates the controls (vx, vy) for duration from the scene's start with the robot at (x, y). */
  ompl::base::ScopedState<> run(double x, double y, double vx, double vy, double duration,
                                GripperCommand gripper = GripperCommand::Keep)
  {
    return propagate(startWithRobotAt(x, y), vx, vy, duration, gripper);
  }

  /** The scene's start with the robot at (x, y). */
  ompl::base::ScopedState<> startWithRobotAt(double x, double y) const
  {
    auto start = setup->initialState();
    const auto robot = static_cast<unsigned int>(setup->stateSpace().positionIndex(setup->knowledge().robot));
    start[robot] = x;
    start[robot + 1] = y;
    return start;
  }

  /** The body held in state, if any. */
  std::optional<size_t> held(const ompl::base::ScopedState<>& state) const
  {
    return setup->physics().heldIn(stateValues(state.get()));
  }

  /** Propagates the controls (vx, vy) and, with a gripper, its command for duration from start. */
  ompl::base::ScopedState<> propagate(const ompl::base::ScopedState<>& start, double vx, double vy, double duration,
                                      GripperCommand gripper = GripperCommand::Keep)
  {
    ompl::control::Control* control = setup->spaceInformation()->allocControl();
    double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
    u[0] = vx;
    u[1] = vy;
    if (setup->knowledge().canPick())
      u[2] = gripperValueOf(gripper);
    ompl::base::ScopedState<> result(setup->spaceInformation()->getStateSpace());
    setup->propagator().propagate(start.get(), control, duration, result.get());
    setup->spaceInformation()->freeControl(control);
    return result;
  }

  double bodyCoordinate(const ompl::base::ScopedState<>& state, const std::string& body, int axis) const
  {
    const auto i = static_cast<unsigned int>(setup->stateSpace().positionIndex(bodyIndex(scene, body)));
    return state[i + static_cast<unsigned int>(axis)];
  }

  bool valid(const ompl::base::ScopedState<>& state) const
  {
    return setup->spaceInformation()->isValid(state.get());
  }

  /** The block of body (position, quaternion, velocities) in state. */
  std::vector<double> bodyBlock(const ompl::base::ScopedState<>& state, const std::string& body) const
  {
    const auto i = static_cast<unsigned int>(setup->stateSpace().positionIndex(bodyIndex(scene, body)));
    std::vector<double> block;
    for (unsigned int k = 0; k < 13; ++k)
      block.push_back(state[i + k]);
    return block;
  }

  const Scene& scene;
  std::unique_ptr<PlanningSetup> setup;
};
}  // namespace test_support

#endif
