#include "ontological_planner/motion_planner.h"
#include "ontological_planner/plan_explanation.h"

#include "ontological_planner/batch_est.h"
#include "ontological_planner/batch_kpiece1.h"
#include "ontological_planner/batch_pdst.h"
#include "ontological_planner/batch_rrt.h"
#include "ontological_planner/knowledge_control_sampler.h"
#include "ontological_planner/state_guided_sst.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/PathControl.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace ontological_planner::core
{
namespace
{

/** Seeds every OMPL RNG created from now on (the planner's, the samplers'); OMPL warns after the first time. */
void seedOmpl(unsigned int seed)
{
  const auto level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  ompl::msg::setLogLevel(level);
}

/** The time limit, or earlier when the request's cancellation is set or stop() turns true. */
ompl::base::PlannerTerminationCondition terminationCondition(const PlanRequest& request,
                                                             const std::function<bool()>& stop)
{
  const auto cancellation = request.cancellation;
  return ompl::base::plannerOrTerminationCondition(
      ompl::base::timedPlannerTerminationCondition(request.time_limit),
      ompl::base::PlannerTerminationCondition(
          [cancellation, stop] { return (cancellation && cancellation->cancelled()) || stop(); }));
}

constexpr unsigned int kMaxThreads = 64;

template <typename Planner, typename... Arguments>
ompl::base::PlannerPtr withGoalBias(const ompl::control::SpaceInformationPtr& si, double goal_bias,
                                    Arguments&&... arguments)
{
  auto planner = std::make_shared<Planner>(si, std::forward<Arguments>(arguments)...);
  planner->setGoalBias(goal_bias);
  return planner;
}
}  // namespace

bool bodyMoved(const PlanResult& result, size_t body)
{
  if (result.trajectory.empty())
    return false;
  const auto& first = result.trajectory.front()[body];
  const auto& last = result.trajectory.back()[body];
  return std::hypot(last.x - first.x, last.y - first.y) > 1e-3 || std::abs(last.yaw - first.yaw) > 1e-3;
}

const std::vector<std::string>& plannerNames()
{
  static const std::vector<std::string> names{"KPIECE1", "RRT", "PDST", "SST", "EST"};
  return names;
}

const std::vector<std::string>& parallelModes()
{
  static const std::vector<std::string> modes{"auto", "race", "one_tree"};
  return modes;
}

bool growsOneTree(const std::string& planner, const std::string& parallel_mode, bool use_knowledge)
{
  // PDST's one tree with knowledge needs more states than one thread's where its times vary most (RESULTS.md
  // "Scale and speed"); without, it is one thread's tree
  return parallel_mode == "one_tree" || (parallel_mode == "auto" && (planner != "PDST" || !use_knowledge));
}

ompl::base::PlannerPtr createPlanner(const std::string& name, const ompl::control::SpaceInformationPtr& si,
                                     const PlannerParameters& p,
                                     const std::vector<ompl::control::SpaceInformationPtr>& propagators,
                                     bool interchangeable_worlds, bool state_free_controls)
{
  ompl::base::PlannerPtr planner;
  if (name == "KPIECE1")
    planner = withGoalBias<BatchKPIECE1>(si, p.goal_bias, propagators, interchangeable_worlds);
  else if (name == "RRT")
    planner = withGoalBias<BatchRRT>(si, p.goal_bias, propagators, interchangeable_worlds, state_free_controls);
  else if (name == "PDST")
    planner = withGoalBias<BatchPDST>(si, p.goal_bias, propagators, interchangeable_worlds, state_free_controls);
  else if (name == "SST")
    planner = withGoalBias<StateGuidedSST>(si, p.goal_bias, propagators, interchangeable_worlds, state_free_controls);
  else if (name == "EST")
    planner = withGoalBias<BatchEST>(si, p.goal_bias, propagators, interchangeable_worlds, state_free_controls);
  else
  {
    std::string known;
    for (const auto& n : plannerNames())
      known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown planner '" + name + "' (known: " + known + ")");
  }
  for (const auto& [key, value] : p.ompl_parameters)
    if (!planner->params().setParam(key, value))
    {
      std::vector<std::string> names;
      planner->params().getParamNames(names);
      std::string known;
      for (const auto& n : names)
        known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument(name + " refuses parameter '" + key + "' = '" + value + "' (its parameters: " +
                                  known + ")");
    }
  return planner;
}

namespace
{
/** What is wrong with a request before anything is planned, if anything. */
std::optional<std::string> requestProblem(const PlanRequest& request)
{
  if (!(request.time_limit > 0.0) || !std::isfinite(request.time_limit))
    return "time_limit must be a positive number of seconds, got " + std::to_string(request.time_limit);
  if (!(request.parameters.heading_bias >= 0.0 && request.parameters.heading_bias <= 1.0))
    return "heading_bias must be a probability in [0, 1], got " + std::to_string(request.parameters.heading_bias);
  if (!(request.parameters.heading_spread >= 0.0 && request.parameters.heading_spread <= M_PI))
    return "heading_spread must be an angle in [0, pi] rad, got " + std::to_string(request.parameters.heading_spread);
  if (request.seed == 0)
    return "seed must be at least 1 (OMPL cannot be seeded with 0)";
  const unsigned int threads = request.parameters.threads;
  if (threads < 1 || threads > kMaxThreads)
    return "threads must be between 1 and " + std::to_string(kMaxThreads) + ", got " + std::to_string(threads);
  if (threads > 1 && !odeRandomPerThread())
    return "threads > 1 needs ODE's random numbers per thread: link op_core before libode";
  const std::string& mode = request.parameters.parallel_mode;
  const auto& modes = parallelModes();
  if (std::find(modes.begin(), modes.end(), mode) == modes.end())
  {
    std::string known;
    for (size_t i = 0; i < modes.size(); ++i)
      known += (i == 0 ? "" : i + 1 == modes.size() ? " or " : ", ") + modes[i];
    return "parallel_mode must be " + known + ", got '" + mode + "'";
  }
  const PlannerParameters& p = request.parameters;
  if (!(p.goal_bias >= 0.0 && p.goal_bias <= 1.0))
    return "goal_bias must be a probability in [0, 1], got " + std::to_string(p.goal_bias);
  if (!(p.propagation_step > 0.0) || !(p.projection_cell > 0.0))
    return "propagation_step and projection_cell must be positive";
  if (p.min_control_steps < 1 || p.max_control_steps < p.min_control_steps)
    return "1 <= min_control_steps <= max_control_steps expected, got " + std::to_string(p.min_control_steps) +
           " and " + std::to_string(p.max_control_steps);
  return std::nullopt;
}
}  // namespace

PlanResult MotionPlanner::plan(const PlanRequest& request)
{
  PlanResult result;
  if (const auto problem = requestProblem(request))
  {
    result.message = *problem;
    return result;
  }
  try
  {
    seedOmpl(request.seed);
    const AbstractKnowledge knowledge = formulateOntology(reasoner_, scene_);  // lines 1-2
    const unsigned int threads = request.parameters.threads;
    SharedSituations situations;  // what the request's worlds have been told, each situation asked once
    PlanningOptions options = optionsOf(request);
    if (threads > 1)
      options.shared_situations = &situations;
    std::vector<std::unique_ptr<PlanningSetup>> setups;
    setups.push_back(std::make_unique<PlanningSetup>(scene_, reasoner_, options, knowledge));
    describeStart(*setups.front(), result);
    result.attempted = true;
    result.seed = request.seed;
    if (request.use_knowledge && provenInfeasible(result))  // the baseline plans on: it is the comparison
      return result;
    // one tree whose expansions `threads` worlds propagate at once (parallel_mode), or `threads` racing
    // instances: instance i plans with seed + i, each problem set up after its seed
    const bool batched = growsOneTree(request.planner, request.parameters.parallel_mode, request.use_knowledge);
    const unsigned int instances = batched ? 1 : threads;
    // with more than one thread a batch planner's threads propagate in worlds of their own: its own world's
    // instantiator then caches kappa as the tree meets situations, not as the threads happen to propagate
    std::vector<ompl::control::SpaceInformationPtr> propagators;
    std::vector<std::unique_ptr<PlanningSetup>> workers;
    PlanningOptions propagation_options = options;
    propagation_options.propagation_only = true;
    for (unsigned int w = 0; batched && threads > 1 && w < threads; ++w)
    {
      workers.push_back(std::make_unique<PlanningSetup>(scene_, reasoner_, propagation_options, knowledge));
      propagators.push_back(workers.back()->spaceInformation());
    }
    std::vector<PlanRequest> requests(instances, request);
    for (unsigned int i = 0; i < instances; ++i)
    {
      requests[i].seed = request.seed + i;
      if (i > 0)
      {
        requests[i].progress = nullptr;  // feedback follows the first instance
        seedOmpl(requests[i].seed);
        setups.push_back(std::make_unique<PlanningSetup>(scene_, reasoner_, options, knowledge));
      }
      setUpInstance(*setups[i], requests[i], propagators);
    }
    std::vector<PlanResult> results(instances, result);
    std::atomic<int> winner{-1};
    const auto decided = [&winner] { return winner.load() >= 0; };
    const auto race = [&](unsigned int i) {
      runInstance(*setups[i], requests[i], decided, results[i]);
      results[i].seed = requests[i].seed;
      int none = -1;
      if (results[i].success)
        winner.compare_exchange_strong(none, static_cast<int>(i));
    };
    std::vector<std::thread> others;
    for (unsigned int i = 1; i < instances; ++i)
      others.emplace_back(race, i);
    race(0);
    for (auto& thread : others)
      thread.join();
    for (auto& worker : workers)  // the traffic of the worlds that propagated the one tree
      if (worker->instantiator())
        results.front().knowledge += worker->instantiator()->statistics();
    // the winner, else the first instance that found an exact solution (rejected), else the first
    size_t answer = 0;
    if (winner >= 0)
      answer = static_cast<size_t>(winner.load());
    else
      for (size_t i = results.size(); i-- > 0;)
        if (results[i].exact)
          answer = i;
    return results[answer];
  }
  catch (const std::exception& e)
  {
    result.success = false;
    result.message = e.what();
  }
  return result;
}

void MotionPlanner::runInstance(PlanningSetup& setup, const PlanRequest& request, const std::function<bool()>& stop,
                                PlanResult& result)
{
  try
  {
    const ompl::base::PlannerStatus status = growTree(setup, request, stop, result);  // lines 3-10
    if (request.cancellation && request.cancellation->cancelled())
    {
      result.message = "stopped after " + std::to_string(result.planning_time) + " s: " + request.cancellation->reason();
      return;
    }
    readTree(setup, result);
    if (!result.exact)
    {
      result.message = stop() ? "stopped: another planner instance found a solution first"
                       : status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION
                           ? "no exact solution within " + std::to_string(request.time_limit) + " s (approximate only)"
                           : "no solution within " + std::to_string(request.time_limit) + " s";
      return;
    }
    const std::string problem = resimulate(request, setup.knowledge(), setup.simpleSetup().getSolutionPath(), result);
    result.success = problem.empty();
    if (result.success)
      result.steps = explainSteps(scene_, setup.knowledge(), result, request.use_knowledge);
    result.message = result.success ? "solved" : "solution rejected on re-simulation: " + problem;
  }
  catch (const std::exception& e)
  {
    result.success = false;
    result.message = e.what();
  }
}

PlanningOptions MotionPlanner::optionsOf(const PlanRequest& request)
{
  PlanningOptions options;
  options.use_knowledge = request.use_knowledge;
  options.parameters = request.parameters;
  if (request.parameters.threads > 1)
    options.reasoner_lock = &reasoner_lock_;  // racing instances ask the one reasoner in turn
  return options;
}

bool MotionPlanner::provenInfeasible(PlanResult& result)
{
  const auto start = std::chrono::steady_clock::now();
  const auto proofs = reasoner_.goalInfeasibility();  // the reasoner holds the start's world (FormulateOntology)
  result.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (proofs.empty())
    return false;
  result.infeasible = true;
  result.message = "infeasible: ";
  for (size_t i = 0; i < proofs.size(); ++i)
    result.message += (i ? "; " : "") + proofs[i].explanation;
  return true;
}

PlanResult MotionPlanner::describe(const PlanRequest& request)
{
  PlanResult result;
  if (const auto problem = requestProblem(request))
  {
    result.message = *problem;
    return result;
  }
  try
  {
    PlanningSetup setup(scene_, reasoner_, optionsOf(request));
    describeStart(setup, result);
    const PushGuidance guidance(scene_, setup.knowledge());
    const auto start = setup.initialState();
    const auto kappa = setup.propagator().knowledgeOf(start.get());
    std::vector<Pose2D> poses;
    setup.physics().poses(stateValues(start.get()), poses);
    result.manipulation_steps = {guidance.manipulationStep(poses, kappa.get())};
    std::vector<bool> validity;
    for (const auto& region : result.start_regions)
      validity.push_back(region.valid);
    result.region_validity = {validity};
    result.message = "described";
  }
  catch (const std::exception& e)
  {
    result.message = e.what();
  }
  return result;
}

void MotionPlanner::describeStart(const PlanningSetup& setup, PlanResult& result)
{
  const AbstractKnowledge& knowledge = setup.knowledge();
  result.robot = knowledge.robot;
  result.goal_radius = knowledge.task.goal_radius;
  // the reasoner holds the start's world: FormulateOntology (and kappa of the start, with knowledge) sent it
  const auto validity = reasoner_.validRegions();
  const auto atStart = [&](const RegionModel& region) {
    const BodyModel& owner = scene_.bodies[region.body];
    StartRegion start{owner.name, region.element, region.body, region.local,
                      toWorld({owner.x, owner.y, owner.yaw}, region.local), false};
    for (const auto& v : validity)
      start.valid |= v.object == start.object && v.element == start.element && v.valid;
    return start;
  };
  for (const auto& region : knowledge.regions)
    result.start_regions.push_back(atStart(region));
  for (const auto& region : knowledge.grasp_regions)
    result.start_grasp_regions.push_back(atStart(region));
  if (const auto kappa = setup.propagator().knowledgeOf(setup.initialState().get()))
    result.start_place_regions = kappa->place_regions;
}

void setUpPlanningProblem(PlanningSetup& setup, const PlanRequest& request, const PlannerFactory& make_planner)
{
  auto& ss = setup.simpleSetup();
  const auto& si = setup.spaceInformation();
  ss.setStartState(setup.initialState());
  const auto goal = std::make_shared<KnowledgeGoal>(si, setup, request.seed, request.progress.get());
  ss.setGoal(goal);
  if (setup.instantiator())
  {
    const KnowledgeGoal* guidance = goal.get();  // owned by the problem definition, which outlives the planner
    const double speed = setup.knowledge().task.max_speed;
    const PlannerParameters& p = request.parameters;
    si->getControlSpace()->setControlSamplerAllocator([guidance, speed, p](const ompl::control::ControlSpace* cs) {
      return std::make_shared<KnowledgeControlSampler>(cs, *guidance, speed, p.heading_bias, p.heading_spread);
    });
  }
  ss.setPlanner(make_planner(si));
  // Algorithm 1 returns the first path to the goal: an infinite cost threshold stops SST there too
  auto objective = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ompl::base::Cost(std::numeric_limits<double>::infinity()));
  ss.setOptimizationObjective(objective);
  ss.setup();
}

