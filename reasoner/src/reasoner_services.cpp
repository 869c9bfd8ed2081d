#include "ontological_planner/reasoner_services.h"

#include "ontological_planner/scene.h"

#include <ros/package.h>

#include <string>

namespace ontological_planner
{
using core::PrologArg;
using core::PrologEngine;
using core::PrologValue;
using core::ReasonerError;

namespace
{
/** Runs a typed-service body, turning reasoner errors into ok=false and a message. */
template <typename Response, typename Body>
bool answer(Response& res, const char* service, Body body)
{
  try
  {
    body();
    res.ok = true;
  }
  catch (const ReasonerError& e)
  {
    res.ok = false;
    res.message = e.what();
    ROS_DEBUG("%s: %s", service, e.what());
  }
  return true;
}

const std::string& textOf(const PrologValue& value)
{
  static const std::string empty;
  const auto* s = std::get_if<std::string>(&value);
  return s ? *s : empty;
}

/** Sets the box fields (cx, cy, yaw, hx, hy) a message shares with a planar box. */
template <typename Message>
void setBox(Message& m, const core::PlanarBox& box)
{
  m.cx = box.cx;
  m.cy = box.cy;
  m.yaw = box.yaw;
  m.hx = box.hx;
  m.hy = box.hy;
}

/** A manipulation or grasp region (object frame) as its message. */
ManipulationRegion regionMessage(const core::ManipulationRegion& r)
{
  ManipulationRegion m;
  m.object = r.object;
  m.element = r.element;
  setBox(m, r.local);
  return m;
}
}  // namespace

ReasonerServices::ReasonerServices(ros::NodeHandle& nh)
{
  const std::string package_dir = ros::package::getPath("ontological_planner");
  std::string module_dir;
  nh.param<std::string>("module_dir", module_dir, package_dir + "/reasoner");
  std::vector<std::string> tbox_files;
  nh.param("tbox_files", tbox_files, std::vector<std::string>{package_dir + "/owl/manipulation.owl"});
  std::string scene_file;
  nh.param<std::string>("scene", scene_file, "");

  reasoner_ = std::make_unique<core::PrologReasoner>(module_dir, tbox_files);
  configureQueryServer(nh);
  if (!scene_file.empty())
  {
    loadSceneWithWorld(scene_file);
    ROS_INFO("reasoner: loaded scene '%s' and its initial world from %s", reasoner_->sceneName().c_str(),
             scene_file.c_str());
  }

  services_.push_back(nh.advertiseService("query", &ReasonerServices::query, this));
  services_.push_back(nh.advertiseService("simple_query", &ReasonerServices::query, this));  // json_prolog's name
  services_.push_back(nh.advertiseService("next_solution", &ReasonerServices::nextSolution, this));
  services_.push_back(nh.advertiseService("finish", &ReasonerServices::finish, this));
  services_.push_back(nh.advertiseService("object_classification", &ReasonerServices::objectClassification, this));
  services_.push_back(nh.advertiseService("action_type", &ReasonerServices::actionType, this));
  services_.push_back(nh.advertiseService("determine_goal_region", &ReasonerServices::determineGoalRegion, this));
  services_.push_back(nh.advertiseService("valid_region", &ReasonerServices::validRegion, this));
  services_.push_back(nh.advertiseService("manipulation_regions", &ReasonerServices::manipulationRegions, this));
  services_.push_back(nh.advertiseService("task_knowledge", &ReasonerServices::taskKnowledge, this));
  services_.push_back(nh.advertiseService("grasp_regions", &ReasonerServices::graspRegions, this));
  services_.push_back(nh.advertiseService("place_regions", &ReasonerServices::placeRegions, this));
  services_.push_back(nh.advertiseService("effective_class", &ReasonerServices::effectiveClass, this));
  services_.push_back(nh.advertiseService("goal_infeasible", &ReasonerServices::goalInfeasible, this));
  services_.push_back(nh.advertiseService("clearing_plan", &ReasonerServices::clearingPlan, this));
  services_.push_back(nh.advertiseService("update_world", &ReasonerServices::updateWorld, this));
  services_.push_back(nh.advertiseService("load_scene", &ReasonerServices::loadScene, this));
  reaper_ = nh.createTimer(ros::Duration(std::max(0.05, queryServerOption("idle_timeout") / 4.0)),
                           &ReasonerServices::reapIdleQueries, this);
}

void ReasonerServices::configureQueryServer(ros::NodeHandle& nh)
{
  auto& engine = PrologEngine::instance();
  for (const auto& row : engine.solutions("query_server", "qs_option", {PrologArg::var(), PrologArg::var()}))
  {
    const std::string key = textOf(row[0]);
    XmlRpc::XmlRpcValue value;
    if (!nh.getParam(key, value))
      continue;
    std::string text;
    if (value.getType() == XmlRpc::XmlRpcValue::TypeInt)
      text = std::to_string(static_cast<int>(value));
    else if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble)
      text = std::to_string(static_cast<double>(value));
    else
      throw ReasonerError("parameter " + nh.resolveName(key) + ": a number expected");
    try
    {
      engine.solutions("query_server", "qs_set_option", {PrologArg::atom(key), PrologArg::string(text)});
    }
    catch (const ReasonerError& e)
    {
      throw ReasonerError("parameter " + nh.resolveName(key) + ": " + e.what());
    }
  }
}

