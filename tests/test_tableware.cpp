// The procedural tableware set: closed outward meshes of the stated sizes, symmetries that really
// map each mesh onto itself, sensible grasps, and a deterministic written catalog that loads back.
#include "core/error.hpp"
#include "model/catalog.hpp"
#include "model/tableware.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace srp;

namespace {

double signed_volume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].cast<double>().dot(m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) / 6;
  return v;
}

// Every directed edge appears once and its reverse once: closed, consistently oriented, manifold.
::testing::AssertionResult is_closed(const Mesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (const auto& t : m.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return ::testing::AssertionFailure() << "degenerate triangle";
    for (int k = 0; k < 3; ++k) ++edges[{t[size_t(k)], t[size_t((k + 1) % 3)]}];
  }
  for (const auto& [e, n] : edges) {
    if (n != 1) return ::testing::AssertionFailure() << "edge " << e.first << "-" << e.second << " used " << n << " times";
    const auto rev = edges.find({e.second, e.first});
    if (rev == edges.end() || rev->second != 1)
      return ::testing::AssertionFailure() << "edge " << e.first << "-" << e.second << " has no opposite twin";
  }
  return ::testing::AssertionSuccess();
}

// Largest distance from a transformed vertex to the nearest original vertex.
double max_mismatch(const Mesh& m, const Pose& t) {
  double worst = 0;
  for (const auto& v : m.vertices) {
    const Eigen::Vector3d p = t * v.cast<double>();
    double best = 1e9;
    for (const auto& w : m.vertices) best = std::min(best, (w.cast<double>() - p).squaredNorm());
    worst = std::max(worst, std::sqrt(best));
  }
  return worst;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Expected {
  const char* name;
  Eigen::Vector3d min, max;
  Symmetry symmetry;
  Support support;
};

const Expected kExpected[] = {
    {"tray", {-0.20, -0.15, 0}, {0.20, 0.15, 0.03}, Symmetry::Discrete, Support::In},
    {"plate", {-0.125, -0.125, 0}, {0.125, 0.125, 0.02}, Symmetry::Continuous, Support::On},
    {"bowl", {-0.08, -0.08, 0}, {0.08, 0.08, 0.07}, Symmetry::Continuous, Support::In},
    {"mug", {-0.04, -0.04, 0}, {0.069, 0.04, 0.10}, Symmetry::None, Support::None},
    {"cup", {-0.035, -0.035, 0}, {0.035, 0.035, 0.09}, Symmetry::Continuous, Support::None},
    {"can", {-0.033, -0.033, 0}, {0.033, 0.033, 0.12}, Symmetry::Continuous, Support::None},
    {"box", {-0.08, -0.05, 0}, {0.08, 0.05, 0.06}, Symmetry::Discrete, Support::On},
};

}  // namespace

