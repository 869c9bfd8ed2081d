#include "ontological_planner/plan_visualization.h"

#include <geometry_msgs/TransformStamped.h>

#include <cmath>

namespace ontological_planner
{
geometry_msgs::Quaternion yawQuaternion(double yaw)
{
  geometry_msgs::Quaternion q;
  q.w = std::cos(yaw / 2);
  q.z = std::sin(yaw / 2);
  return q;
}

namespace
{
geometry_msgs::Point point(double x, double y, double z = 0.0)
{
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

std_msgs::ColorRGBA color(float r, float g, float b, float a)
{
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

const std_msgs::ColorRGBA kAnchored = color(0.5f, 0.5f, 0.5f, 1.0f), kMovable = color(0.2f, 0.4f, 0.9f, 1.0f),
                          kRobot = color(1.0f, 0.5f, 0.0f, 1.0f), kGoal = color(1.0f, 0.8f, 0.0f, 0.6f),
                          kValid = color(0.1f, 0.8f, 0.1f, 0.5f), kInvalid = color(0.9f, 0.1f, 0.1f, 0.5f),
                          kLabel = color(1.0f, 1.0f, 1.0f, 1.0f), kTree = color(0.3f, 0.3f, 0.3f, 0.8f),
                          kHeld = color(0.9f, 0.2f, 0.9f, 1.0f), kPlace = color(0.6f, 0.3f, 0.9f, 0.25f);
constexpr double kLabelHeight = 0.12, kStepHeight = 0.18;

/** What the replay says at sample: the explained manipulation under way, else where the guidance leads. */
std::string stepText(const core::PlanResult& plan, size_t sample)
{
  const double t = plan.times[sample];
  for (size_t s = 0; s < plan.steps.size(); ++s)
  {
    const auto& step = plan.steps[s];
    if (step.t_start <= t && t < step.t_end)
      return "step " + std::to_string(s + 1) + "/" + std::to_string(plan.steps.size()) + ": " + step.action + " '" +
             step.body + "'" + (step.element.empty() ? "" : " from " + step.element) + " - " + step.reason;
  }
  return plan.manipulation_steps[sample];
}

std::vector<core::Pose2D> startPoses(const core::Scene& scene)
{
  std::vector<core::Pose2D> poses;
  for (const auto& b : scene.bodies)
    poses.push_back({b.x, b.y, b.yaw});
  return poses;
}
}  // namespace

PlanVisualization::PlanVisualization(ros::NodeHandle& nh, const std::string& frame_prefix,
                                     const std::string& fixed_frame, bool replay)
  : nh_(nh), frame_prefix_(frame_prefix), fixed_frame_(frame_prefix + fixed_frame), replay_enabled_(replay)
{
  scene_markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("scene_markers", 1, true);
  plan_markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("plan_markers", 1, true);
}

visualization_msgs::Marker PlanVisualization::marker(const std::string& ns, int id, int type) const
{
  visualization_msgs::Marker m;
  m.header.frame_id = fixed_frame_;
  m.header.stamp = ros::Time::now();
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

visualization_msgs::MarkerArray PlanVisualization::sceneMarkers(const core::Scene& scene, const core::PlanResult& plan,
                                                                const std::vector<core::Pose2D>& poses,
                                                                const std::vector<bool>& region_validity,
                                                                const std::string& step, int held) const
{
  visualization_msgs::MarkerArray markers;
  auto clear = marker("", 0, visualization_msgs::Marker::CUBE);  // what an earlier scene drew goes
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  const auto label = [&](const std::string& ns, int id, const std::string& text, double x, double y, double z) {
    auto m = marker(ns, id, visualization_msgs::Marker::TEXT_VIEW_FACING);
    m.pose.position = point(x, y, z);
    m.scale.z = kLabelHeight;
    m.color = kLabel;
    m.text = text;
    markers.markers.push_back(m);
  };
  for (size_t i = 0; i < scene.bodies.size(); ++i)
  {
    const auto& b = scene.bodies[i];
    auto m = marker("bodies", static_cast<int>(i),
                    b.shape.type == core::Shape::Type::Sphere     ? visualization_msgs::Marker::SPHERE
                    : b.shape.type == core::Shape::Type::Cylinder ? visualization_msgs::Marker::CYLINDER
                                                                  : visualization_msgs::Marker::CUBE);
    double hx, hy, hz;
    b.shape.halfExtents(hx, hy, hz);
    m.scale.x = 2 * hx;
    m.scale.y = 2 * hy;
    m.scale.z = 2 * hz;
    m.pose.position = point(poses[i].x, poses[i].y, hz);
    m.pose.orientation = yawQuaternion(poses[i].yaw);
    const bool is_held = held == static_cast<int>(i);
    m.color = i == plan.robot ? kRobot : is_held ? kHeld : b.anchored ? kAnchored : kMovable;
    markers.markers.push_back(m);
    label("body_labels", static_cast<int>(i), is_held ? b.name + " (held)" : b.name, poses[i].x, poses[i].y,
          2 * hz + kLabelHeight);
  }
  auto goal = marker("goal_region", 0, visualization_msgs::Marker::CYLINDER);
  goal.pose.position = point(scene.goal_x, scene.goal_y, 0.01);
  goal.scale.x = goal.scale.y = 2 * plan.goal_radius;
  goal.scale.z = 0.02;
  goal.color = kGoal;
  markers.markers.push_back(goal);
  label("goal_label", 0, "goal", scene.goal_x, scene.goal_y, 0.05);
  // a flat box of a region at its owner's pose, at height z, green while valid, red while not; returns where it lies
  const auto region_box = [&](const std::string& ns, size_t r, const core::StartRegion& region, bool valid, double z) {
    const core::PlanarBox box = core::toWorld(poses[region.body], region.local);
    auto m = marker(ns, static_cast<int>(r), visualization_msgs::Marker::CUBE);
    m.pose.position = point(box.cx, box.cy, z);
    m.pose.orientation = yawQuaternion(box.yaw);
    m.scale.x = 2 * box.hx;
    m.scale.y = 2 * box.hy;
    m.scale.z = 0.01;
    m.color = valid ? kValid : kInvalid;
    markers.markers.push_back(m);
    return box;
  };
  for (size_t r = 0; r < plan.start_regions.size(); ++r)
  {
    const auto& region = plan.start_regions[r];
    const auto box = region_box("manipulation_regions", r, region, region_validity[r], 0.005);
    label("region_labels", static_cast<int>(r), region.element + (region_validity[r] ? "" : " (not valid)"), box.cx,
          box.cy, 0.04);
  }
  for (size_t r = 0; r < plan.start_grasp_regions.size(); ++r)  // drawn at their owners' poses, valid at the start
  {
    const auto& region = plan.start_grasp_regions[r];
    const auto box = region_box("grasp_regions", r, region, region.valid, 0.012);
    label("grasp_region_labels", static_cast<int>(r), "grasp " + region.element, box.cx, box.cy, 0.06);
  }
  if (!plan.start_place_regions.empty())  // one list: a body can have hundreds of free floor cells
  {
    auto cells = marker("place_regions", 0, visualization_msgs::Marker::CUBE_LIST);
    const core::PlanarBox& first = plan.start_place_regions.front();
    cells.scale.x = 2 * first.hx * 0.9;
    cells.scale.y = 2 * first.hy * 0.9;
    cells.scale.z = 0.003;
    cells.color = kPlace;
    for (const auto& cell : plan.start_place_regions)
      cells.points.push_back(point(cell.cx, cell.cy, 0.002));
    markers.markers.push_back(cells);
  }
  if (!step.empty())
  {
    auto m = marker("manipulation_step", 0, visualization_msgs::Marker::TEXT_VIEW_FACING);
    m.pose.position = point((scene.x_min + scene.x_max) / 2, scene.y_max + 2 * kStepHeight, 0.1);
    m.scale.z = kStepHeight;
    m.color = kLabel;
    m.text = step;
    markers.markers.push_back(m);
  }
  return markers;
}

visualization_msgs::MarkerArray PlanVisualization::planMarkers(const core::Scene& scene,
                                                               const core::PlanResult& result) const
{
  visualization_msgs::MarkerArray markers;
  auto clear = marker("", 0, visualization_msgs::Marker::CUBE);  // the last plan's tree and paths go
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  if (!result.tree.empty())
  {
    auto tree = marker("tree", 0, visualization_msgs::Marker::LINE_LIST);
    tree.scale.x = 0.01;
    tree.color = kTree;
    for (const auto& [from, to] : result.tree)
    {
      tree.points.push_back(point(from.x, from.y));
      tree.points.push_back(point(to.x, to.y));
    }
    markers.markers.push_back(tree);
  }
  if (result.trajectory.size() < 2)
    return markers;
  for (size_t i = 0; i < scene.bodies.size(); ++i)
    if (i == result.robot || core::bodyMoved(result, i))
    {
      auto path = marker("paths", static_cast<int>(i), visualization_msgs::Marker::LINE_STRIP);
      path.scale.x = i == result.robot ? 0.03 : 0.02;
      path.color = i == result.robot ? kRobot : kMovable;
      for (const auto& poses : result.trajectory)
        path.points.push_back(point(poses[i].x, poses[i].y, 0.02));
      markers.markers.push_back(path);
    }
  return markers;
}

void PlanVisualization::publishFrames(const core::Scene& scene, const std::vector<core::Pose2D>& poses,
                                      bool anchored_too)
{
  const ros::Time now = ros::Time::now();
  std::vector<geometry_msgs::TransformStamped> moving, anchored;
  for (size_t i = 0; i < scene.bodies.size(); ++i)
  {
    geometry_msgs::TransformStamped t;
    t.header.frame_id = fixed_frame_;
    t.header.stamp = now;
    t.child_frame_id = frame_prefix_ + scene.bodies[i].name;
    t.transform.translation.x = poses[i].x;
    t.transform.translation.y = poses[i].y;
    t.transform.rotation = yawQuaternion(poses[i].yaw);
    (scene.bodies[i].anchored ? anchored : moving).push_back(t);
  }
  if (anchored_too && !anchored.empty())
    static_tf_.sendTransform(anchored);
  if (!moving.empty())
    tf_.sendTransform(moving);
}

void PlanVisualization::showScene(const core::Scene& scene, const core::PlanResult& described)
{
  const std::lock_guard<std::mutex> lock(mutex_);
  replay_timer_.stop();
  replay_scene_ = nullptr;
  const auto poses = startPoses(scene);
  std::vector<bool> validity;
  for (const auto& region : described.start_regions)
    validity.push_back(region.valid);
  const std::string step = described.manipulation_steps.empty() ? "" : described.manipulation_steps.front();
  scene_markers_pub_.publish(sceneMarkers(scene, described, poses, validity, step, -1));
  publishFrames(scene, poses, true);
}

void PlanVisualization::showPlan(const core::Scene& scene, const core::PlanResult& result)
{
  plan_markers_pub_.publish(planMarkers(scene, result));
  if (!result.success || !replay_enabled_ || result.trajectory.empty())
    return;
  const std::lock_guard<std::mutex> lock(mutex_);
  replay_scene_ = &scene;
  replay_ = result;
  replay_index_ = 0;
  replay_timer_ = nh_.createTimer(ros::Duration(result.times.size() > 1 ? result.times[1] - result.times[0] : 0.05),
                                  &PlanVisualization::replayStep, this);
}

void PlanVisualization::replayStep(const ros::TimerEvent&)
{
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!replay_scene_ || replay_index_ >= replay_.trajectory.size())
  {
    replay_timer_.stop();
    return;
  }
  const size_t i = replay_index_++;
  const auto& poses = replay_.trajectory[i];
  publishFrames(*replay_scene_, poses, false);
  scene_markers_pub_.publish(
      sceneMarkers(*replay_scene_, replay_, poses, replay_.region_validity[i], stepText(replay_, i),
                   i < replay_.held.size() ? replay_.held[i] : -1));
}

}  // namespace ontological_planner
