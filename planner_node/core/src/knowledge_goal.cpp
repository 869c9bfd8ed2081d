#include "ontological_planner/knowledge_goal.h"

#include <cmath>

namespace ontological_planner::core
{
KnowledgeGoal::KnowledgeGoal(const ompl::base::SpaceInformationPtr& si, PlanningSetup& setup, unsigned int seed,
                             PlanProgress* progress)
  : ompl::base::GoalSampleableRegion(si)
  , setup_(setup)
  , guidance_(setup.scene(), setup.knowledge())
  , carry_(setup.scene(), setup.knowledge(), guidance_)
  , robot_x_(static_cast<unsigned int>(setup.stateSpace().positionIndex(setup.knowledge().robot)))
  , best_(si->allocState())
  , best_distance_(std::numeric_limits<double>::infinity())
  , progress_(progress)
{
  setThreshold(0.0);
  rng_.setLocalSeed(seed);
  si->copyState(best_, setup.initialState().get());
}

KnowledgeGoal::~KnowledgeGoal()
{
  si_->freeState(best_);
}

const std::vector<Pose2D>& KnowledgeGoal::posesOf(const ompl::base::State* state) const
{
  setup_.physics().poses(stateValues(state), poses_);
  return poses_;
}

std::optional<CarryGuidance::Carry> KnowledgeGoal::carryIn(const ompl::base::State* state,
                                                          const std::vector<Pose2D>& poses,
                                                          const InstantiatedKnowledge* kappa) const
{
  if (!kappa || !setup_.physics().hasGripper())
    return std::nullopt;
  return carry_.carry(poses, setup_.physics().heldIn(stateValues(state)), *kappa);
}

std::string KnowledgeGoal::manipulationStep(const ompl::base::State* state) const
{
  const auto kappa = setup_.propagator().knowledgeOf(state);
  const auto& poses = posesOf(state);
  const auto carry = carryIn(state, poses, kappa.get());
  return carry ? carry_.manipulationStep(*carry) : guidance_.manipulationStep(poses, kappa.get());
}

GripperCommand KnowledgeGoal::gripperCommand(const ompl::base::State* state) const
{
  const auto kappa = setup_.propagator().knowledgeOf(state);
  const auto& poses = posesOf(state);
  const auto carry = carryIn(state, poses, kappa.get());
  return carry ? carry_.gripperCommand(poses, *carry) : GripperCommand::Keep;
}

std::optional<size_t> KnowledgeGoal::pushRegion(const ompl::base::State* state) const
{
  const auto kappa = setup_.propagator().knowledgeOf(state);
  if (!kappa)
    return std::nullopt;
  const auto choice = guidance_.choosePush(posesOf(state), *kappa);
  return choice ? std::optional<size_t>(choice->region) : std::nullopt;
}

std::optional<std::array<double, 2>> KnowledgeGoal::heading(const ompl::base::State* state) const
{
  const auto kappa = setup_.propagator().knowledgeOf(state);
  if (!kappa)
    return std::nullopt;
  const auto& poses = posesOf(state);
  if (const auto carry = carryIn(state, poses, kappa.get()))
    return carry_.heading(poses, *carry);
  return guidance_.heading(poses, *kappa);
}

double KnowledgeGoal::distanceGoal(const ompl::base::State* state) const
{
  return distanceAt(state, posesOf(state));
}

double KnowledgeGoal::distanceAt(const ompl::base::State* state, const std::vector<Pose2D>& poses) const
{
  const auto kappa = setup_.propagator().knowledgeOf(state);
  const auto& goal_object = setup_.knowledge().goal_object;
  if (kappa && goal_object && carry_.objectInTarget(poses, setup_.physics().heldIn(stateValues(state))))
    return 0.0;
  if (const auto carry = carryIn(state, poses, kappa.get()))
    return carry->cost;
  if (goal_object)  // the baseline, or nothing to carry: how far the object is from its target
    return std::max(0.0, std::hypot(poses[*goal_object].x - setup_.scene().goal_x,
                                    poses[*goal_object].y - setup_.scene().goal_y) -
                             setup_.knowledge().task.goal_radius);
  return kappa ? guidance_.goalDistance(poses, *kappa) : guidance_.robotDistanceToGoal(poses);
}

bool KnowledgeGoal::reached(const ompl::base::State* state, const std::vector<Pose2D>& poses) const
{
  const auto& goal_object = setup_.knowledge().goal_object;
  if (!goal_object)
    return guidance_.robotDistanceToGoal(poses) <= 0.0 && guidance_.goalRegionFree(poses);
  if (!carry_.objectInTarget(poses, setup_.physics().heldIn(stateValues(state))))
    return false;
  const double* v = stateValues(state) + setup_.physics().stateOffset(*goal_object);
  return std::hypot(v[7], v[8]) <= kRestingSpeed;
}

void KnowledgeGoal::rememberIfBest(const ompl::base::State* state, double distance) const
{
  if (distance < best_distance_ && si_->isValid(state))
  {
    best_distance_ = distance;
    si_->copyState(best_, state);
  }
}

bool KnowledgeGoal::isSatisfied(const ompl::base::State* state, double* distance) const
{
  const auto& poses = posesOf(state);  // read once: neither kappa nor the validity check touches poses_
  const double d = distanceAt(state, poses);
  if (distance)
    *distance = d;
  rememberIfBest(state, d);
  if (progress_)
  {
    progress_->stateAdded();
    if (progress_->improves(d))
    {
      const std::string step = manipulationStep(state);
      progress_->improved(d, step);
    }
  }
  return reached(state, poses);
}

void KnowledgeGoal::sampleGoal(ompl::base::State* state) const
{
  DrawnNumbers numbers;
  sampleGoal(state, numbers);
}

void KnowledgeGoal::sampleGoal(ompl::base::State* state, DrawnNumbers& numbers) const
{
  const auto uniform = [&](double lower, double upper) { return numbers.uniformReal(rng_, lower, upper); };
  std::optional<size_t> target;
  if (setup_.instantiator())
  {
    si_->copyState(state, best_);
    target = pushRegion(best_);
  }
  else
    si_->copyState(state, setup_.initialState().get());
  const auto& poses = posesOf(state);
  double* v = stateValues(state);
  const auto kappa = setup_.instantiator() ? setup_.propagator().knowledgeOf(state) : nullptr;
  if (const auto carry = carryIn(state, poses, kappa.get()))
  {
    if (!carry->held)  // the robot in the grasp region
    {
      const RegionModel& region = setup_.knowledge().grasp_regions[*carry->grasp_region];
      const PlanarBox box = toWorld(poses[region.body], region.local);
      const auto [x, y] = pointOf(box, uniform(-box.hx, box.hx), uniform(-box.hy, box.hy));
      v[robot_x_] = x;
      v[robot_x_ + 1] = y;
      return;
    }
    // robot and held body moved together until the body stands in the place region
    const auto [x, y] = pointOf(carry->place, uniform(-carry->place.hx, carry->place.hx),
                                uniform(-carry->place.hy, carry->place.hy));
    const auto body_x = static_cast<unsigned int>(setup_.physics().stateOffset(carry->body));
    const double dx = x - v[body_x], dy = y - v[body_x + 1];
    for (const unsigned int i : {robot_x_, body_x})
    {
      v[i] += dx;
      v[i + 1] += dy;
    }
    return;
  }
  const Scene& scene = setup_.scene();
  if (const auto& object = setup_.knowledge().goal_object)  // the goal's object in its target
  {
    const double angle = uniform(0, 2 * M_PI);
    const double radius = setup_.knowledge().task.goal_radius * std::sqrt(numbers.uniform01(rng_));
    const auto body_x = static_cast<unsigned int>(setup_.physics().stateOffset(*object));
    v[body_x] = scene.goal_x + radius * std::cos(angle);
    v[body_x + 1] = scene.goal_y + radius * std::sin(angle);
    return;
  }
  if (target)
  {
    const RegionModel& region = setup_.knowledge().regions[*target];
    const PlanarBox box = toWorld(poses[region.body], region.local);
    const double lx = uniform(-box.hx, box.hx), ly = uniform(-box.hy, box.hy);
    const auto [x, y] = pointOf(box, lx, ly);
    v[robot_x_] = x;
    v[robot_x_ + 1] = y;
    return;
  }
  const double angle = uniform(0, 2 * M_PI);
  const double radius = setup_.knowledge().task.goal_radius * std::sqrt(numbers.uniform01(rng_));
  v[robot_x_] = scene.goal_x + radius * std::cos(angle);
  v[robot_x_ + 1] = scene.goal_y + radius * std::sin(angle);
}

}  // namespace ontological_planner::core