TEST(Tableware, MeshesAreClosedOutwardAndSized) {
  const Catalog c = make_tableware();
  ASSERT_EQ(c.objects.size(), 7u);
  std::set<std::array<uint8_t, 3>> colours;
  for (size_t i = 0; i < c.objects.size(); ++i) {
    const ObjectModel& o = c.objects[i];
    const Expected& e = kExpected[i];
    SCOPED_TRACE(o.name);
    EXPECT_EQ(o.id, int(i) + 1);
    EXPECT_EQ(o.name, e.name);
    EXPECT_EQ(o.symmetry, e.symmetry);
    EXPECT_EQ(o.support, e.support);
    EXPECT_TRUE(is_closed(o.mesh));
    EXPECT_GT(signed_volume(o.mesh), 0);
    EXPECT_GE(o.mesh.num_triangles(), 200u);
    EXPECT_LE(o.mesh.num_triangles(), 5000u);
    EXPECT_LT((o.bbox.min() - e.min).cwiseAbs().maxCoeff(), 1e-6) << o.bbox.min().transpose();
    EXPECT_LT((o.bbox.max() - e.max).cwiseAbs().maxCoeff(), 1e-6) << o.bbox.max().transpose();
    EXPECT_NEAR(o.diameter, o.mesh.diameter(), 1e-12);
    ASSERT_EQ(o.mesh.colors.size(), o.mesh.num_vertices());
    colours.insert(o.mesh.colors[0]);
    ASSERT_EQ(o.lods.size(), 2u);  // default targets 1000, 300
    EXPECT_LE(o.lods[0].num_triangles(), 2000u);
    EXPECT_LE(o.lods[1].num_triangles(), o.lods[0].num_triangles());
    EXPECT_LE(o.lods[0].num_triangles(), o.mesh.num_triangles());
  }
  EXPECT_EQ(colours.size(), 7u);  // a distinct colour per object

  // Volumes of the solids against their analytic shapes.
  EXPECT_NEAR(signed_volume(c.objects[6].mesh), 0.16 * 0.10 * 0.06, 1e-9);  // box exact
  const double can = M_PI * 0.033 * 0.033 * 0.12;
  EXPECT_NEAR(signed_volume(c.objects[5].mesh) / can, 0.95, 0.04);  // minus bevels and the lid recess
  // Vessels are thin shells: the bowl's material is far less than its 0.16 x 0.07 envelope.
  const double bowl = signed_volume(c.objects[2].mesh);
  EXPECT_GT(bowl, 1e-4);
  EXPECT_LT(bowl, 0.3e-3);
  const double tray = signed_volume(c.objects[0].mesh);
  EXPECT_LT(tray, 0.4 * 0.3 * 0.03 * 0.3);  // open top: mostly air
}

TEST(Tableware, SymmetriesMapMeshesOntoThemselves) {
  const Catalog c = make_tableware();
  for (const ObjectModel& o : c.objects) {
    SCOPED_TRACE(o.name);
    if (o.symmetry == Symmetry::Discrete) {
      ASSERT_FALSE(o.symmetries.empty());
      for (const Pose& s : o.symmetries) EXPECT_LT(max_mismatch(o.mesh, s), 1e-6);
    } else if (o.symmetry == Symmetry::Continuous) {
      EXPECT_TRUE(o.symmetry_axis.isApprox(Eigen::Vector3d::UnitZ()));
      const Pose r(Eigen::AngleAxisd(2 * M_PI / 32, Eigen::Vector3d::UnitZ()));
      EXPECT_LT(max_mismatch(o.mesh, r), 1e-6);
    }
  }
  EXPECT_EQ(c.objects[6].symmetries.size(), 3u);
  // The mug's handle breaks its rotational symmetry: a half turn moves the handle 0.1 m.
  const ObjectModel& mug = c.objects[3];
  EXPECT_GT(max_mismatch(mug.mesh, Pose(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()))), 0.02);
}

