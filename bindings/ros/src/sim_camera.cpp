#include "sim_camera.hpp"

#include "frame_conversion.hpp"
#include "scene_messages.hpp"
#include "srp_handles.hpp"

#include <srp_msgs/DetectionArray.h>

#include <algorithm>
#include <vector>

namespace srp_ros {

namespace {

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1, count = 0;
};

}  // namespace

SimCamera::SimCamera(ros::NodeHandle& nh, ros::NodeHandle& pnh, const srp_catalog* catalog) : catalog_(catalog) {
  pnh.param<std::string>("camera_frame", camera_frame_, "head_camera_rgb_optical_frame");
  pnh.param<std::string>("table_frame", table_frame_, "table");
  depth_ = nh.advertise<sensor_msgs::Image>("head_camera/depth_registered/image_raw", 2);
  rgb_ = nh.advertise<sensor_msgs::Image>("head_camera/rgb/image_raw", 2);
  info_ = nh.advertise<sensor_msgs::CameraInfo>("head_camera/rgb/camera_info", 2);
  detections_ = nh.advertise<srp_msgs::DetectionArray>("head_camera/detections", 2);
}

void SimCamera::publish(const srp_frame& frame, const srp_scene* truth, const ros::Time& stamp) {
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = camera_frame_;
  const srp_intrinsics& k = frame.intrinsics;
  const size_t pixels = size_t(k.width) * size_t(k.height);
  int32_t n = 0;
  check(srp_scene_count(truth, &n), "srp_scene_count");
  std::vector<srp_placement> placements(static_cast<size_t>(n));
  for (int32_t i = 0; i < n; ++i) {
    srp_object_pose o{};
    check(srp_scene_get(truth, i, &o), "srp_scene_get");
    placements[size_t(i)] = {o.object_id, o.camera_from_object};
  }
  std::vector<int32_t> labels(pixels);
  srp_render_output out{};
  out.labels = labels.data();
  out.labels_capacity = labels.size();
  check(srp_render(catalog_, &k, placements.data(), placements.size(), nullptr, &out), "srp_render");

  sensor_msgs::Image rgb;
  rgb.header = header;
  rgb.width = uint32_t(k.width);
  rgb.height = uint32_t(k.height);
  rgb.encoding = "rgb8";
  rgb.step = rgb.width * 3;
  rgb.data.assign(pixels * 3, 128);
  std::vector<Box> boxes(static_cast<size_t>(n));
  for (size_t p = 0; p < pixels; ++p) {
    const int32_t l = labels[p];
    if (l < 0) continue;
    const int id = placements[size_t(l)].object_id;
    rgb.data[3 * p] = uint8_t(60 + (id * 97) % 190);
    rgb.data[3 * p + 1] = uint8_t(60 + (id * 57) % 190);
    rgb.data[3 * p + 2] = uint8_t(60 + (id * 29) % 190);
    Box& b = boxes[size_t(l)];
    const int x = int(p % size_t(k.width)), y = int(p / size_t(k.width));
    b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y), ++b.count;
  }
  srp_msgs::DetectionArray detections;
  detections.header = header;
  for (int32_t i = 0; i < n; ++i) {
    const Box& b = boxes[size_t(i)];
    if (b.count < 40) continue;
    srp_msgs::Detection d;
    d.x = b.x0;
    d.y = b.y0;
    d.width = b.x1 - b.x0 + 1;
    d.height = b.y1 - b.y0 + 1;
    d.label = placements[size_t(i)].object_id;
    // Larger objects first: supporters are estimated before what stands on them.
    d.score = 0.5 + 0.5 * double(b.count) / double(pixels);
    detections.detections.push_back(d);
  }
  if (frame.has_camera_from_table) {
    geometry_msgs::TransformStamped t;
    t.header = header;
    t.child_frame_id = table_frame_;
    t.transform = transform_msg(frame.camera_from_table);
    tf_.sendTransform(t);
  }
  info_.publish(camera_info_of(k, header));
  rgb_.publish(rgb);
  detections_.publish(detections);
  depth_.publish(depth_image_of(frame.depth, header));
}

}  // namespace srp_ros
