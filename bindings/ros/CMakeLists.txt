# The ROS 1 nodes (docs/ros.md): plain CMake against Debian's ROS 1 packages (roscpp 1.15), no
# catkin workspace. Everything here links libsrp through its C ABI only (include/srp/srp.h and the
# srp target); nothing reaches below it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SRP_ROS QUIET IMPORTED_TARGET roscpp actionlib tf2_ros message_filters)
if(NOT SRP_ROS_FOUND)
  message(FATAL_ERROR "SRP_BUILD_ROS=ON needs Debian's ROS 1 (libroscpp-dev, libactionlib-dev, libtf2-ros-dev, "
                      "libmessage-filters-dev, ...): run scripts/install-deps.sh --ros")
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/SrpRosMessages.cmake)

# control_msgs is not packaged in Debian: its FollowJointTrajectory and GripperCommand actions are
# generated here from the upstream definitions, under the same names (same MD5 sums, checked by
# srp_ros_msgs_test), so the nodes talk to a real robot's controllers.
srp_ros_messages(PACKAGE control_msgs DIR ${CMAKE_CURRENT_SOURCE_DIR}/msg/control_msgs
                 DEPENDS std_msgs actionlib_msgs trajectory_msgs geometry_msgs)
srp_ros_messages(PACKAGE srp_msgs DIR ${CMAKE_CURRENT_SOURCE_DIR}/msg/srp_msgs DEPENDS std_msgs PYTHON)

add_library(srp_ros_messages INTERFACE)
add_dependencies(srp_ros_messages srp_ros_msgs_control_msgs srp_ros_msgs_srp_msgs)
target_include_directories(srp_ros_messages SYSTEM INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/ros_include)

# The nodes' shared parts: C handles, frame conversion, perception, the controller.
add_library(srp_ros STATIC
  src/srp_handles.cpp src/frame_conversion.cpp src/perception.cpp src/scene_messages.cpp
  src/camera_input.cpp src/ros_controller.cpp src/sim_camera.cpp)
target_include_directories(srp_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(srp_ros PUBLIC srp srp_ros_messages PkgConfig::SRP_ROS)
target_compile_options(srp_ros PRIVATE ${SRP_WARNINGS})

foreach(node srp_perception_node srp_sim_robot_node srp_task_node)
  add_executable(${node} src/${node}.cpp)
  target_link_libraries(${node} PRIVATE srp_ros)
  target_compile_options(${node} PRIVATE ${SRP_WARNINGS})
  install(TARGETS ${node} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
install(FILES launch/srp.launch launch/srp_sim.launch DESTINATION ${CMAKE_INSTALL_DATADIR}/srp/ros)

if(SRP_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# The ROS package `srp` in the build tree, for roslaunch and rosrun (ROS_PACKAGE_PATH=
# build/ros_package): a package.xml, the launch file, and links to the nodes and to data/.
set(SRP_ROS_PACKAGE ${CMAKE_BINARY_DIR}/ros_package/srp)
file(MAKE_DIRECTORY ${SRP_ROS_PACKAGE}/launch)
file(CONFIGURE OUTPUT ${SRP_ROS_PACKAGE}/package.xml @ONLY CONTENT [=[
<?xml version="1.0"?>
<package format="2">
  <name>srp</name>
  <version>@PROJECT_VERSION@</version>
  <description>libsrp's ROS 1 nodes (perception, task, simulated robot)</description>
  <maintainer email="srp@localhost">libsrp</maintainer>
  <license>see LICENSE</license>
  <buildtool_depend>cmake</buildtool_depend>
</package>
]=])
foreach(link launch/srp.launch launch/srp_sim.launch)
  if(NOT EXISTS ${SRP_ROS_PACKAGE}/${link})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${link} ${SRP_ROS_PACKAGE}/${link} SYMBOLIC)
  endif()
endforeach()
if(NOT EXISTS ${SRP_ROS_PACKAGE}/data)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/data ${SRP_ROS_PACKAGE}/data SYMBOLIC)
endif()
foreach(node srp_perception_node srp_sim_robot_node srp_task_node)
  if(NOT EXISTS ${SRP_ROS_PACKAGE}/${node})
    file(CREATE_LINK ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${node} ${SRP_ROS_PACKAGE}/${node} SYMBOLIC)
  endif()
endforeach()
