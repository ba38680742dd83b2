// The procedural tableware set. Every mesh is built as a "loft": a chain of stations, each either
// a single point (a pole / cap centre) or a closed ring of the same number of points, joined by
// quads and fans. Rings come from a profile (r, z) revolved around z (circles) or offset around a
// rectangle (tray, box), so every mesh is closed by construction; walls of open vessels (bowl,
// tray, mug, cup) are real solids whose outer and inner surfaces meet at the rim, so back-face
// culling renders them correctly. Object frame: origin at the centre of the bottom face, z up.
#include "model/tableware.hpp"

#include "core/error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

namespace srp {

namespace {

constexpr double kPi = 3.14159265358979323846;
using Station = std::vector<Eigen::Vector3d>;  // 1 point = pole, else a ring

// Appends the closed surface through `stations` (first and last are poles) to `mesh`, then makes
// it face outward: a closed surface's signed volume is positive exactly when it does.
void add_loft(Mesh& mesh, const std::vector<Station>& stations) {
  const size_t first_triangle = mesh.triangles.size();
  std::vector<uint32_t> start;
  for (const Station& s : stations) {
    start.push_back(uint32_t(mesh.vertices.size()));
    for (const Eigen::Vector3d& p : s) mesh.vertices.push_back(p.cast<float>());
  }
  for (size_t k = 0; k + 1 < stations.size(); ++k) {
    const size_t na = stations[k].size(), nb = stations[k + 1].size();
    const uint32_t a = start[k], b = start[k + 1];
    const size_t n = std::max(na, nb);
    for (size_t j = 0; j < n; ++j) {
      const uint32_t j1 = uint32_t((j + 1) % n), j0 = uint32_t(j);
      if (na == 1) {
        mesh.triangles.push_back({a, b + j1, b + j0});
      } else if (nb == 1) {
        mesh.triangles.push_back({a + j0, a + j1, b});
      } else {
        mesh.triangles.push_back({a + j0, a + j1, b + j1});
        mesh.triangles.push_back({a + j0, b + j1, b + j0});
      }
    }
  }
  double volume = 0;
  for (size_t t = first_triangle; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    volume += mesh.vertices[tri[0]].cast<double>().dot(
        mesh.vertices[tri[1]].cast<double>().cross(mesh.vertices[tri[2]].cast<double>()));
  }
  if (volume < 0)
    for (size_t t = first_triangle; t < mesh.triangles.size(); ++t) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
}

using RingFn = std::function<Eigen::Vector3d(double r, double z, int j)>;

// Profile points (r, z); r == 0 only at the two ends (poles on the axis).
std::vector<Station> revolve(const std::vector<Eigen::Vector2d>& profile, int samples, const RingFn& ring) {
  std::vector<Station> stations;
  for (const Eigen::Vector2d& p : profile) {
    Station s;
    if (p.x() == 0) s.emplace_back(0, 0, p.y());
    else
      for (int j = 0; j < samples; ++j) s.push_back(ring(p.x(), p.y(), j));
    stations.push_back(std::move(s));
  }
  return stations;
}

Mesh lathe(const std::vector<Eigen::Vector2d>& profile, int segments) {
  Mesh m;
  add_loft(m, revolve(profile, segments, [segments](double r, double z, int j) {
             const double a = 2 * kPi * j / segments;
             return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z);
           }));
  return m;
}

// Rounded rectangle: ring at offset r around the core rectangle [-cx, cx] x [-cy, cy], `per_corner`
// samples on each quarter circle.
Mesh rounded_rect_lathe(const std::vector<Eigen::Vector2d>& profile, double cx, double cy, int per_corner) {
  Mesh m;
  add_loft(m, revolve(profile, 4 * per_corner, [=](double r, double z, int j) {
             const int corner = j / per_corner, i = j % per_corner;
             const double a = kPi / 2 * (corner + double(i) / (per_corner - 1));
             const double sx = (corner == 0 || corner == 3) ? 1 : -1, sy = corner < 2 ? 1 : -1;
             return Eigen::Vector3d(sx * cx + r * std::cos(a), sy * cy + r * std::sin(a), z);
           }));
  return m;
}

// The elliptical bowl curve from (r0, z0) (horizontal tangent) to (r1, z1) (vertical tangent).
void quarter_ellipse(std::vector<Eigen::Vector2d>& out, double r0, double z0, double r1, double z1, int steps, bool reverse) {
  for (int i = 0; i <= steps; ++i) {
    const double th = kPi / 2 * (reverse ? steps - i : i) / steps;
    out.emplace_back(r0 + (r1 - r0) * std::sin(th), z0 + (z1 - z0) * (1 - std::cos(th)));
  }
}

void paint(Mesh& m, std::array<uint8_t, 3> rgb) { m.colors.assign(m.vertices.size(), rgb); }


Eigen::Vector3d radial(double angle) { return {std::cos(angle), std::sin(angle), 0}; }

// Top grasps at `height` for yaw 0, 45, 90, 135 degrees, and horizontal side grasps at `side_height`.
void add_top_and_side_grasps(ObjectModel& o, double height, double side_height, int sides) {
  const Eigen::Vector3d down(0, 0, -1);
  for (int k = 0; k < 4; ++k) o.grasps.push_back(grasp_frame({0, 0, height}, down, radial(kPi / 4 * k)));
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * kPi * k / sides;
    o.grasps.push_back(grasp_frame({0, 0, side_height}, -radial(a), radial(a + kPi / 2)));
  }
}

