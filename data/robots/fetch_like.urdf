<?xml version="1.0"?>
<!-- A Fetch-like mobile manipulator written for libsrp from Fetch Robotics' published kinematic
     figures (joint origins, axes, limits and speeds of the Fetch arm, torso and head). Geometry is
     primitives only: the base as a cylinder, the torso and head as boxes, the arm links as
     cylinders along their x axes, a box palm and two box fingers. Not Fetch's meshes, and not
     its exact shapes: a stand-in that is reachable and collision-checked the same way.
     Units: metres, radians, m/s and rad/s. The gripper's fingers open 0..0.05 m each
     (opening 0..0.10 m between the pads). -->
<robot name="fetch_like">
  <link name="base_link">
    <collision><origin xyz="0 0 0.18"/><geometry><cylinder radius="0.28" length="0.36"/></geometry></collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/><child link="torso_lift_link"/>
    <origin xyz="-0.086875 0 0.37743"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.38615" effort="450" velocity="0.1"/>
  </joint>
  <link name="torso_lift_link">
    <collision><origin xyz="-0.02 0 0.0"/><geometry><box size="0.2 0.3 0.64"/></geometry></collision>
  </link>

  <!-- head: pan/tilt with an RGB-D camera (optical frame: z forward, x right, y down) -->
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="head_pan_link"/>
    <origin xyz="0.053125 0 0.603001417713939"/><axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="0.32" velocity="1.57"/>
  </joint>
  <link name="head_pan_link">
    <collision><origin xyz="0.03 0 0.05"/><geometry><box size="0.2 0.28 0.1"/></geometry></collision>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/><child link="head_tilt_link"/>
    <origin xyz="0.14253 0 0.057999"/><axis xyz="0 1 0"/>
    <limit lower="-0.76" upper="1.45" effort="0.68" velocity="1.57"/>
  </joint>
  <link name="head_tilt_link">
    <collision><origin xyz="0.0 0 0.02"/><geometry><box size="0.1 0.26 0.07"/></geometry></collision>
  </link>
  <joint name="head_camera_joint" type="fixed">
    <parent link="head_tilt_link"/><child link="head_camera_link"/>
    <origin xyz="0.055 0 0.0225"/>
  </joint>
  <link name="head_camera_link"/>
  <joint name="head_camera_rgb_joint" type="fixed">
    <parent link="head_camera_link"/><child link="head_camera_rgb_frame"/>
    <origin xyz="0 0.02 0"/>
  </joint>
  <link name="head_camera_rgb_frame"/>
  <joint name="head_camera_rgb_optical_joint" type="fixed">
    <parent link="head_camera_rgb_frame"/><child link="head_camera_rgb_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267949 0 -1.5707963267949"/>
  </joint>
  <link name="head_camera_rgb_optical_frame"/>

  <!-- the 7-DoF arm -->
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="shoulder_pan_link"/>
    <origin xyz="0.119525 0 0.34858"/><axis xyz="0 0 1"/>
    <limit lower="-1.6056" upper="1.6056" effort="33.82" velocity="1.256"/>
  </joint>
  <link name="shoulder_pan_link">
    <collision><origin xyz="0.06 0 0.03"/><geometry><cylinder radius="0.065" length="0.12"/></geometry></collision>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_pan_link"/><child link="shoulder_lift_link"/>
    <origin xyz="0.117 0 0.06"/><axis xyz="0 1 0"/>
    <limit lower="-1.221" upper="1.518" effort="131.76" velocity="1.454"/>
  </joint>
  <link name="shoulder_lift_link">
    <collision><origin xyz="0.11 0 0" rpy="0 1.5707963267949 0"/><geometry><cylinder radius="0.055" length="0.2"/></geometry></collision>
  </link>
  <joint name="upperarm_roll_joint" type="continuous">
    <parent link="shoulder_lift_link"/><child link="upperarm_roll_link"/>
    <origin xyz="0.219 0 0"/><axis xyz="1 0 0"/>
    <limit effort="76.94" velocity="1.571"/>
  </joint>
  <link name="upperarm_roll_link">
    <collision><origin xyz="0.066 0 0" rpy="0 1.5707963267949 0"/><geometry><cylinder radius="0.05" length="0.12"/></geometry></collision>
  </link>
  <joint name="elbow_flex_joint" type="revolute">
    <parent link="upperarm_roll_link"/><child link="elbow_flex_link"/>
    <origin xyz="0.133 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.251" upper="2.251" effort="66.18" velocity="1.521"/>
  </joint>
  <link name="elbow_flex_link">
    <collision><origin xyz="0.1 0 0" rpy="0 1.5707963267949 0"/><geometry><cylinder radius="0.05" length="0.18"/></geometry></collision>
  </link>
  <joint name="forearm_roll_joint" type="continuous">
    <parent link="elbow_flex_link"/><child link="forearm_roll_link"/>
    <origin xyz="0.197 0 0"/><axis xyz="1 0 0"/>
    <limit effort="29.35" velocity="1.571"/>
  </joint>
  <link name="forearm_roll_link">
    <collision><origin xyz="0.062 0 0" rpy="0 1.5707963267949 0"/><geometry><cylinder radius="0.045" length="0.11"/></geometry></collision>
  </link>
  <joint name="wrist_flex_joint" type="revolute">
    <parent link="forearm_roll_link"/><child link="wrist_flex_link"/>
    <origin xyz="0.1245 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.16" upper="2.16" effort="25.7" velocity="2.268"/>
  </joint>
  <link name="wrist_flex_link">
    <collision><origin xyz="0.07 0 0" rpy="0 1.5707963267949 0"/><geometry><cylinder radius="0.045" length="0.12"/></geometry></collision>
  </link>
  <joint name="wrist_roll_joint" type="continuous">
    <parent link="wrist_flex_link"/><child link="wrist_roll_link"/>
    <origin xyz="0.1385 0 0"/><axis xyz="1 0 0"/>
    <limit effort="7.36" velocity="2.268"/>
  </joint>
  <link name="wrist_roll_link">
    <collision><origin xyz="0.035 0 0" rpy="0 1.5707963267949 0"/><geometry><cylinder radius="0.045" length="0.06"/></geometry></collision>
  </link>

  <!-- parallel gripper: gripper_link's origin is the tool centre point between the finger pads -->
  <joint name="gripper_axis" type="fixed">
    <parent link="wrist_roll_link"/><child link="gripper_link"/>
    <origin xyz="0.16645 0 0"/>
  </joint>
  <link name="gripper_link">
    <collision><origin xyz="-0.065 0 0"/><geometry><box size="0.06 0.13 0.06"/></geometry></collision>
  </link>
  <joint name="r_gripper_finger_joint" type="prismatic">
    <parent link="gripper_link"/><child link="r_gripper_finger_link"/>
    <origin xyz="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.05" effort="60" velocity="0.05"/>
  </joint>
  <link name="r_gripper_finger_link">
    <collision><origin xyz="-0.01 0.006 0"/><geometry><box size="0.04 0.012 0.025"/></geometry></collision>
  </link>
  <joint name="l_gripper_finger_joint" type="prismatic">
    <parent link="gripper_link"/><child link="l_gripper_finger_link"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.05" effort="60" velocity="0.05"/>
  </joint>
  <link name="l_gripper_finger_link">
    <collision><origin xyz="-0.01 -0.006 0"/><geometry><box size="0.04 0.012 0.025"/></geometry></collision>
  </link>
</robot>
