#ifndef ONTOLOGICAL_PLANNER_PLAN_VISUALIZATION_H
#define ONTOLOGICAL_PLANNER_PLAN_VISUALIZATION_H

#include "ontological_planner/motion_planner.h"

#include <geometry_msgs/Quaternion.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <mutex>
#include <string>
#include <vector>

namespace ontological_planner
{
/** \brief The orientation of a rotation by yaw about z. */
geometry_msgs::Quaternion yawQuaternion(double yaw);

/**
 * \brief What rviz shows of the planner (config/demo.rviz), all topics latched:
 *
 *  - ~scene_markers: the world as it stands: each body (anchored grey, movable blue) with its name, the goal
 *    region, each manipulation region at its owner's pose, green while valid and red while not, with its
 *    name; with a gripper the grasp regions (valid at the start: green, else red), the start's place regions
 *    of the body to carry (violet cells) and the held body (magenta, "(held)") during the replay; and the
 *    manipulation step in words (during the replay: the explained step under way, "step 2/3:
 *    push 'car' from car_front - valid_region(...)", else where the guidance leads). Drawn as soon as a scene
 *    is loaded, then at every replay step.
 *  - ~plan_markers: the last plan's tree and the path of the robot and of every body it moved.
 *  - TF: a frame per body under the fixed frame; anchored bodies once on /tf_static, movable ones on /tf at
 *    load and at every replay step. Frame names carry the node's namespace (robot1/map, robot1/car) so that
 *    two planners share /tf.
 *
 * The replay runs the re-simulated solution in real time. Thread-safe.
 */
class PlanVisualization
{
public:
  /** frame_prefix: put before every frame name ("" or "robot1/"); fixed_frame: the scene's frame, unprefixed. */
  PlanVisualization(ros::NodeHandle& nh, const std::string& frame_prefix, const std::string& fixed_frame,
                    bool replay);

  /** \brief The frame of the scene, prefixed (the header of every path and marker). */
  const std::string& fixedFrame() const { return fixed_frame_; }
  /** \brief The scene at its start: bodies, goal and regions with their validity at the start (described). */
  void showScene(const core::Scene& scene, const core::PlanResult& described);
  /** \brief A plan: its tree and paths; a solution is replayed (scene markers and TF follow it). */
  void showPlan(const core::Scene& scene, const core::PlanResult& result);

private:
  /** The scene markers at one sample: poses of the bodies, validity of the regions, manipulation step, the held
   *  body (-1: none). */
  visualization_msgs::MarkerArray sceneMarkers(const core::Scene& scene, const core::PlanResult& plan,
                                               const std::vector<core::Pose2D>& poses,
                                               const std::vector<bool>& region_validity,
                                               const std::string& step, int held) const;
  visualization_msgs::MarkerArray planMarkers(const core::Scene& scene, const core::PlanResult& result) const;
  visualization_msgs::Marker marker(const std::string& ns, int id, int type) const;
  /** Anchored bodies on /tf_static (when the scene changes), movable ones at poses on /tf. */
  void publishFrames(const core::Scene& scene, const std::vector<core::Pose2D>& poses, bool anchored_too);
  void replayStep(const ros::TimerEvent&);

  ros::NodeHandle nh_;
  std::string frame_prefix_, fixed_frame_;
  bool replay_enabled_;
  ros::Publisher scene_markers_pub_, plan_markers_pub_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;

  std::mutex mutex_;
  ros::Timer replay_timer_;
  const core::Scene* replay_scene_{nullptr};  ///< scenes live as long as the node (PlannerServices keeps them)
  core::PlanResult replay_;
  size_t replay_index_{0};
};

}  // namespace ontological_planner

#endif