// Rim pinches at `n` angles: approach from above, fingers either side of the wall at radius r.
void add_rim_grasps(ObjectModel& o, double r, double z, int n) {
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    o.grasps.push_back(grasp_frame(r * radial(a) + Eigen::Vector3d(0, 0, z), {0, 0, -1}, radial(a)));
  }
}

ProximityRegion region(ProximityRegion::Shape shape, const Eigen::Vector3d& size) {
  ProximityRegion p;
  p.shape = shape;
  p.size = size;
  p.object_from_region.translation() = Eigen::Vector3d(0, 0, size.z() / 2);  // from the table up
  return p;
}
ProximityRegion cylinder_region(double radius, double height) {
  return region(ProximityRegion::Shape::Cylinder, {radius, radius, height});
}

Pose rotation_pi_about_centre(int axis, double centre_z) {
  Pose s = Pose::Identity();
  for (int i = 0; i < 3; ++i) s.linear()(i, i) = (i == axis) ? 1 : -1;
  const Eigen::Vector3d c(0, 0, centre_z);
  s.translation() = c - s.linear() * c;
  return s;
}

ObjectModel base(int id, const char* name, Symmetry symmetry, Support support) {
  ObjectModel o;
  o.id = id;
  o.name = name;
  o.symmetry = symmetry;
  o.support = support;
  return o;
}

ObjectModel make_tray() {
  ObjectModel o = base(1, "tray", Symmetry::Discrete, Support::In);
  // 0.40 x 0.30 x 0.03 m: core rectangle 0.34 x 0.24 plus a 0.03 m corner radius; 6 mm walls,
  // 5 mm floor.
  const double R = 0.03, wall = 0.006, h = 0.03, floor = 0.005;
  o.mesh = rounded_rect_lathe({{0, 0}, {R - 0.002, 0}, {R, 0.002}, {R, h}, {R - wall, h}, {R - wall, floor}, {0, floor}},
                              0.17, 0.12, 12);
  paint(o.mesh, {120, 85, 55});
  o.symmetries.push_back(rotation_pi_about_centre(2, 0));
  const double zg = h - 0.012;
  o.grasps.push_back(grasp_frame({0.2 - wall / 2, 0, zg}, {0, 0, -1}, {1, 0, 0}));
  o.grasps.push_back(grasp_frame({0, 0.15 - wall / 2, zg}, {0, 0, -1}, {0, 1, 0}));
  o.grasps.push_back(grasp_frame({-0.2 + wall / 2, 0, zg}, {0, 0, -1}, {-1, 0, 0}));
  o.grasps.push_back(grasp_frame({0, -0.15 + wall / 2, zg}, {0, 0, -1}, {0, -1, 0}));
  o.proximity = region(ProximityRegion::Shape::Box, {0.50, 0.40, 0.15});
  return o;
}

