// Mesh loading (PLY, OBJ, STL, glTF through assimp), PLY writing, simplification, geometry.
#include "core/error.hpp"
#include "model/mesh.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

using namespace srp;

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

double signed_volume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]].cast<double>(), b = m.vertices[t[1]].cast<double>(),
                          c = m.vertices[t[2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

// Expects `fn` to throw srp::Error with `code` and a message containing `needle`.
using test::expect_error;

std::string base64(const std::string& in) {
  static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const uint32_t v = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8 | uint8_t(in[i + 2]);
    for (int k = 3; k >= 0; --k) out.push_back(tbl[(v >> (6 * k)) & 63]);
  }
  if (i + 1 == in.size()) {
    const uint32_t v = uint32_t(uint8_t(in[i])) << 16;
    out += {tbl[(v >> 18) & 63], tbl[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const uint32_t v = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8;
    out += {tbl[(v >> 18) & 63], tbl[(v >> 12) & 63], tbl[(v >> 6) & 63], '='};
  }
  return out;
}

const Mesh& unit_cube() {
  static const Mesh cube = test::make_cube(1.0f);
  return cube;
}

}  // namespace

TEST(Mesh, LoadsAsciiPlyWithColoursInVertexOrder) {
  const std::string dir = test::scratch_dir("mesh_ply");
  const Mesh& cube = unit_cube();
  std::string ply = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
                    "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 12\n"
                    "property list uchar int vertex_indices\nend_header\n";
  for (size_t i = 0; i < 8; ++i) {
    const auto& v = cube.vertices[i];
    ply += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + " " +
           std::to_string(10 * i) + " " + std::to_string(100 + i) + " 255\n";
  }
  for (const auto& t : cube.triangles)
    ply += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  write_text(dir + "/cube.ply", ply);

  const Mesh m = load_mesh(dir + "/cube.ply", 0.5);
  ASSERT_EQ(m.num_vertices(), 8u);
  ASSERT_EQ(m.num_triangles(), 12u);
  ASSERT_EQ(m.colors.size(), 8u);
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_TRUE(m.vertices[i].isApprox(cube.vertices[i] * 0.5f)) << i;
    EXPECT_EQ(m.colors[i][0], 10 * i);
    EXPECT_EQ(m.colors[i][1], 100 + i);
    EXPECT_EQ(m.colors[i][2], 255);
  }
  EXPECT_NEAR(signed_volume(m), 0.125, 1e-6);  // orientation kept: outward
}

TEST(Mesh, LoadsObjQuadsAndMergesObjects) {
  const std::string dir = test::scratch_dir("mesh_obj");
  // Two unit cubes as quads in two objects, the second shifted by +3 in x.
  std::string obj;
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int c = 0; c < 2; ++c) {
    obj += "o cube" + std::to_string(c) + "\n";
    for (int i = 0; i < 8; ++i)
      obj += "v " + std::to_string(((i & 1) ? 0.5 : -0.5) + 3 * c) + " " + ((i & 2) ? "0.5" : "-0.5") + " " +
             ((i & 4) ? "0.5" : "-0.5") + "\n";
    for (const auto& q : quads) {
      obj += "f";
      for (int k : q) obj += " " + std::to_string(1 + 8 * c + k);
      obj += "\n";
    }
  }
  write_text(dir + "/cubes.obj", obj);
  const Mesh m = load_mesh(dir + "/cubes.obj", 1.0);
  EXPECT_EQ(m.num_vertices(), 16u);
  EXPECT_EQ(m.num_triangles(), 24u);
  EXPECT_TRUE(m.colors.empty());
  const Eigen::AlignedBox3d b = m.bounds();
  EXPECT_NEAR(b.min().x(), -0.5, 1e-6);
  EXPECT_NEAR(b.max().x(), 3.5, 1e-6);
  EXPECT_NEAR(signed_volume(m), 2.0, 1e-5);
}

