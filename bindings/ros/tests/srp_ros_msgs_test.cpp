// The generated control_msgs actions are wire-compatible with upstream control_msgs (1.5, the
// ROS 1 release a Fetch runs): same type names and MD5 sums, which roscpp and actionlib compare
// when a client connects to a server. The reference sums are those of the upstream definitions.
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <control_msgs/GripperCommandAction.h>

#include <cstdio>
#include <cstring>

namespace {

int failures = 0;

template <class M>
void expect(const char* type, const char* md5) {
  const char* got_type = ros::message_traits::datatype<M>();
  const char* got_md5 = ros::message_traits::md5sum<M>();
  if (std::strcmp(got_type, type) != 0 || std::strcmp(got_md5, md5) != 0) {
    std::printf("FAIL %s %s: got %s %s\n", type, md5, got_type, got_md5);
    ++failures;
  } else {
    std::printf("ok   %s %s\n", type, md5);
  }
}

}  // namespace

int main() {
  using namespace control_msgs;
  expect<FollowJointTrajectoryGoal>("control_msgs/FollowJointTrajectoryGoal", "69636787b6ecbde4d61d711979bc7ecb");
  expect<FollowJointTrajectoryActionGoal>("control_msgs/FollowJointTrajectoryActionGoal", "cff5c1d533bf2f82dd0138d57f4304bb");
  expect<FollowJointTrajectoryResult>("control_msgs/FollowJointTrajectoryResult", "493383b18409bfb604b4e26c676401d2");
  expect<FollowJointTrajectoryActionResult>("control_msgs/FollowJointTrajectoryActionResult", "c4fb3b000dc9da4fd99699380efcc5d9");
  expect<FollowJointTrajectoryFeedback>("control_msgs/FollowJointTrajectoryFeedback", "10817c60c2486ef6b33e97dcd87f4474");
  expect<FollowJointTrajectoryActionFeedback>("control_msgs/FollowJointTrajectoryActionFeedback", "d8920dc4eae9fc107e00999cce4be641");
  expect<GripperCommandActionGoal>("control_msgs/GripperCommandActionGoal", "aa581f648a35ed681db2ec0bf7a82bea");
  expect<GripperCommandActionResult>("control_msgs/GripperCommandActionResult", "143702cb2df0f163c5283cedc5efc6b6");
  return failures == 0 ? 0 : 1;
}
