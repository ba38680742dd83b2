// A libsrp scene as ROS messages: poses (camera frame), a mesh marker per object, a TF frame per
// object, and the relations of its scene graph ("on(bowl,plate)", "near(tray,mug)").
#pragma once

#include <srp/srp.h>

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

namespace srp_ros {

geometry_msgs::Pose pose_msg(const srp_pose& p);
geometry_msgs::Transform transform_msg(const srp_pose& p);
srp_pose pose_of(const geometry_msgs::Transform& t);

geometry_msgs::PoseArray pose_array_of(const srp_scene* scene, const std_msgs::Header& header);
// The first marker deletes the previous frame's (DELETEALL); then one MESH_RESOURCE marker per
// object (file:// the catalog's mesh, scaled to metres) in namespace `ns`.
visualization_msgs::MarkerArray markers_of(const srp_catalog* catalog, const srp_scene* scene,
                                           const std_msgs::Header& header, const std::string& ns);
// child frames "<prefix><name>_<k>", k counting objects of the same name in scene order.
std::vector<geometry_msgs::TransformStamped> transforms_of(const srp_catalog* catalog, const srp_scene* scene,
                                                           const std_msgs::Header& header, const std::string& prefix);
// The graph's support and proximity relations: "on(a,b)", "in(a,b)", "near(parent,child)".
std::vector<std::string> relations_of(const srp_scene_graph* graph);

}  // namespace srp_ros