void MotionPlanner::setUpInstance(PlanningSetup& setup, const PlanRequest& request,
                                  const std::vector<ompl::control::SpaceInformationPtr>& propagators)
{
  // kappa's place regions are those of the first world of a situation (KnowledgeInstantiator): with knowledge and a
  // gripper, what a world propagates may depend on what it propagated before
  const bool interchangeable = !setup.instantiator() || !setup.knowledge().canPick();
  setUpPlanningProblem(setup, request, [&](const ompl::control::SpaceInformationPtr& si) {
    // without knowledge the controls are OMPL's uniform samples, whatever the state (setUpPlanningProblem)
    return createPlanner(request.planner, si, request.parameters, propagators, interchangeable, !setup.instantiator());
  });
  allocateSamplers(setup.simpleSetup());
}

void MotionPlanner::allocateSamplers(ompl::control::SimpleSetup& ss)
{
  // The planners allocate their samplers at the start of solve(), drawing the samplers' seeds from OMPL's one
  // global seed sequence. Racing instances would draw them in the order the scheduler sets, after the last
  // instance re-seeded that sequence. A solve() that may not grow the tree allocates them here, right after
  // this instance's seed, so that instance i plans as a run of one instance with its seed does.
  ss.getPlanner()->solve(ompl::base::PlannerTerminationCondition([] { return true; }));
  ss.getProblemDefinition()->clearSolutionPaths();
}

