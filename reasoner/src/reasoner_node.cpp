#include "ontological_planner/reasoner_services.h"

int main(int argc, char** argv)
{
  // Prolog first, so that ROS (initialised next) owns SIGINT.
  ontological_planner::core::PrologEngine::instance();
  ros::init(argc, argv, "reasoner");
  ros::NodeHandle private_nh("~");
  try
  {
    ontological_planner::ReasonerServices services(private_nh);
    ROS_INFO("reasoner: ready");
    ros::spin();
  }
  catch (const ontological_planner::core::ReasonerError& e)
  {
    ROS_FATAL("reasoner: %s", e.what());
    return 1;
  }
  return 0;
}
