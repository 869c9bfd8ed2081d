#include "ontological_planner/reasoner_services.h"
#include "ontological_planner/termination_signals.h"

#include <ros/callback_queue.h>

int main(int argc, char** argv)
{
  // First, before any thread exists: SIGINT/SIGTERM go to the signal thread only.
  ontological_planner::TerminationSignals signals;
  auto& prolog = ontological_planner::core::PrologEngine::instance();
  ros::init(argc, argv, "reasoner", ros::init_options::NoSigintHandler);
  ros::NodeHandle private_nh("~");
  try
  {
    ontological_planner::ReasonerServices services(private_nh);
    // a query in progress is stopped at once and its request answered with "the reasoner is shutting down"
    signals.onSignal([&prolog](int) {
      try
      {
        prolog.stopQueries();
      }
      catch (const ontological_planner::core::ReasonerError& e)
      {
        ROS_ERROR("reasoner: could not stop the query in progress: %s", e.what());
      }
    });
    ROS_INFO("reasoner: ready");
    while (ros::ok() && !signals.received())
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
    ROS_INFO("reasoner: signal %d, shutting down", signals.signal());
    services.finishAllQueries();
  }
  catch (const ontological_planner::core::ReasonerError& e)
  {
    ROS_FATAL("reasoner: %s", e.what());
    return 1;
  }
  signals.onSignal(nullptr);
  ros::shutdown();
  return 0;
}