TEST(Tableware, GraspsAndProximityRegionsAreSensible) {
  const Catalog c = make_tableware();
  for (const ObjectModel& o : c.objects) {
    SCOPED_TRACE(o.name);
    ASSERT_GE(o.grasps.size(), 4u);
    for (const Pose& g : o.grasps) {
      const Eigen::Matrix3d r = g.linear();
      EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
      // The fingertip centre lies within the object's box.
      EXPECT_TRUE(o.bbox.contains(g.translation())) << g.translation().transpose();
      // Approaches are straight down or horizontal.
      const double az = r.col(2).z();
      EXPECT_TRUE(std::abs(az + 1) < 1e-12 || std::abs(az) < 1e-12) << az;
    }
    ASSERT_TRUE(o.proximity.has_value());
    const ProximityRegion& p = *o.proximity;
    // Every vertex lies inside the region (the region surrounds the object with a margin).
    double margin = 1e9;
    for (const auto& v : o.mesh.vertices) {
      const Eigen::Vector3d q = p.object_from_region.inverse() * v.cast<double>();
      const double side = p.shape == ProximityRegion::Shape::Box
                              ? std::min(p.size.x() / 2 - std::abs(q.x()), p.size.y() / 2 - std::abs(q.y()))
                              : p.size.x() - std::hypot(q.x(), q.y());
      margin = std::min({margin, side, p.size.z() / 2 - q.z()});
      EXPECT_GE(q.z(), -p.size.z() / 2 - 1e-9);  // the region stands on the table, as the object does
    }
    EXPECT_GE(margin, 0.02);
  }
  // The mug's first grasp holds the handle: approach -x, at the handle's outer arc.
  const Pose& handle = c.objects[3].grasps[0];
  EXPECT_TRUE(handle.linear().col(2).isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_GT(handle.translation().x(), 0.055);
}

TEST(Tableware, WrittenCatalogIsDeterministicAndLoadsBack) {
  namespace fs = std::filesystem;
  const std::string a = test::scratch_dir("tableware_a"), b = test::scratch_dir("tableware_b");
  const std::string path_a = write_tableware(a);
  write_tableware(b);
  write_tableware(a);  // overwriting gives the same bytes too
  EXPECT_EQ(path_a, (fs::path(a) / "catalog.json").string());
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(a)) {
    ++files;
    const std::string name = entry.path().filename().string();
    const std::string x = slurp(entry.path().string()), y = slurp((fs::path(b) / name).string());
    EXPECT_FALSE(x.empty()) << name;
    EXPECT_TRUE(x == y) << name << " differs between writes";
  }
  EXPECT_EQ(files, 8u);

  const Catalog made = make_tableware();
  for (const std::string& where : {path_a, a}) {
    const Catalog loaded = load_catalog(where);
    ASSERT_EQ(loaded.objects.size(), made.objects.size());
    for (size_t i = 0; i < made.objects.size(); ++i) {
      const ObjectModel &m = made.objects[i], &l = loaded.objects[i];
      SCOPED_TRACE(m.name);
      EXPECT_EQ(l.id, m.id);
      EXPECT_EQ(l.name, m.name);
      EXPECT_EQ(l.unit_scale, 1.0);
      EXPECT_EQ(l.symmetry, m.symmetry);
      EXPECT_EQ(l.support, m.support);
      EXPECT_TRUE(l.symmetry_axis.isApprox(m.symmetry_axis));
      ASSERT_EQ(l.symmetries.size(), m.symmetries.size());
      for (size_t k = 0; k < m.symmetries.size(); ++k)
        EXPECT_LT((l.symmetries[k].matrix() - m.symmetries[k].matrix()).cwiseAbs().maxCoeff(), 1e-12);
      ASSERT_EQ(l.grasps.size(), m.grasps.size());
      for (size_t k = 0; k < m.grasps.size(); ++k)
        EXPECT_LT((l.grasps[k].matrix() - m.grasps[k].matrix()).cwiseAbs().maxCoeff(), 1e-12) << k;
      ASSERT_TRUE(l.proximity.has_value());
      EXPECT_EQ(l.proximity->shape, m.proximity->shape);
      EXPECT_LT((l.proximity->size - m.proximity->size).norm(), 1e-15);
      EXPECT_LT((l.proximity->object_from_region.matrix() - m.proximity->object_from_region.matrix()).norm(), 1e-12);
      // The meshes come back bit-exact, colours included.
      ASSERT_EQ(l.mesh.num_vertices(), m.mesh.num_vertices());
      ASSERT_EQ(l.mesh.num_triangles(), m.mesh.num_triangles());
      EXPECT_TRUE(l.mesh.vertices == m.mesh.vertices);
      EXPECT_TRUE(l.mesh.colors == m.mesh.colors);
      EXPECT_TRUE(l.mesh.triangles == m.mesh.triangles);
      EXPECT_EQ(l.lods.size(), m.lods.size());
    }
  }
}