double ReasonerServices::queryServerOption(const std::string& key)
{
  const auto rows =
      PrologEngine::instance().solutions("query_server", "qs_option", {PrologArg::atom(key), PrologArg::var()});
  const auto* value = rows.empty() ? nullptr : std::get_if<double>(&rows[0][1]);
  if (!value)
    throw ReasonerError("the query server has no option " + key);
  return *value;
}

bool ReasonerServices::query(PrologQuery::Request& req, PrologQuery::Response& res)
{
  if (req.mode != PrologQuery::Request::ALL_SOLUTIONS && req.mode != PrologQuery::Request::INCREMENTAL)
  {
    res.ok = false;
    res.message = "unknown mode " + std::to_string(req.mode) + " (ALL_SOLUTIONS=0, INCREMENTAL=1)";
    return true;
  }
  const char* mode = req.mode == PrologQuery::Request::ALL_SOLUTIONS ? "all" : "incremental";
  try
  {
    const auto rows = PrologEngine::instance().solutions(
        "query_server", "qs_open",
        {PrologArg::string(req.id), PrologArg::atom(mode), PrologArg::string(req.query), PrologArg::var(),
         PrologArg::var()});
    res.ok = !rows.empty() && textOf(rows[0][3]) == "ok";
    res.message = rows.empty() ? "query could not be opened" : textOf(rows[0][4]);
  }
  catch (const ReasonerError& e)
  {
    res.ok = false;
    res.message = e.what();
  }
  return true;
}

bool ReasonerServices::nextSolution(PrologNextSolution::Request& req, PrologNextSolution::Response& res)
{
  try
  {
    const auto rows = PrologEngine::instance().solutions(
        "query_server", "qs_next", {PrologArg::string(req.id), PrologArg::var(), PrologArg::var()});
    const std::string status = rows.empty() ? "query_failed" : textOf(rows[0][1]);
    res.solution = rows.empty() ? "" : textOf(rows[0][2]);
    if (status == "ok")
      res.status = PrologNextSolution::Response::OK;
    else if (status == "no_solution")
      res.status = PrologNextSolution::Response::NO_SOLUTION;
    else if (status == "wrong_id")
      res.status = PrologNextSolution::Response::WRONG_ID;
    else
      res.status = PrologNextSolution::Response::QUERY_FAILED;
  }
  catch (const ReasonerError& e)
  {
    res.status = PrologNextSolution::Response::QUERY_FAILED;
    res.solution = e.what();
  }
  return true;
}

void ReasonerServices::finishAllQueries()
{
  PrologFinish::Request all;
  all.id = "*";
  PrologFinish::Response none;
  finish(all, none);
}

bool ReasonerServices::finish(PrologFinish::Request& req, PrologFinish::Response&)
{
  try
  {
    PrologEngine::instance().solutions("query_server", "qs_finish", {PrologArg::string(req.id)});
  }
  catch (const ReasonerError& e)
  {
    ROS_WARN("reasoner: finish(%s): %s", req.id.c_str(), e.what());
  }
  return true;
}

bool ReasonerServices::objectClassification(ObjectClassification::Request& req, ObjectClassification::Response& res)
{
  return answer(res, "object_classification", [&] {
    for (const auto& a : reasoner_->objectClassification(req.object, req.object_type, req.manip_type))
    {
      ObjectClass m;
      m.object = a.object;
      m.object_type = a.object_type;
      m.manip_type = a.manip_type;
      res.solutions.push_back(m);
    }
  });
}

bool ReasonerServices::actionType(ActionType::Request& req, ActionType::Response& res)
{
  return answer(res, "action_type", [&] {
    for (const auto& a : reasoner_->actionTypes(req.object, req.element, req.action))
    {
      ObjectAction m;
      m.object = a.object;
      m.element = a.element;
      m.action = a.action;
      res.solutions.push_back(m);
    }
  });
}

bool ReasonerServices::determineGoalRegion(DetermineGoalRegion::Request& req, DetermineGoalRegion::Response& res)
{
  return answer(res, "determine_goal_region", [&] { res.objects = reasoner_->determineGoalRegion(req.object); });
}

bool ReasonerServices::validRegion(ValidRegion::Request& req, ValidRegion::Response& res)
{
  return answer(res, "valid_region", [&] {
    for (const auto& a : reasoner_->validRegions(req.object, req.element, req.valid))
    {
      RegionValidity m;
      m.object = a.object;
      m.element = a.element;
      m.valid = a.valid;
      res.solutions.push_back(m);
    }
  });
}

