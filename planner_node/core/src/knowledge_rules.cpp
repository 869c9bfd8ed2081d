#include "ontological_planner/knowledge_rules.h"

#include <cmath>

namespace ontological_planner::core
{
namespace
{
bool robotInValidRegionOf(const AbstractKnowledge& k, const InstantiatedKnowledge& kappa, size_t body,
                          const Pose2D& body_pose, double robot_x, double robot_y)
{
  for (const size_t r : k.regionsOf(body))
    if (regionValid(kappa, r) && pointInBox(robot_x, robot_y, toWorld(body_pose, k.regions[r].local)))
      return true;
  return false;
}
}  // namespace

bool regionValid(const InstantiatedKnowledge& kappa, size_t region)
{
  return region < kappa.region_valid.size() && kappa.region_valid[region];
}

BodyClass effectiveClass(const AbstractKnowledge& k, const InstantiatedKnowledge& kappa, size_t body)
{
  return body < kappa.effective_class.size() ? kappa.effective_class[body] : k.classes[body];
}

bool collisionable(const AbstractKnowledge& k, const InstantiatedKnowledge& kappa, size_t body,
                   const Pose2D& body_pose, double robot_x, double robot_y)
{
  switch (effectiveClass(k, kappa, body))
  {
    case BodyClass::Free:
      return true;
    case BodyClass::Constrained:
      return robotInValidRegionOf(k, kappa, body, body_pose, robot_x, robot_y);
    case BodyClass::Fixed:
    case BodyClass::Robot:
      return false;
  }
  return false;
}

bool graspAllowed(const AbstractKnowledge& k, const InstantiatedKnowledge& kappa, size_t body, const Pose2D& body_pose,
                  double robot_x, double robot_y)
{
  for (const size_t r : k.graspRegionsOf(body))
    if (r < kappa.grasp_valid.size() && kappa.grasp_valid[r] &&
        pointInBox(robot_x, robot_y, toWorld(body_pose, k.grasp_regions[r].local)))
      return true;
  return false;
}

bool placeAllowed(const InstantiatedKnowledge& kappa, size_t body, double x, double y)
{
  if (kappa.carried != body)
    return false;
  for (const auto& region : kappa.place_regions)
    if (pointInBox(x, y, region))
      return true;
  return false;
}

double robotToRegion(const AbstractKnowledge& k, const std::vector<Pose2D>& poses, const RegionModel& region)
{
  const Pose2D& robot = poses[k.robot];
  const PlanarBox box = toWorld(poses[region.body], region.local);
  return pointInBox(robot.x, robot.y, box) ? 0.0 : std::hypot(robot.x - box.cx, robot.y - box.cy);
}

std::optional<size_t> constrainedGoalOccupant(const AbstractKnowledge& k, const InstantiatedKnowledge& kappa)
{
  for (const size_t body : kappa.goal_occupants)
    if (k.classes[body] == BodyClass::Constrained)
      return body;
  return std::nullopt;
}

std::vector<size_t> biasRegions(const AbstractKnowledge& k, const InstantiatedKnowledge& kappa)
{
  std::vector<size_t> valid;
  if (const auto occupant = constrainedGoalOccupant(k, kappa))
    for (const size_t r : k.regionsOf(*occupant))
      if (regionValid(kappa, r))
        valid.push_back(r);
  return valid;
}

}  // namespace ontological_planner::core