ObjectModel make_plate() {
  ObjectModel o = base(2, "plate", Symmetry::Continuous, Support::On);
  // 0.25 m across, 0.02 m high: a foot disc, a sloped underside up to the rim, a 5 mm thick well.
  o.mesh = lathe({{0, 0}, {0.085, 0}, {0.125, 0.017}, {0.125, 0.02}, {0.12, 0.02}, {0.08, 0.005}, {0, 0.005}}, 96);
  paint(o.mesh, {236, 234, 226});
  add_rim_grasps(o, 0.1225, 0.016, 4);
  o.proximity = cylinder_region(0.175, 0.12);
  return o;
}

ObjectModel make_bowl() {
  ObjectModel o = base(3, "bowl", Symmetry::Continuous, Support::In);
  // 0.16 m across, 0.07 m high, elliptical walls 4-5 mm thick, 6 mm bottom.
  std::vector<Eigen::Vector2d> profile{{0, 0}};
  quarter_ellipse(profile, 0.035, 0, 0.08, 0.07, 14, false);
  quarter_ellipse(profile, 0.030, 0.006, 0.076, 0.07, 14, true);
  profile.emplace_back(0, 0.006);
  o.mesh = lathe(profile, 64);
  paint(o.mesh, {60, 110, 200});
  add_rim_grasps(o, 0.078, 0.06, 4);
  o.proximity = cylinder_region(0.13, 0.15);
  return o;
}

ObjectModel make_mug() {
  ObjectModel o = base(4, "mug", Symmetry::None, Support::None);
  // Body: 0.08 m across, 0.10 m high, 5 mm wall, 8 mm bottom.
  const double R = 0.04, wall = 0.005, H = 0.10;
  o.mesh = lathe({{0, 0}, {R - 0.003, 0}, {R, 0.003}, {R, H}, {R - wall, H}, {R - wall, 0.008}, {0, 0.008}}, 64);
  // Handle on +x: a tube of radius 5 mm along a D-shaped centreline (straight stubs leaving the
  // wall, then half an ellipse). Its capped ends sit in the middle of the wall, so they are hidden
  // inside the body's solid and never poke into the cup's cavity.
  const double tube = 0.005, x0 = R - wall / 2, xc = R + 0.002, zt = 0.085, zb = 0.025, ax = 0.022,
               az = (zt - zb) / 2, zm = (zt + zb) / 2;
  std::vector<Eigen::Vector3d> centre, tangent;
  centre.emplace_back(x0, 0, zt), tangent.emplace_back(1, 0, 0);
  const int steps = 16;
  for (int i = 0; i <= steps; ++i) {
    const double phi = kPi / 2 - kPi * i / steps;
    centre.emplace_back(xc + ax * std::cos(phi), 0, zm + az * std::sin(phi));
    tangent.push_back(Eigen::Vector3d(ax * std::sin(phi), 0, -az * std::cos(phi)).normalized());
  }
  centre.emplace_back(x0, 0, zb), tangent.emplace_back(-1, 0, 0);
  std::vector<Station> stations{{centre.front()}};
  const int ring = 16;
  for (size_t i = 0; i < centre.size(); ++i) {
    const Eigen::Vector3d y(0, 1, 0), n = tangent[i].cross(y);
    Station s;
    for (int j = 0; j < ring; ++j) {
      const double a = 2 * kPi * j / ring;
      s.push_back(centre[i] + tube * (std::cos(a) * n + std::sin(a) * y));
    }
    stations.push_back(std::move(s));
  }
  stations.push_back({centre.back()});
  add_loft(o.mesh, stations);
  paint(o.mesh, {190, 40, 40});
  o.grasps.push_back(grasp_frame({xc + ax, 0, zm}, {-1, 0, 0}, {0, 1, 0}));  // the handle, from outside
  for (int k = 1; k <= 3; ++k) {                                         // rim, away from the handle
    const double a = kPi / 2 * k;
    o.grasps.push_back(grasp_frame((R - wall / 2) * radial(a) + Eigen::Vector3d(0, 0, H - 0.01), {0, 0, -1}, radial(a)));
  }
  o.grasps.push_back(grasp_frame({0, 0, H / 2}, {1, 0, 0}, {0, 1, 0}));     // body, from the -x side
  o.proximity = cylinder_region(0.12, 0.15);
  return o;
}