TEST(Mesh, LoadsAsciiStlAndJoinsVertices) {
  const std::string dir = test::scratch_dir("mesh_stl");
  const Mesh& cube = unit_cube();
  std::string stl = "solid cube\n";
  for (const auto& t : cube.triangles) {
    stl += "facet normal 0 0 0\nouter loop\n";
    for (uint32_t i : t) {
      const auto& v = cube.vertices[i];
      stl += "vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
    }
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid cube\n";
  write_text(dir + "/cube.stl", stl);
  const Mesh m = load_mesh(dir + "/cube.stl", 0.001);
  EXPECT_EQ(m.num_vertices(), 8u);  // 36 facet corners joined
  EXPECT_EQ(m.num_triangles(), 12u);
  EXPECT_NEAR(signed_volume(m), 1e-9, 1e-13);
  EXPECT_NEAR(m.diameter(), std::sqrt(3.0) * 0.001, 1e-8);
}

TEST(Mesh, LoadsGltfWithEmbeddedBufferAndNodeTransform) {
  const std::string dir = test::scratch_dir("mesh_gltf");
  const Mesh& cube = unit_cube();
  std::string buffer;
  for (const auto& v : cube.vertices) buffer.append(reinterpret_cast<const char*>(v.data()), 12);
  for (const auto& t : cube.triangles)
    for (uint32_t i : t) {
      const uint16_t s = uint16_t(i);
      buffer.append(reinterpret_cast<const char*>(&s), 2);
    }
  ASSERT_EQ(buffer.size(), 168u);
  const std::string gltf =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
      R"("nodes":[{"mesh":0,"translation":[2,0,0],"scale":[0.5,0.5,0.5]}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],)"
      R"("buffers":[{"byteLength":168,"uri":"data:application/octet-stream;base64,)" +
      base64(buffer) +
      R"("}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96,"target":34962},)"
      R"({"buffer":0,"byteOffset":96,"byteLength":72,"target":34963}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3",)"
      R"("min":[-0.5,-0.5,-0.5],"max":[0.5,0.5,0.5]},)"
      R"({"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
  write_text(dir + "/cube.gltf", gltf);
  const Mesh m = load_mesh(dir + "/cube.gltf", 1.0);
  EXPECT_EQ(m.num_triangles(), 12u);
  const Eigen::AlignedBox3d b = m.bounds();
  EXPECT_NEAR(b.min().x(), 1.75, 1e-6);  // 2 + 0.5 * -0.5
  EXPECT_NEAR(b.max().x(), 2.25, 1e-6);
  EXPECT_NEAR(b.max().z(), 0.25, 1e-6);
  EXPECT_NEAR(signed_volume(m), 0.125, 1e-6);
}

TEST(Mesh, LoadErrorsNameTheFile) {
  const std::string dir = test::scratch_dir("mesh_errors");
  expect_error([&] { load_mesh(dir + "/missing.ply", 1.0); }, SRP_E_NOT_FOUND, {dir + "/missing.ply"});

  write_text(dir + "/garbage.ply", "ply\nformat ascii 1.0\nelement vertex banana\nend_header\n1 2 3\n");
  expect_error([&] { load_mesh(dir + "/garbage.ply", 1.0); }, SRP_E_FORMAT, "garbage.ply");

  write_text(dir + "/points.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "end_header\n0 0 0\n1 0 0\n0 1 0\n");
  expect_error([&] { load_mesh(dir + "/points.ply", 1.0); }, SRP_E_FORMAT, "points.ply");

  write_text(dir + "/lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  expect_error([&] { load_mesh(dir + "/lines.obj", 1.0); }, SRP_E_FORMAT, "lines.obj");

  // Binary PLY whose vertex 2 is NaN (assimp passes it through; the loader must not).
  Mesh tri;
  tri.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri.triangles = {{0, 1, 2}};
  write_ply(tri, dir + "/nan.ply");
  {
    std::fstream f(dir + "/nan.ply", std::ios::in | std::ios::out | std::ios::binary);
    std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const size_t body = all.find("end_header\n") + 11;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    f.seekp(std::streamoff(body + 2 * 12 + 4));
    f.write(reinterpret_cast<const char*>(&nan), 4);
  }
  expect_error([&] { load_mesh(dir + "/nan.ply", 1.0); }, SRP_E_FORMAT, "vertex 2");

  write_ply(tri, dir + "/ok.ply");
  for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()})
    expect_error([&] { load_mesh(dir + "/ok.ply", bad); }, SRP_E_INVALID_ARG, "unit_scale");
  EXPECT_EQ(load_mesh(dir + "/ok.ply", 1.0).num_triangles(), 1u);
}

