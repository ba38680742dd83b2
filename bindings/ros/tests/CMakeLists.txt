# The ROS tests (docs/ros.md): message compatibility, then a real ROS graph (a rosmaster on a free
# port, the nodes as processes) driven by ros_graph_test.py.
add_executable(srp_ros_msgs_test srp_ros_msgs_test.cpp)
target_link_libraries(srp_ros_msgs_test PRIVATE srp_ros_messages PkgConfig::SRP_ROS)
add_test(NAME ros_msgs_md5 COMMAND srp_ros_msgs_test)
