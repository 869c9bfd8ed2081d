// Shared by the core gtests: the paper's scene and the in-process reasoner (one Prolog per process).
#ifndef ONTOLOGICAL_PLANNER_TEST_CORE_FIXTURE_H
#define ONTOLOGICAL_PLANNER_TEST_CORE_FIXTURE_H

#include "ontological_planner/planning_setup.h"
#include "ontological_planner/prolog_reasoner.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <memory>
#include <string>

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

/** Propagates from a state holding the robot at (x, y), commanding (vx, vy) for duration seconds. */
struct PushExperiment
{
  explicit PushExperiment(bool use_knowledge)
  {
    PlanningOptions options;
    options.use_knowledge = use_knowledge;
    setup = std::make_unique<PlanningSetup>(paperRoom(), reasoner(), options);
  }

  ompl::base::ScopedState<> run(double x, double y, double vx, double vy, double duration)
  {
    auto start = setup->initialState();
    const auto robot = static_cast<unsigned int>(setup->stateSpace().positionIndex(setup->knowledge().robot));
    start[robot] = x;
    start[robot + 1] = y;
    ompl::control::Control* control = setup->spaceInformation()->allocControl();
    double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
    u[0] = vx;
    u[1] = vy;
    ompl::base::ScopedState<> result(setup->spaceInformation()->getStateSpace());
    setup->propagator().propagate(start.get(), control, duration, result.get());
    setup->spaceInformation()->freeControl(control);
    return result;
  }

  double bodyCoordinate(const ompl::base::ScopedState<>& state, const std::string& body, int axis) const
  {
    const auto i = static_cast<unsigned int>(setup->stateSpace().positionIndex(bodyIndex(paperRoom(), body)));
    return state[i + static_cast<unsigned int>(axis)];
  }

  bool valid(const ompl::base::ScopedState<>& state) const
  {
    return setup->spaceInformation()->isValid(state.get());
  }

  std::unique_ptr<PlanningSetup> setup;
};
}  // namespace test_support

#endif
