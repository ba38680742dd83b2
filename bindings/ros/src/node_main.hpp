// main() of a node: ros::init, the node object on the global and private handles, then spinning
// (threads 0: ros::spin on the main thread; else an AsyncSpinner of that many). A failure to set
// up is ROS_FATAL and exit status 1.
#pragma once

#include <ros/ros.h>

#include <exception>

namespace srp_ros {

template <class Node>
int run_node(int argc, char** argv, const char* name, int spin_threads) {
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try {
    Node node(nh, pnh);
    if (spin_threads == 0) {
      ros::spin();
    } else {
      ros::AsyncSpinner spinner(static_cast<uint32_t>(spin_threads));
      spinner.start();
      ros::waitForShutdown();
    }
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", name, e.what());
    return 1;
  }
  return 0;
}

}  // namespace srp_ros
