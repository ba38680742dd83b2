<!-- libsrp on a ROS 1 robot (docs/ros.md). With sim:=true the simulated robot stands in for the
     Fetch (its action servers, joint_states and head camera); without it the nodes talk to the
     robot's own head_camera, arm_controller and gripper_controller (srp_sim.launch starts the
     simulated robot alone). The build makes the ROS
     package `srp` in build/ros_package:
       ROS_PACKAGE_PATH=$PWD/build/ros_package roslaunch srp srp.launch sim:=true -->
<launch>
  <arg name="data" default="$(find srp)/data" doc="the project's data/ folder (robots/, tray_init.json)"/>
  <arg name="sim" default="false"/>
  <arg name="scene" default="$(arg data)/tray_init.json" doc="the simulated robot's true start"/>
  <arg name="catalog" default="tableware"/>
  <arg name="detector" default="topic" doc="topic (head_camera/detections) or linemod"/>
  <arg name="mode" default="6dof"/>
  <arg name="seed" default="1"/>
  <arg name="perception" default="true" doc="run srp_perception_node on every camera frame too"/>

  <include if="$(arg sim)" file="$(find srp)/launch/srp_sim.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="catalog" value="$(arg catalog)"/>
  </include>

  <node if="$(arg perception)" name="srp_perception" pkg="srp" type="srp_perception_node" ns="head_camera" output="screen">
    <param name="catalog" value="$(arg catalog)"/>
    <param name="detector" value="$(arg detector)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>

  <node name="srp_task" pkg="srp" type="srp_task_node" output="screen">
    <remap from="depth_registered/image_raw" to="head_camera/depth_registered/image_raw"/>
    <remap from="rgb/camera_info" to="head_camera/rgb/camera_info"/>
    <remap from="detections" to="head_camera/detections"/>
    <param name="robot" value="$(arg data)/robots/fetch_like.robot.json"/>
    <param name="catalog" value="$(arg catalog)"/>
    <param name="detector" value="$(arg detector)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
