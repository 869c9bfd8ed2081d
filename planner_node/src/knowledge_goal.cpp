#include "ontological_planner/knowledge_goal.h"

#include <cmath>

namespace ontological_planner::core
{
KnowledgeGoal::KnowledgeGoal(const ompl::base::SpaceInformationPtr& si, PlanningSetup& setup, unsigned int seed)
  : ompl::base::GoalSampleableRegion(si)
  , setup_(setup)
  , scene_(setup.scene())
  , knowledge_(setup.knowledge())
  , robot_x_(static_cast<unsigned int>(setup.stateSpace().positionIndex(setup.knowledge().robot)))
  , best_(si->allocState())
  , best_distance_(std::numeric_limits<double>::infinity())
{
  setThreshold(0.0);
  for (const auto& body : scene_.bodies)
    local_boxes_.push_back(body.footprint());
  const PlanarBox& robot_box = local_boxes_[knowledge_.robot];
  robot_clearance_ = std::hypot(robot_box.hx, robot_box.hy);
  obstruction_penalty_ = 2.0 * std::hypot(scene_.x_max - scene_.x_min, scene_.y_max - scene_.y_min);
  rng_.setLocalSeed(seed);
  si->copyState(best_, setup.initialState().get());
}

KnowledgeGoal::~KnowledgeGoal()
{
  si_->freeState(best_);
}

bool KnowledgeGoal::goalRegionFree(const std::vector<Pose2D>& poses) const
{
  for (size_t b = 0; b < poses.size(); ++b)
    if (b != knowledge_.robot &&
        boxCircleOverlap(toWorld(poses[b], local_boxes_[b]), scene_.goal_x, scene_.goal_y, knowledge_.task.goal_radius))
      return false;
  return true;
}

double KnowledgeGoal::goalPenetration(const std::vector<Pose2D>& poses, size_t body) const
{
  return circlePenetration(toWorld(poses[body], local_boxes_[body]), scene_.goal_x, scene_.goal_y,
                           knowledge_.task.goal_radius);
}

double KnowledgeGoal::remainingPush(const std::vector<Pose2D>& poses, size_t region) const
{
  const RegionModel& model = knowledge_.regions[region];
  const Pose2D& body = poses[model.body];
  const PlanarBox& extent = local_boxes_[model.body];
  // goal centre in the body frame; push direction n (body frame) is the inverse of the face normal
  const double c = std::cos(body.yaw), s = std::sin(body.yaw);
  const double dx = scene_.goal_x - body.x, dy = scene_.goal_y - body.y;
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  const double nx = -std::cos(model.local.yaw), ny = -std::sin(model.local.yaw);
  const double along = lx * nx + ly * ny, across = -lx * ny + ly * nx;
  const double half_along = std::abs(nx) * extent.hx + std::abs(ny) * extent.hy;
  const double half_across = std::abs(ny) * extent.hx + std::abs(nx) * extent.hy;
  const double r = knowledge_.task.goal_radius;
  const double side = std::abs(across) - half_across;
  if (side >= r)
    return 0.0;
  const double reach = side <= 0.0 ? r : std::sqrt(r * r - side * side);
  return std::max(0.0, along + half_along + reach);
}

double KnowledgeGoal::robotDistanceToGoal(const std::vector<Pose2D>& poses) const
{
  const Pose2D& r = poses[knowledge_.robot];
  return std::max(0.0, std::hypot(r.x - scene_.goal_x, r.y - scene_.goal_y) - knowledge_.task.goal_radius);
}

bool KnowledgeGoal::pushObstructed(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa,
                                   size_t region) const
{
  const RegionModel& model = knowledge_.regions[region];
  const double travel = remainingPush(poses, region) + kPushClearance;
  // the body's footprint swept along the push direction (the inverse of the face normal), in its frame
  const double nx = -std::cos(model.local.yaw), ny = -std::sin(model.local.yaw);
  PlanarBox swept = local_boxes_[model.body];
  swept.cx += nx * travel / 2.0;
  swept.cy += ny * travel / 2.0;
  swept.hx += std::abs(nx) * travel / 2.0;
  swept.hy += std::abs(ny) * travel / 2.0;
  const PlanarBox world = toWorld(poses[model.body], swept);
  for (size_t b = 0; b < poses.size(); ++b)
    if (b != model.body && b != knowledge_.robot && effectiveClass(knowledge_, kappa, b) == BodyClass::Fixed &&
        boxesOverlap(world, toWorld(poses[b], local_boxes_[b])))
      return true;
  return false;
}

double KnowledgeGoal::pushCost(const std::vector<Pose2D>& poses, size_t region) const
{
  const Pose2D& robot = poses[knowledge_.robot];
  const RegionModel& model = knowledge_.regions[region];
  const PlanarBox box = toWorld(poses[model.body], model.local);
  const double to_region = pointInBox(robot.x, robot.y, box) ? 0.0 : std::hypot(robot.x - box.cx, robot.y - box.cy);
  return to_region + remainingPush(poses, region);
}

std::optional<KnowledgeGoal::PushChoice> KnowledgeGoal::choosePush(const InstantiatedKnowledge& kappa) const
{
  std::optional<PushChoice> best;
  for (const size_t r : biasRegions(knowledge_, kappa))
  {
    const double cost = pushCost(poses_, r) + (pushObstructed(poses_, kappa, r) ? obstruction_penalty_ : 0.0);
    if (!best || cost < best->cost)
      best = PushChoice{r, cost};
  }
  return best;
}

std::optional<size_t> KnowledgeGoal::pushRegion(const ompl::base::State* state) const
{
  const auto kappa = setup_.propagator().knowledgeOf(state);
  if (!kappa)
    return std::nullopt;
  setup_.physics().poses(stateValues(state), poses_);
  const auto choice = choosePush(*kappa);
  return choice ? std::optional<size_t>(choice->region) : std::nullopt;
}

std::array<double, 2> KnowledgeGoal::detourAround(const Pose2D& body, const PlanarBox& footprint, const Pose2D& robot,
                                                  double target_x, double target_y) const
{
  const PlanarBox obstacle = toWorld(body, footprint);
  if (!segmentCrossesBox(robot.x, robot.y, target_x, target_y, obstacle))
    return {target_x, target_y};
  PlanarBox inflated = obstacle;
  inflated.hx += robot_clearance_;
  inflated.hy += robot_clearance_;
  const double c = std::cos(inflated.yaw), s = std::sin(inflated.yaw);
  std::array<double, 2> best{target_x, target_y};
  double best_length = std::numeric_limits<double>::infinity();
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0})
    {
      const double x = inflated.cx + c * sx * inflated.hx - s * sy * inflated.hy;
      const double y = inflated.cy + s * sx * inflated.hx + c * sy * inflated.hy;
      const double length = std::hypot(x - robot.x, y - robot.y) + std::hypot(target_x - x, target_y - y);
      if (length < best_length && !segmentCrossesBox(robot.x, robot.y, x, y, obstacle))
      {
        best_length = length;
        best = {x, y};
      }
    }
  return best;
}

