#include "ontological_planner/planner_services.h"

#include <geometry_msgs/TransformStamped.h>
#include <ros/package.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <set>
#include <limits>
#include <stdexcept>

namespace ontological_planner
{
namespace
{
const std::string kCancelledByTheClient = "cancelled by the client";

geometry_msgs::Point point(const core::Pose2D& pose)
{
  geometry_msgs::Point p;
  p.x = pose.x;
  p.y = pose.y;
  return p;
}

nav_msgs::Path pathOf(const core::PlanResult& result, size_t body, const std::string& frame)
{
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = ros::Time::now();
  for (size_t i = 0; i < result.trajectory.size(); ++i)
  {
    geometry_msgs::PoseStamped pose;
    pose.header.frame_id = frame;
    pose.header.stamp = path.header.stamp + ros::Duration(result.times[i]);
    pose.pose.position.x = result.trajectory[i][body].x;
    pose.pose.position.y = result.trajectory[i][body].y;
    pose.pose.orientation = yawQuaternion(result.trajectory[i][body].yaw);
    path.poses.push_back(pose);
  }
  return path;
}

PlanBody planBody(const core::BodyModel& b)
{
  PlanBody m;
  m.name = b.name;
  m.shape = b.shape.type == core::Shape::Type::Sphere     ? "sphere"
            : b.shape.type == core::Shape::Type::Cylinder ? "cylinder"
                                                          : "box";
  double hx, hy, hz;
  b.shape.halfExtents(hx, hy, hz);
  m.size_x = 2 * hx;
  m.size_y = 2 * hy;
  m.size_z = 2 * hz;
  m.x = b.x;
  m.y = b.y;
  m.yaw = b.yaw;
  m.anchored = b.anchored;
  return m;
}

/** Calls visit(name, field) for every planner parameter a ROS name sets: the one list of those names. */
template <typename Visit>
void visitParameters(core::PlannerParameters& p, Visit visit)
{
  visit("goal_bias", p.goal_bias);
  visit("heading_bias", p.heading_bias);
  visit("heading_spread", p.heading_spread);
  visit("propagation_step", p.propagation_step);
  visit("min_control_steps", p.min_control_steps);
  visit("max_control_steps", p.max_control_steps);
  visit("projection_cell", p.projection_cell);
  visit("threads", p.threads);
  visit("parallel_mode", p.parallel_mode);
}

void readParameter(const ros::NodeHandle& nh, const std::string& name, double& value)
{
  if (nh.hasParam(name) && !nh.getParam(name, value))
    throw std::invalid_argument("parameter " + nh.resolveName(name) + ": a number expected");
}

void readParameter(const ros::NodeHandle& nh, const std::string& name, unsigned int& value)
{
  int number = 0;
  if (!nh.hasParam(name))
    return;
  if (!nh.getParam(name, number) || number < 0)
    throw std::invalid_argument("parameter " + nh.resolveName(name) + ": a non-negative integer expected");
  value = static_cast<unsigned int>(number);
}

void readParameter(const ros::NodeHandle& nh, const std::string& name, std::string& value)
{
  if (nh.hasParam(name) && !nh.getParam(name, value))
    throw std::invalid_argument("parameter " + nh.resolveName(name) + ": a string expected");
}

void parseParameter(const std::string& /*name*/, const std::string& text, std::string& value) { value = text; }

void parseParameter(const std::string& name, const std::string& text, double& value)
{
  size_t used = 0;
  try
  {
    value = std::stod(text, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw std::invalid_argument("parameters: " + name + " = '" + text + "' is not a number");
}

void parseParameter(const std::string& name, const std::string& text, unsigned int& value)
{
  size_t used = 0;
  unsigned long number = 0;
  try
  {
    number = text.find('-') == std::string::npos ? std::stoul(text, &used) : 0;
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used == 0 || used != text.size() || number > std::numeric_limits<unsigned int>::max())
    throw std::invalid_argument("parameters: " + name + " = '" + text + "' is not a non-negative integer");
  value = static_cast<unsigned int>(number);
}

std::pair<std::string, std::string> nameAndValue(const std::string& setting, const char* field)
{
  const auto equals = setting.find('=');
  if (equals == std::string::npos || equals == 0)
    throw std::invalid_argument(std::string(field) + ": '" + setting + "' is not name=value");
  return {setting.substr(0, equals), setting.substr(equals + 1)};
}

/**
 * The message of another type with the same fields (the action's goal and the service's request, its result
 * and the response): the same bytes on the wire, so one is read from the other's serialization.
 */
template <typename To, typename From>
To sameFields(const From& from)
{
  static_assert(ros::message_traits::MD5Sum<To>::static_value1 == ros::message_traits::MD5Sum<From>::static_value1 &&
                    ros::message_traits::MD5Sum<To>::static_value2 == ros::message_traits::MD5Sum<From>::static_value2,
                "action/Plan.action must repeat the fields of srv/Plan.srv");
  std::vector<uint8_t> bytes(ros::serialization::serializationLength(from));
  ros::serialization::OStream out(bytes.data(), static_cast<uint32_t>(bytes.size()));
  ros::serialization::serialize(out, from);
  To to;
  ros::serialization::IStream in(bytes.data(), static_cast<uint32_t>(bytes.size()));
  ros::serialization::deserialize(in, to);
  return to;
}

}  // namespace

PlannerServices::PlannerServices(ros::NodeHandle& nh) : nh_(nh)
{
  nh.param<std::string>("scenes_dir", scenes_dir_, ros::package::getPath("ontological_planner") + "/scenes");
  nh.param<std::string>("default_scene", default_scene_, "paper_room");
  std::string frame_id, frame_prefix = ros::this_node::getNamespace() == "/" ? "" : ros::this_node::getNamespace();
  if (!frame_prefix.empty())  // "/robot1" -> "robot1/"
    frame_prefix = frame_prefix.substr(1) + "/";
  bool replay = true;
  nh.param<std::string>("frame_id", frame_id, "map");
  nh.param<std::string>("frame_prefix", frame_prefix, frame_prefix);
  nh.param("replay", replay, replay);
  std::string reasoner;
  double wait = 20.0;
  nh.param<std::string>("reasoner", reasoner, "reasoner");  // relative: the reasoner of this namespace
  nh.param("reasoner_wait", wait, wait);
  nh.param("reasoner_check_period", reasoner_check_period_, reasoner_check_period_);
  if (!(reasoner_check_period_ > 0.0))
    throw core::ReasonerError("parameter ~reasoner_check_period: a positive number of seconds expected");
  parametersFor(Plan::Request());  // a bad ~parameter stops the node at start, naming it

  reasoner_ = std::make_unique<RosReasonerClient>(nh, reasoner, wait);
  robot_path_pub_ = nh.advertise<nav_msgs::Path>("robot_path", 1, true);
  visualization_ = std::make_unique<PlanVisualization>(nh, frame_prefix, frame_id, replay);
  showScene(default_scene_);
  nh.param("max_queued_goals", max_queued_goals_, max_queued_goals_);
  if (max_queued_goals_ < 0)
    throw core::ReasonerError("parameter ~max_queued_goals: a non-negative number of goals expected");
  plan_service_ = nh.advertiseService("plan", &PlannerServices::plan, this);
  plan_action_ = std::make_unique<PlanActionServer>(
      nh, "plan", [this](GoalHandle goal) { goalReceived(goal); }, [this](GoalHandle goal) { cancelRequested(goal); },
      false);
  worker_ = std::thread([this] { planQueuedGoals(); });
  feedback_timer_ = nh.createWallTimer(ros::WallDuration(kFeedbackPeriod), &PlannerServices::publishFeedback, this);
  plan_action_->start();
}

core::PlannerParameters PlannerServices::parametersFor(const Plan::Request& req) const
{
  core::PlannerParameters p;  // the defaults, then the node's ~parameters as they are now, then the request's
  visitParameters(p, [&](const char* name, auto& field) { readParameter(nh_, name, field); });
  std::map<std::string, std::string> ompl_parameters;
  if (nh_.hasParam("ompl_parameters") && !nh_.getParam("ompl_parameters", ompl_parameters))
    throw std::invalid_argument("parameter " + nh_.resolveName("ompl_parameters") +
                                ": a dictionary of names and values (as strings) expected");
  p.ompl_parameters.assign(ompl_parameters.begin(), ompl_parameters.end());
  for (const auto& setting : req.parameters)
  {
    const auto [name, value] = nameAndValue(setting, "parameters");
    bool known = false;
    std::string names;
    visitParameters(p, [&, &name = name, &value = value](const char* n, auto& field) {
      names += (names.empty() ? "" : ", ") + std::string(n);
      if (name == n)
      {
        parseParameter(name, value, field);
        known = true;
      }
    });
    if (!known)
      throw std::invalid_argument("parameters: unknown planner parameter '" + name + "' (known: " + names +
                                  "; OMPL's own go in ompl_parameters)");
  }
  for (const auto& setting : req.ompl_parameters)
    p.ompl_parameters.push_back(nameAndValue(setting, "ompl_parameters"));
  return p;
}

void PlannerServices::showScene(const std::string& name_or_file)
{
  try
  {
    const core::Scene& s = scene(name_or_file);
    core::MotionPlanner planner(s, *reasoner_);
    const core::PlanResult described = planner.describe(core::PlanRequest());
    if (described.start_regions.empty() && described.message != "described")
      ROS_WARN("planner: scene %s drawn without its regions: %s", s.name.c_str(), described.message.c_str());
    visualization_->showScene(s, described);
    shown_scene_ = &s;
  }
  catch (const std::exception& e)
  {
    ROS_WARN("planner: cannot draw scene '%s': %s", name_or_file.c_str(), e.what());
  }
}

const core::Scene& PlannerServices::scene(const std::string& name_or_file)
{
  const auto found = scenes_.find(name_or_file);
  if (found != scenes_.end())
    return found->second;
  const auto ends_with = [&](const std::string& suffix) {
    return name_or_file.size() > suffix.size() &&
           name_or_file.compare(name_or_file.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".yaml") || ends_with(".yml"))  // a scene file anywhere: the user's own scene
    return scenes_.emplace(name_or_file, core::loadScene(name_or_file)).first->second;
  const std::string file = scenes_dir_ + "/" + name_or_file + "/scene.yaml";
  if (name_or_file.empty() || name_or_file.find('/') != std::string::npos ||
      name_or_file.find("..") != std::string::npos || !std::filesystem::exists(file))
  {
    std::set<std::string> available;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(scenes_dir_, error))
      if (std::filesystem::exists(entry.path() / "scene.yaml"))
        available.insert(entry.path().filename().string());
    std::string names;
    for (const auto& n : available)
      names += (names.empty() ? "" : ", ") + n;
    throw core::SceneError("unknown scene '" + name_or_file + "': give the path of a scene.yaml or one of the scenes of " +
                           scenes_dir_ + ": " + (names.empty() ? "(none)" : names));
  }
  return scenes_.emplace(name_or_file, core::loadScene(file)).first->second;
}

std::optional<std::string> PlannerServices::busyReason() const
{
  if (!stop_reason_.empty())
    return stop_reason_;
  if (!busy_ && queued_goals_.empty())
    return std::nullopt;
  char elapsed[32] = "";
  if (active_progress_)
    std::snprintf(elapsed, sizeof elapsed, " for %.1f s", active_progress_->snapshot().elapsed);
  return std::string("the planner is busy: another plan has been running") + elapsed + ", " +
         std::to_string(queued_goals_.size()) + " goal(s) of the plan action queued; ask again later, or send the " +
         "request as a goal of the plan action, which queues it";
}

bool PlannerServices::plan(Plan::Request& req, Plan::Response& res)
{
  const auto cancellation = std::make_shared<core::PlanCancellation>();
  {
    const std::lock_guard<std::mutex> lock(state_mutex_);
    if (const auto reason = busyReason())
    {
      res.success = false;
      res.message = *reason;
      ROS_WARN("planner: refused a plan request: %s", reason->c_str());
      return true;
    }
    busy_ = true;
    active_cancellation_ = cancellation;
  }
  res = runPlan(req, cancellation, nullptr);
  {
    const std::lock_guard<std::mutex> lock(state_mutex_);
    busy_ = false;
    active_cancellation_.reset();
  }
  state_changed_.notify_all();
  return true;
}

Plan::Response PlannerServices::runPlan(const Plan::Request& req,
                                        const std::shared_ptr<core::PlanCancellation>& cancellation,
                                        const std::shared_ptr<core::PlanProgress>& progress)
{
  Plan::Response res;
  try
  {
    const core::Scene& s = scene(req.scene.empty() ? default_scene_ : req.scene);
    core::PlanRequest request;
    request.planner = req.planner;
    request.time_limit = req.time_limit;
    request.seed = req.seed;
    request.use_knowledge = req.use_knowledge;
    request.parameters = parametersFor(req);
    request.cancellation = cancellation;
    request.progress = progress;
    core::MotionPlanner planner(s, *reasoner_);
    if (shown_scene_ != &s)  // a scene is drawn as soon as it is loaded, not when its first plan is done
      showScene(req.scene.empty() ? default_scene_ : req.scene);
    const core::PlanResult result = watchingTheReasoner(*cancellation, [&] { return planner.plan(request); });
    fillResponse(s, result, req.return_tree, res);
    ROS_INFO("planner: %s %s %s seed %u: %s in %.3f s, %u states, %zu reasoner queries", s.name.c_str(),
             req.planner.c_str(), req.use_knowledge ? "knowledge" : "baseline", req.seed, result.message.c_str(),
             result.planning_time, result.tree_states, result.knowledge.reasoner_queries);
    if (result.attempted && !cancellation->cancelled())
      publishPlan(s, result);
  }
  catch (const std::exception& e)
  {
    res.success = false;
    res.message = e.what();
    ROS_WARN("planner: %s", e.what());
  }
  return res;
}

void PlannerServices::goalReceived(GoalHandle goal)
{
  const std::lock_guard<std::mutex> lock(state_mutex_);
  std::string refusal = stop_reason_;
  if (refusal.empty() && static_cast<int>(queued_goals_.size()) >= max_queued_goals_)
    refusal = "the queue is full: " + std::to_string(queued_goals_.size()) +
              " goals wait (~max_queued_goals); send this one when one of them is done";
  if (!refusal.empty())
  {
    PlanResult result;
    result.message = refusal;
    goal.setRejected(result, refusal);  // the action server's lock is this thread's already
    return;
  }
  queued_goals_.push_back(goal);
  state_changed_.notify_all();
}

void PlannerServices::cancelRequested(GoalHandle goal)
{
  const std::lock_guard<std::mutex> lock(state_mutex_);
  if (active_goal_ && *active_goal_ == goal)
  {
    active_cancellation_->cancel(kCancelledByTheClient);
    return;
  }
  const auto queued = std::find(queued_goals_.begin(), queued_goals_.end(), goal);
  if (queued == queued_goals_.end())
    return;
  queued_goals_.erase(queued);
  PlanResult result;
  result.message = kCancelledByTheClient + " while queued";
  goal.setCanceled(result, result.message);
}

void PlannerServices::planQueuedGoals()
{
  std::unique_lock<std::mutex> lock(state_mutex_);
  while (true)
  {
    state_changed_.wait(lock, [&] { return !stop_reason_.empty() || (!busy_ && !queued_goals_.empty()); });
    if (!stop_reason_.empty())
      return;
    GoalHandle goal = queued_goals_.front();
    queued_goals_.pop_front();
    const auto cancellation = std::make_shared<core::PlanCancellation>();
    const auto progress = std::make_shared<core::PlanProgress>();
    busy_ = true;
    active_goal_ = goal;
    active_cancellation_ = cancellation;
    active_progress_ = progress;
    lock.unlock();

    goal.setAccepted("planning");
    const Plan::Response response = runPlan(sameFields<Plan::Request>(*goal.getGoal()), cancellation, progress);
    const PlanResult result = sameFields<PlanResult>(response);
    if (cancellation->cancelled() && cancellation->reason() == kCancelledByTheClient)
      goal.setCanceled(result, response.message);
    else if (response.success)
      goal.setSucceeded(result, response.message);
    else
      goal.setAborted(result, response.message);

    lock.lock();
    busy_ = false;
    active_goal_.reset();
    active_cancellation_.reset();
    active_progress_.reset();
    state_changed_.notify_all();
  }
}

void PlannerServices::publishFeedback(const ros::WallTimerEvent&)
{
  std::vector<std::pair<GoalHandle, PlanFeedback>> feedback;
  {
    const std::lock_guard<std::mutex> lock(state_mutex_);
    if (active_goal_ && active_progress_)
    {
      const core::PlanProgress::Snapshot progress = active_progress_->snapshot();
      PlanFeedback f;
      f.state = "planning";
      f.elapsed = progress.elapsed;
      f.tree_states = progress.tree_states;
      f.best_goal_distance = std::isfinite(progress.best_goal_distance) ? progress.best_goal_distance : -1.0;
      f.manipulation_step = progress.manipulation_step;
      feedback.emplace_back(*active_goal_, f);
    }
    uint32_t ahead = busy_ ? 1 : 0;
    for (const auto& goal : queued_goals_)
    {
      PlanFeedback f;
      f.state = "queued";
      f.goals_ahead = ahead++;
      f.best_goal_distance = -1.0;
      feedback.emplace_back(goal, f);
    }
  }
  for (auto& [goal, f] : feedback)  // outside state_mutex_: the action server takes its own lock
    goal.publishFeedback(f);
}

core::PlanResult PlannerServices::watchingTheReasoner(core::PlanCancellation& cancellation,
                                                      const std::function<core::PlanResult()>& plan)
{
  std::mutex mutex;
  std::condition_variable wake;
  bool finished = false;
  std::thread watcher([&] {
    std::unique_lock<std::mutex> lock(mutex);
    while (!wake.wait_for(lock, std::chrono::duration<double>(reasoner_check_period_), [&] { return finished; }))
    {
      lock.unlock();
      const bool reachable = reasoner_->reachable();
      lock.lock();
      if (!reachable && !finished)
      {
        cancellation.cancel("the reasoner " + reasoner_->node() + " is gone (its services refuse connections)");
        return;
      }
    }
  });
  // however plan() ends, the watcher is told and joined
  struct StopWatcher
  {
    std::mutex& mutex;
    std::condition_variable& wake;
    bool& finished;
    std::thread& watcher;
    ~StopWatcher()
    {
      {
        const std::lock_guard<std::mutex> lock(mutex);
        finished = true;
      }
      wake.notify_all();
      watcher.join();
    }
  } stop{mutex, wake, finished, watcher};
  return plan();
}

void PlannerServices::publishPlan(const core::Scene& s, const core::PlanResult& result)
{
  visualization_->showScene(s, result);
  shown_scene_ = &s;
  visualization_->showPlan(s, result);
}

void PlannerServices::stop(const std::string& reason)
{
  // the signal thread and the main thread may both stop the node: the second waits for the first
  const std::lock_guard<std::mutex> one_stop_at_a_time(stop_mutex_);
  std::deque<GoalHandle> queued;
  {
    std::unique_lock<std::mutex> lock(state_mutex_);
    if (stop_reason_.empty())
      stop_reason_ = reason;
    if (active_cancellation_)
      active_cancellation_->cancel(stop_reason_);
    queued.swap(queued_goals_);
    state_changed_.notify_all();
    state_changed_.wait(lock, [&] { return !busy_; });  // the pending request has been answered
  }
  for (auto& goal : queued)  // outside state_mutex_: the action server takes its own lock
  {
    PlanResult result;
    result.message = reason;
    goal.setCanceled(result, reason);
  }
  if (worker_.joinable())
    worker_.join();
  feedback_timer_.stop();
}

PlannerServices::~PlannerServices()
{
  stop("the planner is shutting down");
}

void PlannerServices::fillResponse(const core::Scene& s, const core::PlanResult& result, bool return_tree,
                                   Plan::Response& res) const
{
  res.success = result.success;
  res.exact = result.exact;
  res.message = result.message;
  res.infeasible = result.infeasible;
  res.seed = result.seed;
  res.planning_time = result.planning_time;
  res.tree_states = result.tree_states;
  res.reasoner_queries = static_cast<uint32_t>(result.knowledge.reasoner_queries);
  res.cache_hits = static_cast<uint32_t>(result.knowledge.cache_hits);
  if (result.attempted)
    res.robot = s.bodies[result.robot].name;
  for (const auto& b : s.bodies)
    res.bodies.push_back(planBody(b));
  res.goal_x = s.goal_x;
  res.goal_y = s.goal_y;
  res.goal_radius = result.goal_radius;
  for (const auto& r : result.start_regions)
  {
    PlanRegion m;
    m.object = r.object;
    m.element = r.element;
    m.cx = r.world.cx;
    m.cy = r.world.cy;
    m.yaw = r.world.yaw;
    m.hx = r.world.hx;
    m.hy = r.world.hy;
    m.valid = r.valid;
    res.regions.push_back(m);
  }
  for (const auto& s : result.steps)
  {
    ManipulationStep m;
    m.body = s.body;
    m.element = s.element;
    m.action = s.action;
    m.t_start = s.t_start;
    m.t_end = s.t_end;
    m.displacement = s.displacement;
    m.reason = s.reason;
    res.steps.push_back(m);
  }
  if (return_tree)
    for (const auto& [from, to] : result.tree)
    {
      res.tree_edges.push_back(point(from));
      res.tree_edges.push_back(point(to));
    }
  if (result.trajectory.empty())
    return;
  const size_t robot = result.robot;
  res.robot_path = pathOf(result, robot, visualization_->fixedFrame());
  robot_path_pub_.publish(res.robot_path);
  for (size_t i = 0; i < s.bodies.size(); ++i)
    if (i != robot && core::bodyMoved(result, i))
    {
      res.body_names.push_back(s.bodies[i].name);
      res.body_paths.push_back(pathOf(result, i, visualization_->fixedFrame()));
    }
}

}  // namespace ontological_planner
