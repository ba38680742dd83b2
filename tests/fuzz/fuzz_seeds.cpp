// Writes the seed corpora of the fuzz targets from the bundled data and the library's own writers:
//   fuzz_seeds OUT_DIR SOURCE_DIR   ->  OUT_DIR/<target>/seed_*  (a few KiB each; nothing committed)
// Run at build time (tests/fuzz/CMakeLists.txt) and by scripts/fuzz.sh.
#include "io/bop.hpp"
#include "io/scene_json.hpp"
#include "model/catalog.hpp"
#include "model/mesh.hpp"
#include "model/tableware.hpp"
#include "perceive/detections.hpp"
#include "scene/rearrange.hpp"
#include "task/default_domain.hpp"
#include "task/pddl_writer.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void put(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + (dir / name).string());
}

std::string obj_text(const srp::Mesh& m) {
  std::ostringstream s;
  s << "# box\n";
  for (const auto& v : m.vertices) s << "v " << v.x() * 1000 << " " << v.y() * 1000 << " " << v.z() * 1000 << "\n";
  for (const auto& t : m.triangles) s << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return s.str();
}

std::string stl_text(const srp::Mesh& m) {
  std::ostringstream s;
  s << "solid box\n";
  for (const auto& t : m.triangles) {
    s << " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto& v = m.vertices[t[k]];
      s << "   vertex " << v.x() * 1000 << " " << v.y() * 1000 << " " << v.z() * 1000 << "\n";
    }
    s << "  endloop\n endfacet\n";
  }
  s << "endsolid box\n";
  return s.str();
}

std::string ply_ascii(const srp::Mesh& m) {
  std::ostringstream s;
  s << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.triangles.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) s << v.x() * 1000 << " " << v.y() * 1000 << " " << v.z() * 1000 << "\n";
  for (const auto& t : m.triangles) s << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return s.str();
}

