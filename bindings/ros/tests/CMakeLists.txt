# The ROS tests (docs/ros.md): message compatibility, then a real ROS graph (a rosmaster on a free
# port, the nodes as processes) driven by ros_graph_test.py.
add_executable(srp_ros_msgs_test srp_ros_msgs_test.cpp)
target_link_libraries(srp_ros_msgs_test PRIVATE srp_ros_messages PkgConfig::SRP_ROS)
add_test(NAME ros_msgs_md5 COMMAND srp_ros_msgs_test)

# Each case starts its own rosmaster on a free port, so the cases may run in parallel.
set(SRP_ROS_GRAPH_TEST /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros_graph_test.py ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
add_test(NAME ros_perception_bag COMMAND ${SRP_ROS_GRAPH_TEST} perception ${SRP_SHARED_DATA})
set_tests_properties(ros_perception_bag PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME ros_tray_loop COMMAND ${SRP_ROS_GRAPH_TEST} tray)
add_test(NAME ros_tray_dead_controller COMMAND ${SRP_ROS_GRAPH_TEST} tray stall)
set_tests_properties(ros_tray_loop ros_tray_dead_controller PROPERTIES TIMEOUT 300)
# The launch file resolves in the build tree's ROS package: its nodes and the task node's camera.
add_test(NAME ros_launch_file COMMAND ${CMAKE_COMMAND} -E env ROS_PACKAGE_PATH=${CMAKE_BINARY_DIR}/ros_package
                                      ROS_HOME=${CMAKE_BINARY_DIR}/test-work/ros_launch_file
                                      roslaunch --args /srp_task srp srp.launch sim:=true)
set_tests_properties(ros_launch_file PROPERTIES PASS_REGULAR_EXPRESSION
  "srp/srp_task_node depth_registered/image_raw:=head_camera/depth_registered/image_raw")
