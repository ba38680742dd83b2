# control_msgs/JointTolerance (ROS 1): how far one joint may be from its setpoint (radians or
# metres, per second, per second squared); 0 = the server's default, -1 = no limit.
string name
float64 position
float64 velocity
float64 acceleration