std::optional<std::array<double, 2>> KnowledgeGoal::heading(const ompl::base::State* state) const
{
  const auto kappa = setup_.propagator().knowledgeOf(state);
  if (!kappa)
    return std::nullopt;
  setup_.physics().poses(stateValues(state), poses_);
  const Pose2D& robot = poses_[knowledge_.robot];
  double dx = scene_.goal_x - robot.x, dy = scene_.goal_y - robot.y;
  if (const auto choice = choosePush(*kappa))  // none unless a constrained body occupies the goal
  {
    const RegionModel& model = knowledge_.regions[choice->region];
    const PlanarBox box = toWorld(poses_[model.body], model.local);
    if (pointInBox(robot.x, robot.y, box))
    {
      const double push = poses_[model.body].yaw + model.local.yaw + M_PI;
      return std::array<double, 2>{std::cos(push), std::sin(push)};
    }
    const auto [tx, ty] = detourAround(poses_[model.body], local_boxes_[model.body], robot, box.cx, box.cy);
    dx = tx - robot.x;
    dy = ty - robot.y;
  }
  const double length = std::hypot(dx, dy);
  if (length < 1e-9)
    return std::array<double, 2>{1.0, 0.0};
  return std::array<double, 2>{dx / length, dy / length};
}

double KnowledgeGoal::distanceGoal(const ompl::base::State* state) const
{
  const auto kappa = setup_.propagator().knowledgeOf(state);
  setup_.physics().poses(stateValues(state), poses_);
  const auto occupant = kappa ? constrainedGoalOccupant(knowledge_, *kappa) : std::nullopt;
  if (!occupant)
    return robotDistanceToGoal(poses_);
  const auto choice = choosePush(*kappa);
  if (!choice)
    return std::max(0.0, goalPenetration(poses_, *occupant)) + robotDistanceToGoal(poses_);
  return choice->cost;
}

bool KnowledgeGoal::isSatisfied(const ompl::base::State* state, double* distance) const
{
  const double d = distanceGoal(state);
  if (distance)
    *distance = d;
  {
    std::lock_guard<std::mutex> lock(best_mutex_);
    if (d < best_distance_ && si_->isValid(state))
    {
      best_distance_ = d;
      si_->copyState(best_, state);
    }
  }
  setup_.physics().poses(stateValues(state), poses_);
  return robotDistanceToGoal(poses_) <= 0.0 && goalRegionFree(poses_);
}

void KnowledgeGoal::sampleGoal(ompl::base::State* state) const
{
  std::optional<size_t> target;
  {
    std::lock_guard<std::mutex> lock(best_mutex_);
    if (setup_.instantiator())
    {
      si_->copyState(state, best_);
      target = pushRegion(best_);
    }
    else
      si_->copyState(state, setup_.initialState().get());
  }
  setup_.physics().poses(stateValues(state), poses_);
  double* v = stateValues(state);
  if (target)
  {
    const RegionModel& region = knowledge_.regions[*target];
    const PlanarBox box = toWorld(poses_[region.body], region.local);
    const double lx = rng_.uniformReal(-box.hx, box.hx), ly = rng_.uniformReal(-box.hy, box.hy);
    v[robot_x_] = box.cx + std::cos(box.yaw) * lx - std::sin(box.yaw) * ly;
    v[robot_x_ + 1] = box.cy + std::sin(box.yaw) * lx + std::cos(box.yaw) * ly;
    return;
  }
  const double angle = rng_.uniformReal(0, 2 * M_PI);
  const double radius = knowledge_.task.goal_radius * std::sqrt(rng_.uniform01());
  v[robot_x_] = scene_.goal_x + radius * std::cos(angle);
  v[robot_x_ + 1] = scene_.goal_y + radius * std::sin(angle);
}

}  // namespace ontological_planner::core
