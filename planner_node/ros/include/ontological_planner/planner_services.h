#ifndef ONTOLOGICAL_PLANNER_PLANNER_SERVICES_H
#define ONTOLOGICAL_PLANNER_PLANNER_SERVICES_H

#include "ontological_planner/motion_planner.h"
#include "ontological_planner/plan_visualization.h"
#include "ontological_planner/ros_reasoner_client.h"

#include <actionlib/server/action_server.h>
#include <ontological_planner/Plan.h>
#include <ontological_planner/PlanAction.h>
#include <ros/ros.h>

#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace ontological_planner
{
/**
 * \brief ROS face of the smart motion planner: the ~plan service and the ~plan action; what rviz shows of the
 * scenes and plans is PlanVisualization's (~scene_markers, ~plan_markers, TF) and ~robot_path's.
 *
 * Parameters (private): ~scenes_dir, ~default_scene (paper_room), ~reasoner (/reasoner),
 * ~reasoner_wait (20 s), ~reasoner_check_period (0.5 s), ~frame_id (map), ~frame_prefix (the node's namespace
 * and a slash, "" in the root namespace: robot1/map), ~replay (true), ~max_queued_goals (8), and one per field
 * of core::PlannerParameters, whose defaults hold when it is not set: ~goal_bias, ~heading_bias,
 * ~heading_spread, ~propagation_step, ~min_control_steps, ~max_control_steps, ~projection_cell,
 * ~threads, ~ompl_parameters (a dictionary of OMPL planner parameters by name). They are read at each request (so
 * `rosparam set` takes effect at the next plan), and a request's `parameters` override them.
 *
 * While a plan runs, the reasoner is checked every ~reasoner_check_period: a reasoner that is gone stops
 * the plan with that reason, in both modes.
 *
 * One plan at a time (the reasoner holds one world state). The action (ontological_planner/PlanAction: goal =
 * the service's request, result = its response) queues goals, up to ~max_queued_goals (8), in the order they
 * came; every goal, queued or planned, gets feedback every kFeedbackPeriod; a cancelled goal stops planning at
 * the planner's next iteration. A service call while another plan runs or goals wait is refused with a
 * message saying so (a service cannot say that it waits).
 */
class PlannerServices
{
public:
  /** \brief Connects to the reasoner and advertises ~plan; throws core::ReasonerError if it is not there. */
  explicit PlannerServices(ros::NodeHandle& private_nh);

  /**
   * \brief Stops the plan in progress (its request is answered with reason) and refuses new ones the same
   * way; returns once the pending request has been answered. Thread-safe.
   */
  void stop(const std::string& reason);
  ~PlannerServices();

  /** \brief How often goals of the action get feedback (s). */
  static constexpr double kFeedbackPeriod = 0.25;

private:
  using PlanActionServer = actionlib::ActionServer<PlanAction>;
  using GoalHandle = PlanActionServer::GoalHandle;

  /** The ~plan service: plans now, or refuses when the planner is busy. */
  bool plan(Plan::Request& req, Plan::Response& res);
  /** One plan: the request against its scene, watched by cancellation (and progress, if given). */
  Plan::Response runPlan(const Plan::Request& req, const std::shared_ptr<core::PlanCancellation>& cancellation,
                         const std::shared_ptr<core::PlanProgress>& progress);
  /** Action callbacks: a new goal is queued (or rejected); a cancelled one is stopped or taken off the queue. */
  void goalReceived(GoalHandle goal);
  void cancelRequested(GoalHandle goal);
  /** The worker thread: plans the queued goals one after the other. */
  void planQueuedGoals();
  /** Feedback to every goal of the action: the planned one's progress, the queued ones' places. */
  void publishFeedback(const ros::WallTimerEvent&);
  /** Why the planner cannot plan now (busy, shutting down), or nothing; under state_mutex_. */
  std::optional<std::string> busyReason() const;
  /** The defaults, over them the node's ~parameters read now, over those the request's; throws on a bad one. */
  core::PlannerParameters parametersFor(const Plan::Request& req) const;
  /** Runs plan while a thread checks the reasoner; cancels it when the reasoner is gone. */
  core::PlanResult watchingTheReasoner(core::PlanCancellation& cancellation,
                                       const std::function<core::PlanResult()>& plan);
  /** The scene as the plan (or describe) found it at the start, and the plan; drawn scenes are not drawn again. */
  void publishPlan(const core::Scene& scene, const core::PlanResult& result);
  /** Draws a scene at its start (MotionPlanner::describe) as soon as it is loaded; a failure is a warning. */
  void showScene(const std::string& name_or_file);
  /** A scene by folder name under ~scenes_dir or by the path of its scene.yaml; each is read once. */
  const core::Scene& scene(const std::string& name_or_file);
  void fillResponse(const core::Scene& scene, const core::PlanResult& result, bool return_tree,
                    Plan::Response& res) const;

  ros::NodeHandle nh_;
  std::string scenes_dir_, default_scene_;
  std::unique_ptr<RosReasonerClient> reasoner_;
  std::map<std::string, core::Scene> scenes_;
  const core::Scene* shown_scene_{nullptr};  ///< the scene rviz shows; only the planning thread touches it
  double reasoner_check_period_{0.5};
  int max_queued_goals_{8};

  mutable std::mutex state_mutex_;  ///< guards what follows, up to the worker
  std::condition_variable state_changed_;
  bool busy_{false};                                              ///< a plan runs (service or action)
  std::shared_ptr<core::PlanCancellation> active_cancellation_;   ///< of the plan in progress
  std::shared_ptr<core::PlanProgress> active_progress_;           ///< of the plan in progress
  std::optional<GoalHandle> active_goal_;                         ///< the goal planned now, if the plan is one
  std::deque<GoalHandle> queued_goals_;
  std::string stop_reason_;  ///< set by stop(): every plan is refused with it
  std::thread worker_;
  std::mutex stop_mutex_;  ///< stop() runs once at a time (it joins worker_)

  ros::ServiceServer plan_service_;
  std::unique_ptr<PlanActionServer> plan_action_;
  ros::WallTimer feedback_timer_;
  ros::Publisher robot_path_pub_;
  std::unique_ptr<PlanVisualization> visualization_;
};

}  // namespace ontological_planner

#endif
