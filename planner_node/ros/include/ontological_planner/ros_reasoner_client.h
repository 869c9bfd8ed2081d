#ifndef ONTOLOGICAL_PLANNER_ROS_REASONER_CLIENT_H
#define ONTOLOGICAL_PLANNER_ROS_REASONER_CLIENT_H

#include "ontological_planner/reasoner.h"

#include <ontological_planner/UpdateWorld.h>
#include <ros/ros.h>

#include <string>

namespace ontological_planner
{
/** \brief The ~update_world request that tells a reasoner world. */
UpdateWorld::Request updateWorldRequest(const core::WorldFacts& world);

/**
 * \brief core::Reasoner over ROS: the typed services of a reasoner node.
 *
 * A call that fails (node gone) throws core::ReasonerError.
 */
class RosReasonerClient : public core::Reasoner
{
public:
  /** \brief Waits up to wait_timeout for the node's services; throws core::ReasonerError naming the node. */
  RosReasonerClient(ros::NodeHandle& nh, const std::string& reasoner_node, double wait_timeout);

  void loadScene(const std::string& owl_file) override;
  void updateWorld(const core::WorldFacts& world) override;
  std::vector<core::ObjectClass> objectClassification() override;
  std::vector<core::ObjectAction> actionTypes() override;
  std::vector<core::ManipulationRegion> manipulationRegions() override;
  std::vector<core::ManipulationRegion> graspRegions() override;
  std::vector<core::PlaceRegion> placeRegionsOf(const std::string& object) override;
  std::vector<std::string> goalOccupants() override;
  std::vector<core::RegionValidity> validRegions() override { return validRegionsOf(""); }
  std::vector<core::RegionValidity> validRegionsOf(const std::string& object) override;
  core::TaskKnowledge taskKnowledge() override;
  std::vector<core::EffectiveClass> effectiveClassOf(const std::string& object) override;
  std::vector<core::GoalInfeasibility> goalInfeasibility() override;
  std::vector<core::ClearingStep> clearingPlan() override;

  /**
   * \brief Whether the reasoner node still accepts connections (asks the master, then connects to one of
   * its services: a killed node is still registered but refuses the connection). Thread-safe.
   */
  bool reachable() const;

  /** \brief The reasoner node's resolved name. */
  const std::string& node() const { return node_; }

private:
  template <typename Srv>
  typename Srv::Response call(const std::string& service, Srv srv);

  ros::NodeHandle nh_;
  std::string node_;
};

}  // namespace ontological_planner

#endif
