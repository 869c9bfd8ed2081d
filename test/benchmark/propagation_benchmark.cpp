// Benchmark (prints numbers, asserts nothing): cost per ODE step of the knowledge-aware propagation versus
// plain ODE collide + step + clear on the same world, the share of it spent computing kappa, its cost with
// 15, 63 and 255 bodies at rest (scale_N), and kappa's share of the planning time of real runs (every
// planner, with knowledge, on paper_room and clutter_8).
//   rosrun ontological_planner propagation_benchmark [propagations]
#include "ontological_planner/motion_planner.h"
#include "ontological_planner/prolog_reasoner.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ros/package.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace ontological_planner::core;
using Clock = std::chrono::steady_clock;

namespace
{
class AllowEverything : public ContactPolicy
{
public:
  bool allowed(size_t, const PhysicsWorld&) const override { return true; }
  bool heldMayTouch(size_t) const override { return true; }
};

constexpr int kRounds = 5;
constexpr unsigned int kPlanningSeeds = 5;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

double median(std::vector<double> values)
{
  std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2), values.end());
  return values[values.size() / 2];
}

struct Walk
{
  std::vector<ompl::base::ScopedState<>> states;
  std::vector<std::array<double, 2>> controls;
};

// states and controls: a random walk from the start that heads for the car's rear region (0.45, 0.6) half of
// the time (so that pushes happen), restarting at the start after an invalid state
Walk randomWalk(PlanningSetup& setup, int propagations)
{
  const auto& si = setup.spaceInformation();
  const double duration = si->getPropagationStepSize();
  ompl::RNG rng(7);
  std::vector<Pose2D> poses;
  const size_t robot = setup.knowledge().robot;
  Walk walk;
  ompl::base::ScopedState<> state = setup.initialState(), next(si->getStateSpace());
  ompl::control::Control* control = si->allocControl();
  double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
  const double v = setup.knowledge().task.max_speed;
  for (int i = 0; i < propagations; ++i)
  {
    setup.physics().poses(state->as<ompl::base::RealVectorStateSpace::StateType>()->values, poses);
    const double dx = 0.45 - poses[robot].x, dy = 0.6 - poses[robot].y, n = std::max(1e-9, std::hypot(dx, dy));
    const bool towards_car = rng.uniform01() < 0.5;
    u[0] = towards_car ? v * dx / n : rng.uniformReal(-v, v);
    u[1] = towards_car ? v * dy / n : rng.uniformReal(-v, v);
    walk.states.push_back(state);
    walk.controls.push_back({u[0], u[1]});
    setup.propagator().propagate(state.get(), control, duration, next.get());
    state = si->isValid(next.get()) ? next : setup.initialState();
  }
  si->freeControl(control);
  return walk;
}

// seconds of one pass of the knowledge-aware propagation along walk
double propagationPass(PlanningSetup& setup, const Walk& walk)
{
  const auto& si = setup.spaceInformation();
  const double duration = si->getPropagationStepSize();
  ompl::base::ScopedState<> next(si->getStateSpace());
  ompl::control::Control* control = si->allocControl();
  double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
  const auto t0 = Clock::now();
  for (size_t i = 0; i < walk.states.size(); ++i)
  {
    u[0] = walk.controls[i][0];
    u[1] = walk.controls[i][1];
    setup.propagator().propagate(walk.states[i].get(), control, duration, next.get());
  }
  const double elapsed = seconds(t0);
  si->freeControl(control);
  return elapsed;
}

// seconds per ODE step of the knowledge-aware propagation along walk, the median of kRounds passes
double propagationPerStep(PlanningSetup& setup, const Walk& walk, int steps_per_propagation)
{
  std::vector<double> rounds;
  for (int round = 0; round < kRounds; ++round)
    rounds.push_back(propagationPass(setup, walk));
  return median(rounds) / (static_cast<double>(walk.states.size()) * steps_per_propagation);
}
}  // namespace

