# control_msgs/GripperCommand (ROS 1): a gap in metres and an effort limit in newtons.
float64 position
float64 max_effort
