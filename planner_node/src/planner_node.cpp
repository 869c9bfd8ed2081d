#include "ontological_planner/planner_services.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "planner");
  ros::NodeHandle private_nh("~");
  try
  {
    ontological_planner::PlannerServices services(private_nh);
    ROS_INFO("planner: ready");
    ros::AsyncSpinner spinner(2);  // replay and markers keep going while a plan is computed
    spinner.start();
    ros::waitForShutdown();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("planner: %s", e.what());
    return 1;
  }
  return 0;
}
