// The views a LINEMOD template set is rendered from, and the rendering of one view.
//
// View sampling (documented in srp_perceive.h, srp_detector_options):
//   - viewpoints: `view_points` directions on the whole sphere around the object (a Fibonacci
//     spiral: z_i = 1 - (2i + 1) / N, azimuth i * 137.5 deg), the camera looking at the centre of
//     the object's bounding box, its image "up" as close to the object's +z as the direction allows;
//   - in-plane rotations: `in_plane_steps` rolls about the optical axis, 360 / steps degrees apart;
//   - distances: `num_distances` camera-to-centre distances spaced geometrically over
//     [min_distance, max_distance] metres (one: their geometric mean).
// Each view is rendered with the detector's camera intrinsics, the object's centre on the optical
// axis, into a crop around its projection (the crop's pixels are the full camera's, so a template
// has the size the object would have at that distance).
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/pose.hpp"
#include "io/image_io.hpp"

#include <vector>

namespace srp {

struct ObjectModel;

struct ViewSampling {
  int view_points = 30;
  int in_plane_steps = 8;
  double min_distance = 0.6, max_distance = 1.6;  // metres
  int num_distances = 3;
};

// camera_from_object rotations and distances of every view, in a fixed order (distance, then
// viewpoint, then roll).
struct View {
  Eigen::Matrix3d camera_from_object = Eigen::Matrix3d::Identity();
  double distance = 1.0;  // metres from the camera to the object's bounding-box centre
};
std::vector<View> sample_views(const ViewSampling& sampling);

// One rendered view: shaded colour (RGB), depth in millimetres (0 = nothing), the object mask
// (255 on the object), all of the crop's size; `crop_x`, `crop_y` place the crop in the full image.
struct RenderedView {
  RgbImage color;
  std::vector<uint16_t> depth_mm;
  std::vector<uint8_t> mask;
  int width = 0, height = 0;
  int crop_x = 0, crop_y = 0;
  int mask_pixels = 0;
  int box_x = 0, box_y = 0, box_w = 0, box_h = 0;  // the mask's bounding box, crop pixels
};
RenderedView render_view(const ObjectModel& object, const Camera& camera, const View& view);

}  // namespace srp
