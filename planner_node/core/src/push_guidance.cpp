#include "ontological_planner/push_guidance.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace ontological_planner::core
{
PushGuidance::PushGuidance(const Scene& scene, const AbstractKnowledge& knowledge)
  : scene_(scene), knowledge_(knowledge)
{
  for (const auto& body : scene_.bodies)
    footprints_.push_back(body.footprint());
  const PlanarBox& robot_box = footprints_[knowledge_.robot];
  robot_clearance_ = std::hypot(robot_box.hx, robot_box.hy);
  obstruction_penalty_ = 2.0 * std::hypot(scene_.x_max - scene_.x_min, scene_.y_max - scene_.y_min);
}

bool PushGuidance::goalRegionFree(const std::vector<Pose2D>& poses) const
{
  for (size_t b = 0; b < poses.size(); ++b)
    if (b != knowledge_.robot &&
        boxCircleOverlap(toWorld(poses[b], footprints_[b]), scene_.goal_x, scene_.goal_y, knowledge_.task.goal_radius))
      return false;
  return true;
}

double PushGuidance::goalPenetration(const std::vector<Pose2D>& poses, size_t body) const
{
  return circlePenetration(toWorld(poses[body], footprints_[body]), scene_.goal_x, scene_.goal_y,
                           knowledge_.task.goal_radius);
}

double PushGuidance::robotDistanceToGoal(const std::vector<Pose2D>& poses) const
{
  const Pose2D& r = poses[knowledge_.robot];
  return std::max(0.0, std::hypot(r.x - scene_.goal_x, r.y - scene_.goal_y) - knowledge_.task.goal_radius);
}

double PushGuidance::remainingPush(const std::vector<Pose2D>& poses, size_t region) const
{
  const RegionModel& model = knowledge_.regions[region];
  const PlanarBox& extent = footprints_[model.body];
  // goal centre in the body frame; push direction n (body frame) is the inverse of the face normal
  const auto [lx, ly] = toLocal(poses[model.body], scene_.goal_x, scene_.goal_y);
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

bool PushGuidance::pushObstructed(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa,
                                  size_t region) const
{
  const RegionModel& model = knowledge_.regions[region];
  const double travel = remainingPush(poses, region) + kPushClearance;
  // the body's footprint swept along the push direction (the inverse of the face normal), in its frame
  const double nx = -std::cos(model.local.yaw), ny = -std::sin(model.local.yaw);
  PlanarBox swept = footprints_[model.body];
  swept.cx += nx * travel / 2.0;
  swept.cy += ny * travel / 2.0;
  swept.hx += std::abs(nx) * travel / 2.0;
  swept.hy += std::abs(ny) * travel / 2.0;
  const PlanarBox world = toWorld(poses[model.body], swept);
  for (size_t b = 0; b < poses.size(); ++b)
    if (b != model.body && b != knowledge_.robot && effectiveClass(knowledge_, kappa, b) == BodyClass::Fixed &&
        boxesOverlap(world, toWorld(poses[b], footprints_[b])))
      return true;
  return false;
}

double PushGuidance::robotToRegion(const std::vector<Pose2D>& poses, size_t region) const
{
  return core::robotToRegion(knowledge_, poses, knowledge_.regions[region]);
}

double PushGuidance::pushCost(const std::vector<Pose2D>& poses, size_t region) const
{
  return robotToRegion(poses, region) + remainingPush(poses, region);
}

bool PushGuidance::stepAchieved(const std::vector<Pose2D>& poses, const PlannedPush& step) const
{
  const size_t body = knowledge_.regions[step.region].body;
  if (step.target_is_goal)
    return goalPenetration(poses, body) <= 0.0;
  return !boxesOverlap(toWorld(poses[body], footprints_[body]), step.target);
}

const PlannedPush* PushGuidance::plannedStep(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const
{
  return stepToFollow(poses, kappa, ruleSevenPush(poses, kappa));
}

const PlannedPush* PushGuidance::stepToFollow(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa,
                                              const std::optional<PushChoice>& direct) const
{
  // one occupier that an unobstructed push of rule 7 clears: the plan has nothing to add
  if (kappa.clearing_plan.empty() || (kappa.goal_occupants.size() < 2 && direct && direct->cost < obstruction_penalty_))
    return nullptr;
  for (const auto& step : kappa.clearing_plan)
    if (!stepAchieved(poses, step))
      return &step;
  return nullptr;
}

double PushGuidance::stepCost(const std::vector<Pose2D>& poses, const PlannedPush& step) const
{
  if (step.target_is_goal)
    return pushCost(poses, step.region);
  // how far the body must still go along the push until its footprint has left the target box
  const RegionModel& model = knowledge_.regions[step.region];
  const double push = poses[model.body].yaw + model.local.yaw + M_PI;
  const double ux = std::cos(push), uy = std::sin(push);
  double body_min, body_max, target_min, target_max;
  project(toWorld(poses[model.body], footprints_[model.body]), ux, uy, body_min, body_max);
  project(step.target, ux, uy, target_min, target_max);
  return robotToRegion(poses, step.region) + std::max(0.0, target_max - body_min);
}

std::optional<PushGuidance::PushChoice> PushGuidance::choosePush(const std::vector<Pose2D>& poses,
                                                                 const InstantiatedKnowledge& kappa) const
{
  const auto direct = ruleSevenPush(poses, kappa);
  if (const PlannedPush* step = stepToFollow(poses, kappa, direct))
    return PushChoice{step->region, stepCost(poses, *step) + step->later_cost};
  return direct;
}

std::optional<PushGuidance::PushChoice> PushGuidance::ruleSevenPush(const std::vector<Pose2D>& poses,
                                                                    const InstantiatedKnowledge& kappa) const
{
  std::optional<PushChoice> best;
  for (const size_t r : biasRegions(knowledge_, kappa))
  {
    const double cost = pushCost(poses, r) + (pushObstructed(poses, kappa, r) ? obstruction_penalty_ : 0.0);
    if (!best || cost < best->cost)
      best = PushChoice{r, cost};
  }
  return best;
}

double PushGuidance::goalDistance(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const
{
  const auto choice = ruleSevenPush(poses, kappa);
  if (const PlannedPush* step = stepToFollow(poses, kappa, choice))
    return stepCost(poses, *step) + step->later_cost;
  const auto occupant = constrainedGoalOccupant(knowledge_, kappa);
  if (!occupant)
    return robotDistanceToGoal(poses);
  if (!choice)
    return std::max(0.0, goalPenetration(poses, *occupant)) + robotDistanceToGoal(poses);
  return choice->cost;
}

bool PushGuidance::pushClearsGoal(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const
{
  const auto choice = ruleSevenPush(poses, kappa);
  return choice && !pushObstructed(poses, kappa, choice->region);
}

std::array<double, 2> PushGuidance::detourAround(const Pose2D& body, const PlanarBox& footprint, const Pose2D& robot,
                                                 double target_x, double target_y) const
{
  const PlanarBox obstacle = toWorld(body, footprint);
  if (!segmentCrossesBox(robot.x, robot.y, target_x, target_y, obstacle))
    return {target_x, target_y};
  PlanarBox inflated = obstacle;
  inflated.hx += robot_clearance_;
  inflated.hy += robot_clearance_;
  std::array<double, 2> best{target_x, target_y};
  double best_length = std::numeric_limits<double>::infinity();
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0})
    {
      const auto [x, y] = pointOf(inflated, sx * inflated.hx, sy * inflated.hy);
      const double length = std::hypot(x - robot.x, y - robot.y) + std::hypot(target_x - x, target_y - y);
      if (length < best_length && !segmentCrossesBox(robot.x, robot.y, x, y, obstacle))
      {
        best_length = length;
        best = {x, y};
      }
    }
  return best;
}

std::string PushGuidance::manipulationStep(const std::vector<Pose2D>& poses, const InstantiatedKnowledge* kappa) const
{
  if (const PlannedPush* step = kappa ? plannedStep(poses, *kappa) : nullptr)
  {
    const RegionModel& model = knowledge_.regions[step->region];
    char still[32];
    std::snprintf(still, sizeof still, "%.2f", stepCost(poses, *step) - robotToRegion(poses, step->region));
    return "push '" + scene_.bodies[model.body].name + "' from " + model.element + " (" + still + " m " +
           step->purpose + ")";
  }
  const auto occupant = kappa ? constrainedGoalOccupant(knowledge_, *kappa) : std::nullopt;
  if (!occupant)
    return "reach the goal";
  const std::string body = "'" + scene_.bodies[*occupant].name + "'";
  const auto choice = choosePush(poses, *kappa);
  if (!choice)
    return "free the goal: " + body + " has no valid manipulation region";
  char remaining[32];
  std::snprintf(remaining, sizeof remaining, "%.2f", remainingPush(poses, choice->region));
  return "push " + body + " from " + knowledge_.regions[choice->region].element + " (" + remaining +
         " m to clear the goal)";
}

std::array<double, 2> PushGuidance::heading(const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const
{
  const Pose2D& robot = poses[knowledge_.robot];
  double dx = scene_.goal_x - robot.x, dy = scene_.goal_y - robot.y;
  if (const auto choice = choosePush(poses, kappa))  // none unless a constrained body occupies the goal
  {
    const RegionModel& model = knowledge_.regions[choice->region];
    const PlanarBox box = toWorld(poses[model.body], model.local);
    if (pointInBox(robot.x, robot.y, box))
    {
      const double push = poses[model.body].yaw + model.local.yaw + M_PI;
      return {std::cos(push), std::sin(push)};
    }
    const auto [tx, ty] = detourAround(poses[model.body], footprints_[model.body], robot, box.cx, box.cy);
    dx = tx - robot.x;
    dy = ty - robot.y;
  }
  const double length = std::hypot(dx, dy);
  if (length < 1e-9)
    return {1.0, 0.0};
  return {dx / length, dy / length};
}

}  // namespace ontological_planner::core
