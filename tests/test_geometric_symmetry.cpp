// Geometric symmetries found from meshes: the built-in tableware against its hand-made annotation,
// boxes whose group is known (half-turns, a square bar's quarter-turns, a corner block breaking
// them, the tolerance deciding a near-cube), the YCB-V meshes the dataset's README calls symmetric,
// the symmetry file's round trip, and the translation error about an axis off the origin.
#include "core/error.hpp"
#include "eval/pose_error.hpp"
#include "model/bop_symmetries.hpp"
#include "model/geometric_symmetry.hpp"
#include "model/tableware.hpp"
#include "plan_fixtures.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace srp {
namespace {

namespace fs = std::filesystem;

SymmetrySearchOptions quick(double tolerance = 0.005) {
  SymmetrySearchOptions o;
  o.tolerance = tolerance;
  o.samples = 600;
  o.dense_samples = 60000;
  return o;
}

Mesh slab_mesh(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  Mesh m;
  test::add_slab(m, lo, hi);
  return m;
}

// True when some transform of `set` has (nearly) the rotation r.
bool has_rotation(const std::vector<Pose>& set, const Eigen::Matrix3d& r) {
  for (const Pose& p : set)
    if ((p.linear() - r).cwiseAbs().maxCoeff() < 1e-3) return true;
  return false;
}

Eigen::Matrix3d half_turn(int axis) { return Eigen::AngleAxisd(M_PI, Eigen::Vector3d::Unit(axis)).toRotationMatrix(); }

TEST(GeometricSymmetry, BoxOffTheOriginHasItsThreeHalfTurnsAboutItsCentre) {
  // 16 x 10 x 6 cm with the origin at a corner: the turns must carry the centre onto itself.
  const Mesh box = slab_mesh({0, 0, 0}, {0.16f, 0.10f, 0.06f});
  const GeometricSymmetries s = find_geometric_symmetries(box, quick());
  EXPECT_FALSE(s.continuous);
  ASSERT_EQ(s.discrete.size(), 3u);
  const Eigen::Vector3d centre(0.08, 0.05, 0.03);
  for (int axis = 0; axis < 3; ++axis) EXPECT_TRUE(has_rotation(s.discrete, half_turn(axis))) << "axis " << axis;
  for (const Pose& p : s.discrete) EXPECT_LT((p * centre - centre).norm(), 1e-6);
}

TEST(GeometricSymmetry, SquareBarHasSevenTurnsAndACornerBlockBreaksThem) {
  const Mesh bar = slab_mesh({-0.04f, -0.04f, 0}, {0.04f, 0.04f, 0.2f});
  const GeometricSymmetries s = find_geometric_symmetries(bar, quick());
  EXPECT_FALSE(s.continuous);
  EXPECT_EQ(s.discrete.size(), 7u);  // the dihedral group D4 less the identity
  EXPECT_TRUE(has_rotation(s.discrete, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix()));

  Mesh l_shape = bar;
  test::add_slab(l_shape, {0.04f, 0.04f, 0}, {0.08f, 0.08f, 0.04f});  // a block on one corner of one end
  EXPECT_TRUE(find_geometric_symmetries(l_shape, quick()).discrete.empty());
  EXPECT_FALSE(find_geometric_symmetries(l_shape, quick()).continuous);
}

TEST(GeometricSymmetry, ToleranceDecidesANearCube) {
  // 10 x 10 x 10.6 cm: a quarter-turn about x moves the top face by 3 mm.
  const Mesh near_cube = slab_mesh({-0.05f, -0.05f, 0}, {0.05f, 0.05f, 0.106f});
  EXPECT_EQ(find_geometric_symmetries(near_cube, quick(0.0015)).discrete.size(), 7u);  // square about z only
  EXPECT_EQ(find_geometric_symmetries(near_cube, quick(0.006)).discrete.size(), 23u);  // the cube's rotations
}

TEST(GeometricSymmetry, TablewareAgreesWithItsAnnotation) {
  Catalog tw = make_tableware();
  for (const ObjectModel& o : tw.objects) {
    SCOPED_TRACE(o.name);
    const GeometricSymmetries s = find_geometric_symmetries(o.mesh, quick());
    EXPECT_EQ(s.continuous, o.symmetry == Symmetry::Continuous);
    if (s.continuous) EXPECT_GT(std::fabs(s.axis.dot(o.symmetry_axis)), 0.9999);
    for (const Pose& annotated : o.symmetries) EXPECT_TRUE(has_rotation(s.discrete, annotated.linear()));
    if (o.name == "mug") EXPECT_TRUE(s.discrete.empty());
    if (o.name == "plate" || o.name == "bowl" || o.name == "cup") EXPECT_TRUE(s.discrete.empty());  // open or tapered
    if (o.name == "can") {  // closed: it also turns end over end about its mid-height
      ASSERT_EQ(s.discrete.size(), 1u);
      const Eigen::Vector3d mid(0, 0, o.bbox.center().z());
      EXPECT_LT((s.discrete[0] * mid - mid).norm(), 1e-6);
    }
  }
}

TEST(GeometricSymmetry, BadInputIsAnError) {
  test::expect_error([] { find_geometric_symmetries(Mesh{}); }, SRP_E_INVALID_ARG, "mesh: no triangles");
  SymmetrySearchOptions o;
  o.tolerance = 0;
  test::expect_error([&] { find_geometric_symmetries(test::make_cube(0.1f), o); }, SRP_E_INVALID_ARG, "tolerance");
}

TEST(GeometricSymmetry, TranslationErrorAboutAnAxisOffTheOrigin) {
  // A can whose axis runs through (0.03, 0, 0): a turn about that axis moves the origin but is
  // the same pose.
  ObjectModel can = *make_tableware().find(6);
  can.symmetry_axis_point = Eigen::Vector3d(0.03, 0, 0);
  Pose turn = Pose::Identity();
  turn.linear() = Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  turn.translation() = can.symmetry_axis_point - turn.linear() * can.symmetry_axis_point;
  Pose gt = Pose::Identity();
  gt.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  gt.translation() = Eigen::Vector3d(0.1, 0, 0.9);
  const auto e = eval::rt_error(can, gt * turn, gt);
  EXPECT_NEAR(e.translation, 0.0, 1e-9);
  EXPECT_NEAR(e.rotation, 0.0, 1e-6);
  const auto pts = eval::model_points(can);
  EXPECT_LT(eval::mssd(pts, eval::symmetry_transforms(can), gt * turn, gt), 0.01 * can.diameter);
}

TEST(GeometricSymmetry, SymmetryFileRoundTrips) {
  const std::string dir = test::scratch_dir("geometric_symmetry");
  Catalog found = make_tableware();
  for (ObjectModel& o : found.objects) apply_symmetries(find_geometric_symmetries(o.mesh, quick()), o);
  const std::string path = dir + "/symmetries.json";
  write_symmetry_file(found, path);
  Catalog read = make_tableware();
  apply_symmetry_file(path, read);
  for (size_t k = 0; k < found.objects.size(); ++k) {
    const ObjectModel &a = found.objects[k], &b = read.objects[k];
    SCOPED_TRACE(a.name);
    EXPECT_EQ(a.symmetry, b.symmetry);
    EXPECT_LT((a.symmetry_axis - b.symmetry_axis).norm(), 1e-9);
    EXPECT_LT((a.symmetry_axis_point - b.symmetry_axis_point).norm(), 1e-8);
    ASSERT_EQ(a.symmetries.size(), b.symmetries.size());
    for (size_t i = 0; i < a.symmetries.size(); ++i)
      EXPECT_LT((a.symmetries[i].matrix() - b.symmetries[i].matrix()).cwiseAbs().maxCoeff(), 1e-8);
  }
  // An entry without symmetry fields clears the object's annotation; an unknown id is an error.
  std::ofstream(dir + "/none.json") << R"({"7": {"name": "box"}})";
  apply_symmetry_file(dir + "/none.json", read);
  EXPECT_EQ(read.find(7)->symmetry, Symmetry::None);
  EXPECT_TRUE(read.find(7)->symmetries.empty());
  std::ofstream(dir + "/unknown.json") << R"({"99": {}})";
  test::expect_error([&] { apply_symmetry_file(dir + "/unknown.json", read); }, SRP_E_INVALID_ARG,
                     {"unknown.json", "object id 99"});
  std::ofstream(dir + "/bad.json") << R"({"7": {"symmetries_discrete": [[1, 2]]}})";
  test::expect_error([&] { apply_symmetry_file(dir + "/bad.json", read); }, SRP_E_FORMAT,
                     {"bad.json", "[\"7\"].symmetries_discrete[0]"});
}

TEST(GeometricSymmetry, YcbvMeshesTheDatasetCallsSymmetric) {
  const std::string models = test::shared_data_dir() + "/ycbv-dev/models";
  if (test::shared_data_dir().empty() || !fs::exists(models + "/models_info.json")) GTEST_SKIP() << "no ycbv-dev";
  CatalogOptions co;
  co.lod_triangles.clear();
  const Catalog ycbv = load_catalog(models, co);
  auto found = [&](int id) { return find_geometric_symmetries(ycbv.find(id)->mesh); };
  // The README's list: the can about its z axis, the marker about y, the wood block and the foam
  // brick (box-like); the mug (its handle) and the banana have none.
  const GeometricSymmetries can = found(1), marker = found(18);
  EXPECT_TRUE(can.continuous);
  EXPECT_GT(std::fabs(can.axis.z()), 0.999);
  EXPECT_TRUE(marker.continuous);
  EXPECT_GT(std::fabs(marker.axis.y()), 0.999);
  EXPECT_FALSE(found(16).discrete.empty());
  EXPECT_FALSE(found(21).discrete.empty());
  for (int id : {14, 10}) {
    const GeometricSymmetries none = found(id);
    EXPECT_FALSE(none.continuous) << id;
    EXPECT_TRUE(none.discrete.empty()) << id;
  }
}

}  // namespace
}  // namespace srp