ompl::base::PlannerStatus MotionPlanner::growTree(PlanningSetup& setup, const PlanRequest& request,
                                                  const std::function<bool()>& stop, PlanResult& result)
{
  const auto start = std::chrono::steady_clock::now();
  if (request.progress)
    request.progress->started();
  const ompl::base::PlannerStatus status = setup.simpleSetup().solve(terminationCondition(request, stop));
  if (request.progress)
    request.progress->finished();
  result.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
  if (setup.instantiator())
    result.knowledge = setup.instantiator()->statistics();
  return status;
}

void MotionPlanner::readTree(PlanningSetup& setup, PlanResult& result)
{
  auto& ss = setup.simpleSetup();
  ompl::base::PlannerData data(setup.spaceInformation());
  ss.getPlannerData(data);
  result.tree_states = data.numVertices();
  const size_t robot = result.robot;
  std::vector<Pose2D> from, to;
  for (unsigned int v = 0; v < data.numVertices(); ++v)
  {
    std::vector<unsigned int> edges;
    data.getEdges(v, edges);
    setup.physics().poses(stateValues(data.getVertex(v).getState()), from);
    for (const unsigned int w : edges)
    {
      setup.physics().poses(stateValues(data.getVertex(w).getState()), to);
      result.tree.emplace_back(from[robot], to[robot]);
    }
  }
  const auto pdef = ss.getProblemDefinition();
  if (pdef->hasSolution())
  {
    result.solution_difference = pdef->getSolutionDifference();
    result.solution_length = ss.getSolutionPath().length();
  }
}

