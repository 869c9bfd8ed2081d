#include "ontological_planner/ros_reasoner_client.h"

#include <ontological_planner/ActionType.h>
#include <ontological_planner/DetermineGoalRegion.h>
#include <ontological_planner/LoadScene.h>
#include <ontological_planner/GraspRegions.h>
#include <ontological_planner/ManipulationRegions.h>
#include <ontological_planner/PlaceRegions.h>
#include <ontological_planner/ObjectClassification.h>
#include <ontological_planner/TaskKnowledge.h>
#include <ontological_planner/ValidRegion.h>
#include <ontological_planner/EffectiveClass.h>
#include <ontological_planner/GoalInfeasible.h>
#include <ontological_planner/ClearingPlan.h>

namespace ontological_planner
{
RosReasonerClient::RosReasonerClient(ros::NodeHandle& nh, const std::string& reasoner_node, double wait_timeout)
  : nh_(nh), node_(ros::names::resolve(reasoner_node))
{
  for (const char* service : {"load_scene", "update_world", "object_classification", "action_type",
                              "manipulation_regions", "determine_goal_region", "valid_region", "task_knowledge",
                              "effective_class", "goal_infeasible", "clearing_plan"})
    if (!ros::service::waitForService(node_ + "/" + service, ros::Duration(wait_timeout)))
      throw core::ReasonerError("reasoner " + node_ + " not available: no service " + node_ + "/" + service +
                                " after " + std::to_string(wait_timeout) + " s");
}

bool RosReasonerClient::reachable() const
{
  return ros::service::exists(node_ + "/update_world", false);
}

template <typename Srv>
typename Srv::Response RosReasonerClient::call(const std::string& service, Srv srv)
{
  const std::string name = node_ + "/" + service;
  if (!ros::service::call(name, srv))
    throw core::ReasonerError("call to " + name + " failed (is the reasoner running?)");
  if (!srv.response.ok)
    throw core::ReasonerError(name + ": " + srv.response.message);
  return srv.response;
}

void RosReasonerClient::loadScene(const std::string& owl_file)
{
  LoadScene srv;
  srv.request.owl_file = owl_file;
  call("load_scene", srv);
}

UpdateWorld::Request updateWorldRequest(const core::WorldFacts& world)
{
  UpdateWorld::Request request;
  for (const auto& b : world.bodies)
  {
    BodyFacts m;
    m.name = b.name;
    m.x = b.x;
    m.y = b.y;
    m.yaw = b.yaw;
    m.half_x = b.half_x;
    m.half_y = b.half_y;
    m.half_z = b.half_z;
    m.mass = b.mass;
    m.anchored = b.anchored;
    request.bodies.push_back(m);
  }
  request.goal_x = world.goal_x;
  request.goal_y = world.goal_y;
  request.friction = world.friction;
  request.gravity = world.gravity;
  request.has_bounds = world.has_bounds;
  request.x_min = world.x_min;
  request.y_min = world.y_min;
  request.x_max = world.x_max;
  request.y_max = world.y_max;
  return request;
}

void RosReasonerClient::updateWorld(const core::WorldFacts& world)
{
  UpdateWorld srv;
  srv.request = updateWorldRequest(world);
  call("update_world", srv);
}

std::vector<core::ObjectClass> RosReasonerClient::objectClassification()
{
  std::vector<core::ObjectClass> result;
  for (const auto& s : call("object_classification", ObjectClassification()).solutions)
    result.push_back({s.object, s.object_type, s.manip_type});
  return result;
}

std::vector<core::ObjectAction> RosReasonerClient::actionTypes()
{
  std::vector<core::ObjectAction> result;
  for (const auto& s : call("action_type", ActionType()).solutions)
    result.push_back({s.object, s.element, s.action});
  return result;
}

std::vector<core::ManipulationRegion> RosReasonerClient::manipulationRegions()
{
  std::vector<core::ManipulationRegion> result;
  for (const auto& r : call("manipulation_regions", ManipulationRegions()).regions)
    result.push_back({r.object, r.element, {r.cx, r.cy, r.yaw, r.hx, r.hy}});
  return result;
}

std::vector<core::ManipulationRegion> RosReasonerClient::graspRegions()
{
  std::vector<core::ManipulationRegion> result;
  for (const auto& r : call("grasp_regions", GraspRegions()).regions)
    result.push_back({r.object, r.element, {r.cx, r.cy, r.yaw, r.hx, r.hy}});
  return result;
}

std::vector<core::PlaceRegion> RosReasonerClient::placeRegionsOf(const std::string& object)
{
  PlaceRegions srv;
  srv.request.object = object;
  std::vector<core::PlaceRegion> result;
  for (const auto& r : call("place_regions", srv).regions)
    result.push_back({r.object, r.kind, {r.cx, r.cy, r.yaw, r.hx, r.hy}});
  return result;
}

std::vector<std::string> RosReasonerClient::goalOccupants()
{
  std::vector<std::string> occupants;
  for (const auto& o : call("determine_goal_region", DetermineGoalRegion()).objects)
    if (o != "null")
      occupants.push_back(o);
  return occupants;
}

std::vector<core::RegionValidity> RosReasonerClient::validRegionsOf(const std::string& object)
{
  ValidRegion srv;
  srv.request.object = object;
  std::vector<core::RegionValidity> result;
  for (const auto& s : call("valid_region", srv).solutions)
    result.push_back({s.object, s.element, s.valid != 0});
  return result;
}

std::vector<core::EffectiveClass> RosReasonerClient::effectiveClassOf(const std::string& object)
{
  EffectiveClass srv;
  srv.request.object = object;
  std::vector<core::EffectiveClass> result;
  for (const auto& s : call("effective_class", srv).solutions)
    result.push_back({s.object, s.effective_class, s.reason});
  return result;
}

std::vector<core::GoalInfeasibility> RosReasonerClient::goalInfeasibility()
{
  std::vector<core::GoalInfeasibility> result;
  for (const auto& s : call("goal_infeasible", GoalInfeasible()).solutions)
    result.push_back({s.object, s.reason, s.explanation});
  return result;
}

std::vector<core::ClearingStep> RosReasonerClient::clearingPlan()
{
  std::vector<core::ClearingStep> result;
  for (const auto& s : call("clearing_plan", ClearingPlan()).steps)
    result.push_back({s.object, s.element, s.dx, s.dy, s.distance, s.purpose, s.target_is_goal != 0,
                      {s.cx, s.cy, s.yaw, s.hx, s.hy}, s.cost});
  return result;
}

core::TaskKnowledge RosReasonerClient::taskKnowledge()
{
  const auto r = call("task_knowledge", TaskKnowledge());
  core::TaskKnowledge task;
  task.robot = r.robot;
  task.goal_radius = r.goal_radius;
  task.max_push_force = r.max_push_force;
  task.max_speed = r.max_speed;
  task.has_gripper = r.has_gripper != 0;
  task.max_payload = r.max_payload;
  task.max_grasp_width = r.max_grasp_width;
  task.grasp_region_depth = r.grasp_region_depth;
  task.goal_object = r.goal_object;
  return task;
}

}  // namespace ontological_planner
