<!-- The simulated robot alone (docs/ros.md): start it on the goal, let srp_task_node remember it,
     then restart it on the start scene and set the table.
       ROS_PACKAGE_PATH=$PWD/build/ros_package roslaunch srp srp_sim.launch scene:=$PWD/data/tray_goal.json -->
<launch>
  <arg name="data" default="$(find srp)/data"/>
  <arg name="scene" default="$(arg data)/tray_init.json" doc="the true scene (scene JSON with a table frame)"/>
  <arg name="catalog" default="tableware"/>
  <arg name="stall_goal" default="-1" doc="this arm goal is accepted and never finished (a dead controller)"/>
  <arg name="abort_goal" default="-1" doc="this arm goal is aborted at once"/>
  <node name="srp_sim_robot" pkg="srp" type="srp_sim_robot_node" output="screen">
    <param name="robot" value="$(arg data)/robots/fetch_like.robot.json"/>
    <param name="scene" value="$(arg scene)"/>
    <param name="catalog" value="$(arg catalog)"/>
    <param name="stall_goal" value="$(arg stall_goal)"/>
    <param name="abort_goal" value="$(arg abort_goal)"/>
  </node>
</launch>
