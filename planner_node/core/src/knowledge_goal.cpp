#include "ontological_planner/knowledge_goal.h"

#include <cmath>

namespace ontological_planner::core
{
KnowledgeGoal::KnowledgeGoal(const ompl::base::SpaceInformationPtr& si, PlanningSetup& setup, unsigned int seed,
                             PlanProgress* progress)
  : ompl::base::GoalSampleableRegion(si)
  , setup_(setup)
  , guidance_(setup.scene(), setup.knowledge())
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
  return guidance_.heading(posesOf(state), *kappa);
}

double KnowledgeGoal::distanceGoal(const ompl::base::State* state) const
{
  return distanceAt(state, posesOf(state));
}

double KnowledgeGoal::distanceAt(const ompl::base::State* state, const std::vector<Pose2D>& poses) const
{
  const auto kappa = setup_.propagator().knowledgeOf(state);
  return kappa ? guidance_.goalDistance(poses, *kappa) : guidance_.robotDistanceToGoal(poses);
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
      progress_->improved(d, guidance_.manipulationStep(poses, setup_.propagator().knowledgeOf(state).get()));
  }
  return guidance_.robotDistanceToGoal(poses) <= 0.0 && guidance_.goalRegionFree(poses);
}

void KnowledgeGoal::sampleGoal(ompl::base::State* state) const
{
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
  if (target)
  {
    const RegionModel& region = setup_.knowledge().regions[*target];
    const PlanarBox box = toWorld(poses[region.body], region.local);
    const double lx = rng_.uniformReal(-box.hx, box.hx), ly = rng_.uniformReal(-box.hy, box.hy);
    const auto [x, y] = pointOf(box, lx, ly);
    v[robot_x_] = x;
    v[robot_x_ + 1] = y;
    return;
  }
  const double angle = rng_.uniformReal(0, 2 * M_PI);
  const double radius = setup_.knowledge().task.goal_radius * std::sqrt(rng_.uniform01());
  const Scene& scene = setup_.scene();
  v[robot_x_] = scene.goal_x + radius * std::cos(angle);
  v[robot_x_ + 1] = scene.goal_y + radius * std::sin(angle);
}

}  // namespace ontological_planner::core