std::string MotionPlanner::resimulate(const PlanRequest& request, const AbstractKnowledge& knowledge,
                                      const ompl::control::PathControl& path, PlanResult& result)
{
  PlanningSetup fresh(scene_, reasoner_, optionsOf(request), knowledge);
  const auto& si = fresh.spaceInformation();
  KnowledgeGoal goal(si, fresh, request.seed);
  ompl::base::ScopedState<> state = fresh.initialState();
  ompl::base::ScopedState<> next(si->getStateSpace());
  const double step = si->getPropagationStepSize();
  std::vector<Pose2D> poses;
  fresh.physics().poses(stateValues(state.get()), poses);
  result.times = {0.0};
  result.trajectory = {poses};
  result.region_validity.clear();
  result.manipulation_steps.clear();
  result.held.clear();
  const auto describeSample = [&] {  // as knowledge sees the sample (the baseline: the start's validity)
    const auto kappa = fresh.propagator().knowledgeOf(state.get());
    std::vector<bool> valid;
    for (size_t r = 0; r < result.start_regions.size(); ++r)
      valid.push_back(kappa ? regionValid(*kappa, r) : result.start_regions[r].valid);
    result.region_validity.push_back(valid);
    result.manipulation_steps.push_back(goal.manipulationStep(state.get()));
    const auto held = fresh.physics().heldIn(stateValues(state.get()));
    result.held.push_back(held ? static_cast<int>(*held) : -1);
  };
  describeSample();
  double t = 0.0;
  for (size_t i = 0; i < path.getControlCount(); ++i)
  {
    const auto steps = static_cast<int>(std::lround(path.getControlDuration(i) / step));
    for (int s = 0; s < steps; ++s)
    {
      fresh.propagator().propagate(state.get(), path.getControl(i), step, next.get());
      if (!si->isValid(next.get()))
        return "forbidden contact or out of bounds at t = " + std::to_string(t + step) + " s";
      state = next;
      t += step;
      fresh.physics().poses(stateValues(state.get()), poses);
      result.times.push_back(t);
      result.trajectory.push_back(poses);
      describeSample();
    }
  }
  if (!goal.isSatisfied(state.get()))
    return "the re-simulated path ends outside the goal or with the goal region occupied";
  return "";
}

}  // namespace ontological_planner::core