std::string off_text(const srp::Mesh& m) {
  std::ostringstream s;
  s << "OFF\n" << m.vertices.size() << " " << m.triangles.size() << " 0\n";
  for (const auto& v : m.vertices) s << v.x() * 1000 << " " << v.y() * 1000 << " " << v.z() * 1000 << "\n";
  for (const auto& t : m.triangles) s << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_seeds OUT_DIR SOURCE_DIR\n");
    return 2;
  }
  try {
    const fs::path out = argv[1], src = argv[2];
    const fs::path work = out / "_tableware";
    const std::string catalog_path = srp::write_tableware(work.string());
    srp::CatalogOptions copt;
    copt.lod_triangles.clear();
    const srp::Catalog catalog = srp::load_catalog(catalog_path, copt);

    // catalog JSON: the tableware catalog (its meshes sit next to the fuzzer's input) and a small one.
    put(out / "catalog_json", "seed_tableware.json", read_text(catalog_path));
    put(out / "catalog_json", "seed_small.json",
        R"({"objects": [{"id": 3, "name": "box", "mesh": "box.ply", "unit_scale": 1.0, "support": "on",)"
        R"( "symmetry": {"discrete": [[-1,0,0,0, 0,-1,0,0, 0,0,1,0, 0,0,0,1]]},)"
        R"( "grasps": [{"p": [0, 0, 0.05], "q": [0, 1, 0, 0]}]}]})");

    // scene JSON: the bundled scenes and one in the camera frame.
    for (const char* name : {"demo_scene.json", "tray_init.json", "tray_goal.json"})
      put(out / "scene_json", std::string("seed_") + name, read_text(src / "data" / name));
    const srp::Scene init = srp::read_scene_json((src / "data" / "tray_init.json").string()).scene;
    const srp::Scene goal = srp::read_scene_json((src / "data" / "tray_goal.json").string()).scene;
    put(out / "scene_json", "seed_camera_frame.json", srp::scene_to_json(init).dump(1));

    // detections JSON.
    std::vector<srp::Detection> dets(3);
    dets[0].box = {10, 20, 100, 80};
    dets[0].scores = {{1, 0.9}};
    dets[1].box = {300, 200, 60, 40};
    dets[1].scores = {{2, 0.4}, {4, 0.7}, {6, 0.1}};
    dets[2].box = {-5, -5, 30, 30};
    dets[2].scores = {{7, 1.0}};
    put(out / "detections_json", "seed_three.json", srp::detections_to_json(dets));
    put(out / "detections_json", "seed_empty.json", R"({"detections": []})");

    // BOP scene files, written by the library's writers to a temporary folder.
    {
      const fs::path bop = out / "_bop";
      fs::create_directories(bop);
      std::map<int, srp::BopCamera> cams;
      srp::BopCamera c;
      c.camera.fx = 572.4, c.camera.fy = 573.6, c.camera.cx = 325.3, c.camera.cy = 242.0;
      c.camera.width = 640, c.camera.height = 480;
      c.camera_from_world = init.camera_from_table;
      cams[0] = c;
      c.camera_from_world.reset();
      c.depth_scale = 0.1;
      cams[3] = c;
      std::map<int, std::vector<srp::BopGt>> gt;
      std::map<int, std::vector<srp::BopGtInfo>> info;
      for (const srp::SceneObject& o : init.objects) {
        srp::BopGt g;
        g.obj_id = o.object_id;
        g.camera_from_model = o.camera_from_object;
        gt[0].push_back(g);
        srp::BopGtInfo i;
        i.bbox_obj = {10, 20, 30, 40};
        i.bbox_visib = {12, 22, 20, 30};
        i.px_count_all = 1200, i.px_count_valid = 1100, i.px_count_visib = 600, i.visib_fract = 0.5;
        info[0].push_back(i);
      }
      srp::write_scene_camera(cams, (bop / "scene_camera.json").string());
      srp::write_scene_gt(gt, (bop / "scene_gt.json").string());
      srp::write_scene_gt_info(info, (bop / "scene_gt_info.json").string());
      for (const char* name : {"scene_camera.json", "scene_gt.json", "scene_gt_info.json"})
        put(out / "bop_json", std::string("seed_") + name, read_text(bop / name));
      fs::remove_all(bop);
    }

    // PDDL: the built-in domain, NUL, the tray problem; and the problem alone.
    {
      srp::scene::RearrangeOptions ro;
      const srp::scene::RearrangePlan plan = srp::scene::plan_rearrangement(catalog, init, &goal, nullptr, ro);
      const std::string problem = srp::task::write_problem(plan.problem.problem);
      put(out / "pddl", "seed_domain_problem.pddl", srp::task::default_domain_pddl() + std::string(1, '\0') + problem);
      put(out / "pddl", "seed_problem.pddl", problem);
      put(out / "pddl", "seed_domain.pddl", srp::task::default_domain_pddl() + std::string(1, '\0'));
    }

    // Meshes: the first byte picks the extension (0 PLY, 1 OBJ, 2 STL, 3 OFF), as fuzz_mesh reads it.
    {
      const srp::Mesh box = srp::load_mesh((work / "box.ply").string(), 1.0);
      put(out / "mesh", "seed_box_binary.ply", std::string(1, '\0') + read_text(work / "box.ply"));
      put(out / "mesh", "seed_box_ascii.ply", std::string(1, '\0') + ply_ascii(box));
      put(out / "mesh", "seed_box.obj", std::string(1, '\1') + obj_text(box));
      put(out / "mesh", "seed_box.stl", std::string(1, '\2') + stl_text(box));
      put(out / "mesh", "seed_box.off", std::string(1, '\3') + off_text(box));
    }

    // Robots: "CONFIG \0 URDF" (fuzz_urdf); an empty config part stands for the bundled one.
    {
      const std::string urdf = read_text(src / "data" / "robots" / "fetch_like.urdf");
      const std::string config = read_text(src / "data" / "robots" / "fetch_like.robot.json");
      put(out / "urdf", "seed_fetch_like", config + std::string(1, '\0') + urdf);
      put(out / "urdf", "seed_urdf_only", std::string(1, '\0') + urdf);
      put(out / "urdf", "seed_two_links",
          std::string(R"({"urdf": "fetch_like.urdf", "arm_joints": ["j"], "end_effector_link": "b"})") + '\0' +
              R"(<robot name="r"><link name="a"/><link name="b"><collision><geometry><box size="0.1 0.1 0.1"/>)"
              R"(</geometry></collision></link><joint name="j" type="revolute"><parent link="a"/><child link="b"/>)"
              R"(<axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint></robot>)");
    }

    // Images: fuzz_image's layout is a flags byte then fields; random bytes after each flag value.
    {
      std::mt19937 rng(7);
      for (int flags : {2, 4, 2 | 32, 2 | 64, 1 | 2, 4 | 8, 2 | 16, 2 | 64 | 128}) {
        std::string bytes(1, char(flags));
        // small sizes first (when bit 0 is clear these are the two size bytes)
        bytes += char(24 + flags % 16);
        bytes += char(16 + flags % 8);
        for (int i = 0; i < 600; ++i) bytes += char(rng() & 0xff);
        put(out / "image", "seed_flags_" + std::to_string(flags), bytes);
      }
    }
    fs::remove_all(work);
    std::printf("fuzz_seeds: wrote seed corpora under %s\n", out.string().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_seeds: %s\n", e.what());
    return 1;
  }
}