TEST(Mesh, MalformedPlyFilesAreRejectedBeforeAssimp) {
  // The shape of the input on which assimp's PLY reader never returns (fuzz_mesh): a property line
  // running into face rows, no end_header.
  const std::string dir = test::scratch_dir("mesh_ply_header");
  std::string runaway = "ply\nformat ascii 1.0\nelement vertex 132\nproperty float x\nproperty float 3.0 24 23\n";
  for (int i = 0; i < 200; ++i) runaway += "3 " + std::to_string(i) + " " + std::to_string(i + 1) + " 26\n";
  write_text(dir + "/runaway.ply", runaway);
  expect_error([&] { load_mesh(dir + "/runaway.ply", 1.0); }, SRP_E_FORMAT, {"runaway.ply", "header line 5"});

  write_text(dir + "/no_end.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n");
  expect_error([&] { load_mesh(dir + "/no_end.ply", 1.0); }, SRP_E_FORMAT, "no end_header");
  write_text(dir + "/orphan.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n");
  expect_error([&] { load_mesh(dir + "/orphan.ply", 1.0); }, SRP_E_FORMAT, "property before any element");
  write_text(dir + "/no_format.ply", "ply\nelement vertex 0\nend_header\n");
  expect_error([&] { load_mesh(dir + "/no_format.ply", 1.0); }, SRP_E_FORMAT, "no format line");

  // A binary body cut short of what its fixed-size elements declare.
  Mesh tri;
  tri.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri.triangles = {{0, 1, 2}};
  write_ply(tri, dir + "/tri.ply");
  std::ifstream in(dir + "/tri.ply", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t body = all.find("end_header\n") + 11;
  std::string points = all.substr(0, body);
  points.replace(points.find("element face 1\nproperty list uchar int vertex_indices\n"), 54, "");
  write_text(dir + "/short.ply", points + all.substr(body, 20));  // 3 vertices need 36 bytes
  expect_error([&] { load_mesh(dir + "/short.ply", 1.0); }, SRP_E_FORMAT, {"short.ply", "ends inside element 'vertex'"});
  write_text(dir + "/cut_list.ply", all.substr(0, all.size() - 3));  // the face's last index cut
  expect_error([&] { load_mesh(dir + "/cut_list.ply", 1.0); }, SRP_E_FORMAT, {"element 'face' instance 0", "runs past"});

  // ASCII: a list count far past its uchar type (assimp would allocate it), a missing face.
  const std::string ascii_head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                 "end_header\n0 0 0\n1 0 0\n0 1 0\n";
  write_text(dir + "/huge_list.ply", ascii_head + "35555555555555 0 1 2\n");
  expect_error([&] { load_mesh(dir + "/huge_list.ply", 1.0); }, SRP_E_FORMAT, {"huge_list.ply", "within uchar"});
  write_text(dir + "/no_face.ply", ascii_head);
  expect_error([&] { load_mesh(dir + "/no_face.ply", 1.0); }, SRP_E_FORMAT, {"'face' instance 0 of 1", "file ends"});
  write_text(dir + "/ok_ascii.ply", ascii_head + "3 0 1 2\n");
  EXPECT_EQ(load_mesh(dir + "/ok_ascii.ply", 1.0).num_triangles(), 1u);
}

TEST(Mesh, PlyPolygonsAreFanTriangulatedAndLinesDropped) {
  // A unit square as one quad plus a pentagon cap and a stray two-index "face" (a line).
  const std::string dir = test::scratch_dir("mesh_ply_polygons");
  write_text(dir + "/poly.ply",
             "ply\r\nformat ascii 1.0\r\ncomment CRLF line ends\r\nelement vertex 6\r\nproperty float x\r\n"
             "property float y\r\nproperty float z\r\nelement face 3\r\nproperty list uchar int vertex_indices\r\n"
             "end_header\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n0.5 1.5 0\r\n0 0 1\r\n"
             "4 0 1 2 3\r\n5 0 1 2 4 3\r\n2 0 5\r\n");
  const Mesh m = load_mesh(dir + "/poly.ply", 1.0);
  EXPECT_EQ(m.num_vertices(), 6u);
  ASSERT_EQ(m.num_triangles(), 2u + 3u);
  EXPECT_EQ(m.triangles[0], (std::array<uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<uint32_t, 3>{0, 2, 3}));
  double area = 0;  // quad 1 + pentagon 1.25, all in z = 0, counter-clockwise
  for (const auto& t : m.triangles)
    area += 0.5 * (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).z();
  EXPECT_NEAR(area, 2.25, 1e-6);
}

TEST(Mesh, WritePlyRoundTripsExactly) {
  const std::string dir = test::scratch_dir("mesh_roundtrip");
  Mesh s = test::make_sphere(0.0731f, 12, 24);
  for (size_t i = 0; i < s.vertices.size(); ++i)
    s.colors.push_back({uint8_t(i * 7), uint8_t(255 - i), uint8_t(i * 13 + 1)});
  write_ply(s, dir + "/s.ply");
  const Mesh m = load_mesh(dir + "/s.ply", 1.0);
  ASSERT_EQ(m.num_vertices(), s.num_vertices());
  ASSERT_EQ(m.num_triangles(), s.num_triangles());
  for (size_t i = 0; i < s.vertices.size(); ++i) {
    ASSERT_EQ(std::memcmp(m.vertices[i].data(), s.vertices[i].data(), 12), 0) << i;
    ASSERT_EQ(m.colors[i], s.colors[i]) << i;
  }
  for (size_t t = 0; t < s.triangles.size(); ++t) ASSERT_EQ(m.triangles[t], s.triangles[t]) << t;

  // Millimetre files: values divided by the unit scale on write, multiplied back on load.
  write_ply(s, dir + "/mm.ply", 0.001);
  const Mesh mm_raw = load_mesh(dir + "/mm.ply", 1.0);
  EXPECT_NEAR(mm_raw.bounds().max().z(), 73.1, 1e-3);
  const Mesh mm = load_mesh(dir + "/mm.ply", 0.001);
  for (size_t i = 0; i < s.vertices.size(); ++i) EXPECT_LT((mm.vertices[i] - s.vertices[i]).norm(), 1e-7f);
  expect_error([&] { write_ply(s, dir + "/no/such/dir/x.ply"); }, SRP_E_IO, "x.ply");
}

TEST(Mesh, SimplifyReachesTargetAndKeepsShapeAndColours) {
  Mesh s = test::make_sphere(0.1f, 60, 120);
  for (size_t i = 0; i < s.vertices.size(); ++i) s.colors.push_back({uint8_t(i % 251), 7, 9});
  ASSERT_GT(s.num_triangles(), 14000u);
  for (size_t target : {1000u, 300u}) {
    const Mesh r = simplify_mesh(s, target);
    EXPECT_LE(r.num_triangles(), 2 * target) << target;
    EXPECT_GE(r.num_triangles(), target / 4) << target;
    ASSERT_EQ(r.colors.size(), r.vertices.size());
    validate_mesh(r, "simplified");
    // Every kept vertex is an original one, with its own colour, and the shape stays a sphere.
    for (size_t i = 0; i < r.vertices.size(); ++i) EXPECT_NEAR(r.vertices[i].norm(), 0.1f, 1e-6f);
    const double v = signed_volume(r), v0 = 4.0 / 3.0 * M_PI * 1e-3;
    EXPECT_NEAR(v / v0, 1.0, target == 300 ? 0.1 : 0.03) << target;
    std::vector<bool> used(r.vertices.size(), false);
    for (const auto& t : r.triangles)
      for (uint32_t i : t) used[i] = true;
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
  }
  // A triangle soup (no shared edges, so no edge can collapse) still reaches the target.
  Mesh soup;
  for (uint32_t t = 0; t < 3000; ++t) {
    const Eigen::Vector3f c(float(t % 17), float(t % 31), float(t % 7));
    soup.vertices.push_back(c);
    soup.vertices.push_back(c + Eigen::Vector3f(0.3f, 0, 0));
    soup.vertices.push_back(c + Eigen::Vector3f(0, 0.3f, 0.1f));
    soup.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  const Mesh r = simplify_mesh(soup, 300);
  EXPECT_LE(r.num_triangles(), 600u);
  EXPECT_GE(r.num_triangles(), 30u);
  validate_mesh(r, "soup");

  const Mesh same = simplify_mesh(s, 100000);
  EXPECT_EQ(same.num_triangles(), s.num_triangles());
  EXPECT_THROW(simplify_mesh(s, 0), Error);
}

TEST(Mesh, BoundsDiameterAndValidation) {
  const Mesh cube = test::make_cube(2.0f);
  EXPECT_NEAR(cube.diameter(), 2.0 * std::sqrt(3.0), 1e-6);
  EXPECT_TRUE(cube.bounds().min().isApprox(Eigen::Vector3d(-1, -1, -1)));
  EXPECT_TRUE(Mesh().bounds().isEmpty());
  EXPECT_EQ(Mesh().diameter(), 0.0);

  // Above the exact limit the extreme-direction estimate is within 1 % (below, never above).
  const Mesh big = test::make_sphere(0.5f, 160, 160);
  ASSERT_GT(big.num_vertices(), 20000u);
  EXPECT_LE(big.diameter(), 1.0 + 1e-6);
  EXPECT_GE(big.diameter(), 0.99);

  Mesh bad = cube;
  bad.triangles[5][1] = 8;
  expect_error([&] { validate_mesh(bad, "thing"); }, SRP_E_FORMAT, "thing: triangle 5 uses vertex 8");
  bad = cube;
  bad.vertices[3].y() = std::numeric_limits<float>::infinity();
  expect_error([&] { validate_mesh(bad, "thing"); }, SRP_E_FORMAT, "vertex 3");
  bad = cube;
  bad.colors.resize(3);
  expect_error([&] { validate_mesh(bad, "thing"); }, SRP_E_FORMAT, "colours");
  expect_error([&] { validate_mesh(Mesh(), "empty"); }, SRP_E_FORMAT, "empty: mesh has no triangles");
}