bool ReasonerServices::effectiveClass(EffectiveClass::Request& req, EffectiveClass::Response& res)
{
  return answer(res, "effective_class", [&] {
    for (const auto& a : reasoner_->effectiveClasses(req.object, req.effective_class))
    {
      ObjectEffectiveClass m;
      m.object = a.object;
      m.effective_class = a.effective_class;
      m.reason = a.reason;
      res.solutions.push_back(m);
    }
  });
}

bool ReasonerServices::goalInfeasible(GoalInfeasible::Request&, GoalInfeasible::Response& res)
{
  return answer(res, "goal_infeasible", [&] {
    for (const auto& a : reasoner_->goalInfeasibility())
    {
      GoalInfeasibility m;
      m.object = a.object;
      m.reason = a.reason;
      m.explanation = a.explanation;
      res.solutions.push_back(m);
    }
  });
}

bool ReasonerServices::clearingPlan(ClearingPlan::Request&, ClearingPlan::Response& res)
{
  return answer(res, "clearing_plan", [&] {
    for (const auto& s : reasoner_->clearingPlan())
    {
      ClearingStep m;
      m.object = s.object;
      m.element = s.element;
      m.dx = s.dx;
      m.dy = s.dy;
      m.distance = s.distance;
      m.purpose = s.purpose;
      m.target_is_goal = s.target_is_goal;
      setBox(m, s.target);
      m.cost = s.cost;
      res.steps.push_back(m);
    }
  });
}

bool ReasonerServices::manipulationRegions(ManipulationRegions::Request&, ManipulationRegions::Response& res)
{
  return answer(res, "manipulation_regions", [&] {
    for (const auto& r : reasoner_->manipulationRegions())
      res.regions.push_back(regionMessage(r));
  });
}

bool ReasonerServices::graspRegions(GraspRegions::Request&, GraspRegions::Response& res)
{
  return answer(res, "grasp_regions", [&] {
    for (const auto& r : reasoner_->graspRegions())
      res.regions.push_back(regionMessage(r));
  });
}

bool ReasonerServices::placeRegions(PlaceRegions::Request& req, PlaceRegions::Response& res)
{
  return answer(res, "place_regions", [&] {
    if (req.object.empty())
      throw ReasonerError("place_regions: the request names no object");
    for (const auto& r : reasoner_->placeRegionsOf(req.object))
    {
      PlaceRegion m;
      m.object = r.object;
      m.kind = r.kind;
      setBox(m, r.box);
      res.regions.push_back(m);
    }
  });
}

bool ReasonerServices::taskKnowledge(TaskKnowledge::Request&, TaskKnowledge::Response& res)
{
  return answer(res, "task_knowledge", [&] {
    const auto task = reasoner_->taskKnowledge();
    res.robot = task.robot;
    res.goal_radius = task.goal_radius;
    res.max_push_force = task.max_push_force;
    res.max_speed = task.max_speed;
    res.has_gripper = task.has_gripper;
    res.max_payload = task.max_payload;
    res.max_grasp_width = task.max_grasp_width;
    res.grasp_region_depth = task.grasp_region_depth;
    res.goal_object = task.goal_object;
  });
}

bool ReasonerServices::updateWorld(UpdateWorld::Request& req, UpdateWorld::Response& res)
{
  return answer(res, "update_world", [&] {
    core::WorldFacts world;
    world.goal_x = req.goal_x;
    world.goal_y = req.goal_y;
    world.friction = req.friction;
    world.gravity = req.gravity;
    world.has_bounds = req.has_bounds != 0;
    world.x_min = req.x_min;
    world.y_min = req.y_min;
    world.x_max = req.x_max;
    world.y_max = req.y_max;
    for (const auto& b : req.bodies)
      world.bodies.push_back({b.name, b.x, b.y, b.yaw, b.half_x, b.half_y, b.half_z, b.mass, b.anchored != 0});
    reasoner_->updateWorld(world);
  });
}

void ReasonerServices::loadSceneWithWorld(const std::string& scene_file)
{
  core::Scene scene;
  try
  {
    scene = core::loadScene(scene_file);
  }
  catch (const core::SceneError& e)
  {
    throw ReasonerError(e.what());
  }
  reasoner_->loadScene(scene.owl_file);
  reasoner_->updateWorld(scene.initialWorldFacts());
}

bool ReasonerServices::loadScene(LoadScene::Request& req, LoadScene::Response& res)
{
  return answer(res, "load_scene", [&] {
    if (!req.scene_file.empty())
      loadSceneWithWorld(req.scene_file);
    else
      reasoner_->loadScene(req.owl_file);
    res.scene = reasoner_->sceneName();
  });
}

void ReasonerServices::reapIdleQueries(const ros::TimerEvent&)
{
  try
  {
    const auto rows = PrologEngine::instance().solutions("query_server", "qs_reap", {PrologArg::var()});
    if (!rows.empty())
      if (const auto* n = std::get_if<double>(&rows[0][0]); n && *n > 0)
        ROS_INFO("reasoner: finished %.0f idle queries", *n);
  }
  catch (const ReasonerError& e)
  {
    ROS_WARN("reasoner: reaping idle queries failed: %s", e.what());
  }
}

}  // namespace ontological_planner