ObjectModel make_cup() {
  ObjectModel o = base(5, "cup", Symmetry::Continuous, Support::None);
  // Tapered: 0.05 m across the foot, 0.07 m across the rim, 0.09 m high, 3 mm wall.
  const double rb = 0.025, rt = 0.035, H = 0.09, wall = 0.003, floor = 0.005;
  const auto outer = [&](double z) { return rb + (rt - rb) * (z - 0.002) / (H - 0.002); };
  o.mesh = lathe({{0, 0}, {rb - 0.002, 0}, {rb, 0.002}, {rt, H}, {rt - wall, H}, {outer(floor) - wall, floor}, {0, floor}}, 64);
  paint(o.mesh, {60, 160, 80});
  add_top_and_side_grasps(o, H - 0.02, H / 2, 4);
  o.proximity = cylinder_region(0.085, 0.14);
  return o;
}

ObjectModel make_can() {
  ObjectModel o = base(6, "can", Symmetry::Continuous, Support::None);
  // 0.066 m across, 0.12 m high, with the bevelled rims and recessed lid of a drinks can.
  o.mesh = lathe({{0, 0}, {0.030, 0}, {0.033, 0.004}, {0.033, 0.113}, {0.031, 0.12}, {0.0295, 0.12}, {0.0285, 0.116}, {0, 0.116}}, 64);
  paint(o.mesh, {178, 180, 190});
  add_top_and_side_grasps(o, 0.10, 0.06, 4);
  o.proximity = cylinder_region(0.083, 0.17);
  return o;
}

ObjectModel make_box() {
  ObjectModel o = base(7, "box", Symmetry::Discrete, Support::On);
  const double a = 0.08, b = 0.05, H = 0.06;  // 0.16 x 0.10 x 0.06 m
  // The rectangle's perimeter, counter-clockwise from (a, -b), 8 steps per long side and 5 per short.
  Station perimeter;
  const Eigen::Vector2d corners[4] = {{a, -b}, {a, b}, {-a, b}, {-a, -b}};
  const int steps[4] = {5, 8, 5, 8};
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < steps[s]; ++i) {
      const Eigen::Vector2d p = corners[s] + (corners[(s + 1) % 4] - corners[s]) * (double(i) / steps[s]);
      perimeter.emplace_back(p.x(), p.y(), 0);
    }
  std::vector<Station> stations{{Eigen::Vector3d(0, 0, 0)}};
  for (int k = 0; k <= 4; ++k) {
    Station ring = perimeter;
    for (auto& p : ring) p.z() = H * k / 4;
    stations.push_back(std::move(ring));
  }
  stations.push_back({Eigen::Vector3d(0, 0, H)});
  add_loft(o.mesh, stations);
  paint(o.mesh, {205, 150, 85});
  for (int axis = 0; axis < 3; ++axis) o.symmetries.push_back(rotation_pi_about_centre(axis, H / 2));
  const Eigen::Vector3d down(0, 0, -1);
  o.grasps.push_back(grasp_frame({0, 0, H - 0.02}, down, {0, 1, 0}));   // top, across the 0.10 side
  o.grasps.push_back(grasp_frame({0, 0, H - 0.02}, down, {0, -1, 0}));
  o.grasps.push_back(grasp_frame({0, 0, H / 2}, {-1, 0, 0}, {0, 1, 0}));  // side, from +x
  o.grasps.push_back(grasp_frame({0, 0, H / 2}, {1, 0, 0}, {0, 1, 0}));   // side, from -x
  o.proximity = region(ProximityRegion::Shape::Box, {0.26, 0.20, 0.16});
  return o;
}

