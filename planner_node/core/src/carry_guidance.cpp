#include "ontological_planner/carry_guidance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace ontological_planner::core
{
CarryGuidance::CarryGuidance(const Scene& scene, const AbstractKnowledge& knowledge, const PushGuidance& push)
  : scene_(scene), knowledge_(knowledge), push_(push)
{
  for (const auto& body : scene_.bodies)
    footprints_.push_back(body.footprint());
  double widest = 0.0;  // the largest half width of the bodies that could be carried
  for (const auto& region : knowledge_.grasp_regions)
    widest = std::max(widest, std::min(footprints_[region.body].hx, footprints_[region.body].hy));
  for (const auto& body : scene_.bodies)
    if (body.anchored)
    {
      PlanarBox box = toWorld({body.x, body.y, body.yaw}, body.footprint());
      box.hx += widest;
      box.hy += widest;
      anchored_.push_back(box);
    }
}

bool CarryGuidance::pushed(size_t body, const std::vector<Pose2D>& poses, const InstantiatedKnowledge& kappa) const
{
  for (const auto& step : kappa.clearing_plan)  // the task planner clears the goal with pushes of it
    if (knowledge_.regions[step.region].body == body)
      return true;
  return knowledge_.classes[body] == BodyClass::Constrained && push_.pushClearsGoal(poses, kappa);
}

bool CarryGuidance::nearestInSight(const Pose2D& body, const std::vector<PlanarBox>& places, PlanarBox& place) const
{
  // nearest first, one at a time: the nearest is mostly in sight, so most calls look at every place once
  std::vector<char> tried(places.size(), 0);
  for (size_t round = 0; round < places.size(); ++round)
  {
    size_t nearest = places.size();
    double nearest_distance = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < places.size(); ++i)
      if (const double d = std::hypot(places[i].cx - body.x, places[i].cy - body.y); !tried[i] && d < nearest_distance)
      {
        nearest = i;
        nearest_distance = d;
      }
    tried[nearest] = 1;
    bool in_sight = true;
    for (const auto& obstacle : anchored_)  // one the body already reaches into cannot tell a way from another
      in_sight = in_sight && (pointInBox(body.x, body.y, obstacle) ||
                              !segmentCrossesBox(body.x, body.y, places[nearest].cx, places[nearest].cy, obstacle));
    if (in_sight)
    {
      place = places[nearest];
      return true;
    }
  }
  return false;
}

bool CarryGuidance::objectInTarget(const std::vector<Pose2D>& poses, std::optional<size_t> held) const
{
  if (!knowledge_.goal_object || held == knowledge_.goal_object)
    return false;
  const Pose2D& body = poses[*knowledge_.goal_object];
  return std::hypot(body.x - scene_.goal_x, body.y - scene_.goal_y) <= knowledge_.task.goal_radius;
}

std::optional<CarryGuidance::Carry> CarryGuidance::carry(const std::vector<Pose2D>& poses, std::optional<size_t> held,
                                                         const InstantiatedKnowledge& kappa) const
{
  if (!kappa.carried || kappa.place_regions.empty())
    return std::nullopt;
  Carry result;
  result.body = *kappa.carried;
  result.held = held == kappa.carried;
  if (!result.held)
  {
    if (knowledge_.goal_object == result.body && objectInTarget(poses, held))
      return std::nullopt;
    double nearest = std::numeric_limits<double>::infinity();
    for (const size_t r : knowledge_.graspRegionsOf(result.body))
      if (r < kappa.grasp_valid.size() && kappa.grasp_valid[r] && robotToRegion(knowledge_, poses, knowledge_.grasp_regions[r]) < nearest)
      {
        nearest = robotToRegion(knowledge_, poses, knowledge_.grasp_regions[r]);
        result.grasp_region = r;
      }
    if (!result.grasp_region)
      return std::nullopt;
  }
  const Pose2D& body = poses[result.body];
  result.to_target = kappa.target_first;
  result.place = kappa.place_regions.front();
  if (!kappa.target_first && !nearestInSight(body, kappa.place_regions, result.place))
    return std::nullopt;
  const double carry = pointInBox(body.x, body.y, result.place) ? 0.0
                                                               : std::hypot(result.place.cx - body.x, result.place.cy - body.y);
  // after the release: the target is the goal, or the robot still has its way from the place to the goal
  const double after = result.to_target ? 0.0
                                        : std::max(0.0, std::hypot(scene_.goal_x - result.place.cx,
                                                                   scene_.goal_y - result.place.cy) -
                                                            knowledge_.task.goal_radius);
  result.cost = carry + after + kPhaseCost;
  if (result.held)
    return result;
  result.cost += robotToRegion(knowledge_, poses, knowledge_.grasp_regions[*result.grasp_region]) + kPhaseCost;
  // pushes that clear the goal (the task planner's, or rule 7's), where they are cheaper, are the way
  if (knowledge_.goal_object != result.body && pushed(result.body, poses, kappa) &&
      push_.goalDistance(poses, kappa) <= result.cost)
    return std::nullopt;
  return result;
}

std::array<double, 2> CarryGuidance::heading(const std::vector<Pose2D>& poses, const Carry& carry) const
{
  const Pose2D& robot = poses[knowledge_.robot];
  const Pose2D& body = poses[carry.body];
  double dx, dy;
  if (carry.held)
  {
    dx = carry.place.cx - body.x;
    dy = carry.place.cy - body.y;
  }
  else
  {
    const RegionModel& model = knowledge_.grasp_regions[*carry.grasp_region];
    const PlanarBox box = toWorld(body, model.local);
    if (pointInBox(robot.x, robot.y, box))
    {
      const double towards_face = body.yaw + model.local.yaw + M_PI;
      return {std::cos(towards_face), std::sin(towards_face)};
    }
    const auto [tx, ty] = push_.detourAround(body, footprints_[carry.body], robot, box.cx, box.cy);
    dx = tx - robot.x;
    dy = ty - robot.y;
  }
  const double length = std::hypot(dx, dy);
  if (length < 1e-9)
    return {1.0, 0.0};
  return {dx / length, dy / length};
}

GripperCommand CarryGuidance::gripperCommand(const std::vector<Pose2D>& poses, const Carry& carry) const
{
  const Pose2D& body = poses[carry.body];
  if (carry.held)
    return pointInBox(body.x, body.y, carry.place) ? GripperCommand::Release : GripperCommand::Keep;
  const Pose2D& robot = poses[knowledge_.robot];
  const PlanarBox box = toWorld(body, knowledge_.grasp_regions[*carry.grasp_region].local);
  return pointInBox(robot.x, robot.y, box) ? GripperCommand::Grasp : GripperCommand::Keep;
}

std::string CarryGuidance::manipulationStep(const Carry& carry) const
{
  const std::string body = "'" + scene_.bodies[carry.body].name + "'";
  if (!carry.held)
    return "pick " + body + " from " + knowledge_.grasp_regions[*carry.grasp_region].element;
  if (carry.to_target)
    return "place " + body + " on its target";
  char at[64];
  std::snprintf(at, sizeof at, "(%.2f, %.2f)", carry.place.cx, carry.place.cy);
  return "place " + body + " on the floor at " + at + " (off the goal)";
}

}  // namespace ontological_planner::core