int main(int argc, char** argv)
{
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const int propagations = argc > 1 ? std::max(100, std::atoi(argv[1])) : 20000;
  const std::string package = ros::package::getPath("ontological_planner");
  PrologReasoner reasoner(package + "/reasoner", {package + "/owl/manipulation.owl"});
  const Scene scene = loadScene(package + "/scenes/paper_room/scene.yaml");
  PlanningOptions options;
  PlanningSetup setup(scene, reasoner, options);
  const auto& si = setup.spaceInformation();
  const double duration = si->getPropagationStepSize();
  const int steps_per_propagation = static_cast<int>(std::lround(duration / scene.physics.step));

  const Walk walk = randomWalk(setup, propagations);
  const auto& states = walk.states;
  const auto& controls = walk.controls;

  const AllowEverything allow;
  PhysicsWorld& physics = setup.physics();
  const auto rawPass = [&] {
    const auto t0 = Clock::now();
    for (int i = 0; i < propagations; ++i)
    {
      physics.writeState(states[i]->as<ompl::base::RealVectorStateSpace::StateType>()->values);
      for (int s = 0; s < steps_per_propagation; ++s)
        physics.step(controls[i][0], controls[i][1], allow);
    }
    return seconds(t0);
  };
  // the two passes alternate, and each figure is the median of its rounds: a VM's noise moves single passes
  // by up to a quarter
  std::vector<double> raw_rounds, knowledge_rounds;
  for (int round = 0; round < kRounds; ++round)
  {
    raw_rounds.push_back(rawPass());
    knowledge_rounds.push_back(propagationPass(setup, walk));
  }
  const double raw = median(raw_rounds);
  const double with_knowledge = median(knowledge_rounds);

  std::vector<Pose2D> poses;
  const auto t0 = Clock::now();
  for (int i = 0; i < propagations; ++i)
  {
    physics.poses(states[i]->as<ompl::base::RealVectorStateSpace::StateType>()->values, poses);
    setup.instantiator()->instantiate(poses);
  }
  const double kappa = seconds(t0);

  const double total_steps = static_cast<double>(propagations) * steps_per_propagation;
  const auto& stats = setup.instantiator()->statistics();
  std::printf("propagations %d x %d ODE steps (paper_room), median of %d rounds\n", propagations,
              steps_per_propagation, kRounds);
  std::printf("raw ODE collide+step+clear      %.2f us/step\n", 1e6 * raw / total_steps);
  std::printf("knowledge-aware propagation     %.2f us/step  (%.2fx raw)\n", 1e6 * with_knowledge / total_steps,
              with_knowledge / raw);
  std::printf("kappa share of propagation      %.1f %%\n", 100.0 * kappa / with_knowledge);
  std::printf("reasoner queries %zu, cache hits %zu (%.2f %% hit rate)\n", stats.reasoner_queries, stats.cache_hits,
              100.0 * static_cast<double>(stats.cache_hits) / static_cast<double>(stats.instantiations));

  // bodies at rest: the same walk in the scaling family, whose crates rest in a hall the walk never reaches
  double alone = 0.0;
  for (const int bodies : {1, 16, 64, 256})
  {
    const Scene scaled = loadScene(package + "/scenes/scale_" + std::to_string(bodies) + "/scene.yaml");
    PlanningSetup scaled_setup(scaled, reasoner, options);
    const Walk scaled_walk = randomWalk(scaled_setup, propagations);
    const double per_step = propagationPerStep(scaled_setup, scaled_walk, steps_per_propagation);
    if (bodies == 1)
      alone = per_step;
    std::printf("propagation, %3d resting bodies  %.2f us/step  (%.2fx none)\n", bodies - 1, 1e6 * per_step,
                per_step / alone);
  }

  const std::vector<Scene> planned{loadScene(package + "/scenes/paper_room/scene.yaml"),
                                   loadScene(package + "/scenes/clutter_8/scene.yaml")};
  for (const auto& planner : plannerNames())
  {
    double planning = 0.0, instantiating = 0.0;
    for (const Scene& planned_scene : planned)
    {
      MotionPlanner motion_planner(planned_scene, reasoner);
      for (unsigned int seed = 1; seed <= kPlanningSeeds; ++seed)
      {
        PlanRequest request;
        request.planner = planner;
        request.seed = seed;
        const PlanResult result = motion_planner.plan(request);
        planning += result.planning_time;
        instantiating += result.knowledge.seconds;
      }
    }
    std::printf("kappa share of planning time    %-8s %.1f %%  (%u seeds x %zu scenes, %.2f s planning)\n",
                planner.c_str(), 100.0 * instantiating / planning, kPlanningSeeds, planned.size(), planning);
  }
  return 0;
}
