#ifndef ONTOLOGICAL_PLANNER_REASONER_SERVICES_H
#define ONTOLOGICAL_PLANNER_REASONER_SERVICES_H

#include "ontological_planner/prolog_reasoner.h"

#include <ontological_planner/ActionType.h>
#include <ontological_planner/DetermineGoalRegion.h>
#include <ontological_planner/LoadScene.h>
#include <ontological_planner/GraspRegions.h>
#include <ontological_planner/ManipulationRegions.h>
#include <ontological_planner/PlaceRegions.h>
#include <ontological_planner/ObjectClassification.h>
#include <ontological_planner/PrologFinish.h>
#include <ontological_planner/PrologNextSolution.h>
#include <ontological_planner/PrologQuery.h>
#include <ontological_planner/TaskKnowledge.h>
#include <ontological_planner/UpdateWorld.h>
#include <ontological_planner/ValidRegion.h>
#include <ontological_planner/EffectiveClass.h>
#include <ontological_planner/GoalInfeasible.h>
#include <ontological_planner/ClearingPlan.h>
#include <ros/ros.h>

#include <memory>
#include <vector>

namespace ontological_planner
{
/**
 * \brief ROS face of the reasoner: json_prolog-compatible generic services and one typed
 * service per predicate, all translated to PrologReasoner and the query server module.
 *
 * Parameters (private): ~module_dir, ~tbox_files, ~scene (a scene.yaml: its OWL individuals and initial world
 * are loaded at start, so the predicates answer at once), and one per option of the query server
 * (query_server.pl's option_default/3 holds their names and defaults: ~query_time_limit, ~idle_timeout,
 * ~max_open_queries, ~max_solutions, ~max_query_memory, ~max_query_length).
 */
class ReasonerServices
{
public:
  /** \brief Loads modules and ontologies and advertises the services; throws ReasonerError. */
  explicit ReasonerServices(ros::NodeHandle& private_nh);

  /** \brief Finishes every open query (frees their engines), as ~finish with id '*'. */
  void finishAllQueries();

private:
  bool query(PrologQuery::Request& req, PrologQuery::Response& res);
  bool nextSolution(PrologNextSolution::Request& req, PrologNextSolution::Response& res);
  bool finish(PrologFinish::Request& req, PrologFinish::Response& res);
  bool objectClassification(ObjectClassification::Request& req, ObjectClassification::Response& res);
  bool actionType(ActionType::Request& req, ActionType::Response& res);
  bool determineGoalRegion(DetermineGoalRegion::Request& req, DetermineGoalRegion::Response& res);
  bool validRegion(ValidRegion::Request& req, ValidRegion::Response& res);
  bool effectiveClass(EffectiveClass::Request& req, EffectiveClass::Response& res);
  bool goalInfeasible(GoalInfeasible::Request& req, GoalInfeasible::Response& res);
  bool clearingPlan(ClearingPlan::Request& req, ClearingPlan::Response& res);
  bool manipulationRegions(ManipulationRegions::Request& req, ManipulationRegions::Response& res);
  bool taskKnowledge(TaskKnowledge::Request& req, TaskKnowledge::Response& res);
  bool graspRegions(GraspRegions::Request& req, GraspRegions::Response& res);
  bool placeRegions(PlaceRegions::Request& req, PlaceRegions::Response& res);
  bool updateWorld(UpdateWorld::Request& req, UpdateWorld::Response& res);
  bool loadScene(LoadScene::Request& req, LoadScene::Response& res);
  void reapIdleQueries(const ros::TimerEvent&);
  /** Loads a scene.yaml's OWL individuals and its initial world; throws ReasonerError naming the file. */
  void loadSceneWithWorld(const std::string& scene_file);
  /** Passes every ~parameter named like a query server option to it; throws ReasonerError on a bad value. */
  void configureQueryServer(ros::NodeHandle& nh);
  static double queryServerOption(const std::string& key);

  std::unique_ptr<core::PrologReasoner> reasoner_;
  std::vector<ros::ServiceServer> services_;
  ros::Timer reaper_;
};

}  // namespace ontological_planner

#endif
