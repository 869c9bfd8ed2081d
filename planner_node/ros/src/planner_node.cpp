#include "ontological_planner/planner_services.h"
#include "ontological_planner/termination_signals.h"

int main(int argc, char** argv)
{
  // First, before any thread exists: SIGINT/SIGTERM go to the signal thread only.
  ontological_planner::TerminationSignals signals;
  signals.onSignal([](int) { ros::requestShutdown(); });  // until ~plan exists: e.g. while waiting for the reasoner
  ros::init(argc, argv, "planner", ros::init_options::NoSigintHandler);
  ros::NodeHandle private_nh("~");
  try
  {
    ontological_planner::PlannerServices services(private_nh);
    const std::string stopping = "the planner is shutting down";
    signals.onSignal([&services, &stopping](int) { services.stop(stopping); });
    ROS_INFO("planner: ready");
    ros::AsyncSpinner spinner(4);  // replay, markers, action goals and refusals keep going while a service call plans
    spinner.start();
    while (ros::ok() && !signals.received())
      ros::WallDuration(0.05).sleep();
    services.stop(stopping);              // the pending request, if any, has been answered
    ros::WallDuration(0.1).sleep();       // and its response written
    signals.onSignal(nullptr);
    spinner.stop();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("planner: %s", e.what());
    return 1;
  }
  ros::shutdown();
  return 0;
}