std::vector<ObjectModel> build_set() {
  return {make_tray(), make_plate(), make_bowl(), make_mug(), make_cup(), make_can(), make_box()};
}

// ---- catalog.json writing: fixed layout, shortest round-trip numbers (nlohmann's) ----------
std::string number(double v) {
  if (std::abs(v) < 1e-15) v = 0;  // no "-0.0" or 1e-17 noise from trigonometry
  return nlohmann::json(v).dump();
}
std::string numbers(const double* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + number(v[i]);
  return s + "]";
}
std::string pose_json(const Pose& pose) {
  Eigen::Quaterniond q(pose.rotation());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double p[3] = {pose.translation().x(), pose.translation().y(), pose.translation().z()};
  const double qa[4] = {q.w(), q.x(), q.y(), q.z()};
  return "{\"p\": " + numbers(p, 3) + ", \"q\": " + numbers(qa, 4) + "}";
}

std::string catalog_json(const std::vector<ObjectModel>& set) {
  std::string s = "{\n  \"objects\": [\n";
  for (size_t i = 0; i < set.size(); ++i) {
    const ObjectModel& o = set[i];
    s += "    {\n      \"id\": " + std::to_string(o.id) + ",\n      \"name\": \"" + o.name + "\",\n";
    s += "      \"mesh\": \"" + o.name + ".ply\",\n      \"unit_scale\": 1,\n      \"symmetry\": ";
    if (o.symmetry == Symmetry::Continuous) {
      s += "{\"continuous_axis\": " + numbers(o.symmetry_axis.data(), 3) + "}";
    } else if (o.symmetry == Symmetry::Discrete) {
      s += "{\"discrete\": [";
      for (size_t k = 0; k < o.symmetries.size(); ++k) {
        Eigen::Matrix<double, 4, 4, Eigen::RowMajor> m = o.symmetries[k].matrix();
        s += std::string(k ? ",\n        " : "\n        ") + numbers(m.data(), 16);
      }
      s += "\n      ]}";
    } else {
      s += "\"none\"";
    }
    const char* support = o.support == Support::On ? "on" : o.support == Support::In ? "in" : "none";
    s += ",\n      \"support\": \"" + std::string(support) + "\",\n      \"grasps\": [";
    for (size_t k = 0; k < o.grasps.size(); ++k) s += std::string(k ? ",\n        " : "\n        ") + pose_json(o.grasps[k]);
    s += "\n      ]";
    if (o.proximity) {
      const char* shape = o.proximity->shape == ProximityRegion::Shape::Box ? "box" : "cylinder";
      s += ",\n      \"proximity\": {\"shape\": \"" + std::string(shape) + "\", \"size\": " +
           numbers(o.proximity->size.data(), 3) + ", \"pose\": " + pose_json(o.proximity->object_from_region) + "}";
    }
    s += std::string("\n    }") + (i + 1 < set.size() ? "," : "") + "\n";
  }
  return s + "  ]\n}\n";
}

}  // namespace

Catalog make_tableware(const CatalogOptions& options) {
  Catalog catalog;
  catalog.objects = build_set();
  for (ObjectModel& o : catalog.objects) finish_object(o, options);
  return catalog;
}

std::string write_tableware(const std::string& directory) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory)) fail(SRP_E_IO, directory + ": cannot create directory (" + ec.message() + ")");
  const std::vector<ObjectModel> set = build_set();
  for (const ObjectModel& o : set) write_ply(o.mesh, (fs::path(directory) / (o.name + ".ply")).string(), 1.0);
  const std::string path = (fs::path(directory) / "catalog.json").string();
  const std::string text = catalog_json(set);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) fail(SRP_E_IO, path + ": cannot open for writing");
  f.write(text.data(), std::streamsize(text.size()));
  f.close();
  if (!f) fail(SRP_E_IO, path + ": write failed");
  return path;
}

}  // namespace srp
