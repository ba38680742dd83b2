// Dataset-level evaluation (see evaluate.hpp).
#include "eval/evaluate.hpp"

#include "core/error.hpp"
#include "eval/pose_error.hpp"
#include "eval/vsd.hpp"
#include "io/bop.hpp"
#include "io/image_io.hpp"
#include "model/bop_symmetries.hpp"
#include "model/catalog.hpp"
#include "model/geometric_symmetry.hpp"
#include "render/cpu_rasterizer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

namespace srp::eval {
namespace fs = std::filesystem;

namespace {

struct ImageData {
  BopCamera camera;
  std::vector<BopGt> gt;
  std::vector<BopGtInfo> info;
  std::string depth_path;
};

std::string six(int v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%06d", v);
  return buf;
}

// The file line of each data row of a results CSV (rows as read_results_csv returns them: blank
// lines skipped, the first non-blank line is the header).
std::vector<int> csv_row_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<int> lines;
  std::string line;
  bool header = false;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!header) {
      header = true;
      continue;
    }
    lines.push_back(n);
  }
  return lines;
}

std::string find_models_dir(const fs::path& root) {
  for (const fs::path& p : {root / "models_eval", root / "models", root.parent_path() / "models"})
    if (fs::exists(p / "models_info.json")) return p.string();
  fail(SRP_E_NOT_FOUND, "dataset '" + root.string() + "': missing file models/models_info.json");
}

std::vector<double> steps(double first, double step, int count) {
  std::vector<double> v;
  for (int i = 0; i < count; ++i) v.push_back(first + step * i);
  return v;
}

double median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// Replaces the models' annotated symmetries as the options say; returns the report's description.
std::string apply_symmetry_source(const EvalOptions& options, Catalog& catalog) {
  if (options.symmetries == EvalOptions::Symmetries::File) {
    apply_symmetry_file(options.symmetry_file, catalog);
    return "file " + options.symmetry_file;
  }
  if (options.symmetries == EvalOptions::Symmetries::Geometric) {
    SymmetrySearchOptions so;
    so.tolerance = options.symmetry_tolerance;
    for (ObjectModel& o : catalog.objects) apply_symmetries(find_geometric_symmetries(o.mesh, so), o);
    char text[64];
    std::snprintf(text, sizeof text, "geometric (%.1f mm)", options.symmetry_tolerance * 1000);
    return text;
  }
  return "annotated";
}

// "none", "discrete (N)", "continuous" or "continuous + discrete (N)".
std::string describe_symmetry(const ObjectModel& o) {
  const std::string discrete = "discrete (" + std::to_string(o.symmetries.size()) + ")";
  if (o.symmetry == Symmetry::Continuous) return o.symmetries.empty() ? "continuous" : "continuous + " + discrete;
  return o.symmetries.empty() ? "none" : discrete;
}

// The first max_scenes scene folders of the split and their first max_images images.
struct DatasetImages {
  std::map<std::pair<int, int>, ImageData> images;
  std::vector<int> scene_ids;
};
DatasetImages load_images(const fs::path& split, const Catalog& catalog, const EvalOptions& options) {
  DatasetImages out;
  for (const auto& entry : fs::directory_iterator(split)) {
    if (!entry.is_directory()) continue;
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    out.scene_ids.push_back(std::stoi(name));
  }
  std::sort(out.scene_ids.begin(), out.scene_ids.end());
  if (out.scene_ids.empty()) fail(SRP_E_NOT_FOUND, "dataset '" + split.string() + "' has no scene folders");
  if (int(out.scene_ids.size()) > options.max_scenes) out.scene_ids.resize(size_t(std::max(0, options.max_scenes)));
  for (int s : out.scene_ids) {
    const fs::path dir = split / six(s);
    const auto cams = read_scene_camera((dir / "scene_camera.json").string());
    const auto gts = read_scene_gt((dir / "scene_gt.json").string());
    const auto infos = read_scene_gt_info((dir / "scene_gt_info.json").string());
    int taken = 0;
    for (const auto& [im, gt] : gts) {
      if (taken++ >= options.max_images) break;
      const auto c = cams.find(im);
      const auto i = infos.find(im);
      if (c == cams.end()) fail(SRP_E_FORMAT, (dir / "scene_camera.json").string() + ": no entry for image " + std::to_string(im));
      if (i == infos.end() || i->second.size() != gt.size())
        fail(SRP_E_FORMAT, (dir / "scene_gt_info.json").string() + ": image " + std::to_string(im) +
                               " needs one entry per scene_gt.json instance (" + std::to_string(gt.size()) + ")");
      for (const auto& g : gt)
        if (!catalog.find(g.obj_id))
          fail(SRP_E_FORMAT, (dir / "scene_gt.json").string() + ": image " + std::to_string(im) + ": obj_id " +
                                 std::to_string(g.obj_id) + " is not in models_info.json");
      ImageData d{c->second, gt, i->second, (dir / "depth" / (six(im) + ".png")).string()};
      out.images.emplace(std::make_pair(s, im), std::move(d));
    }
  }
  return out;
}

// The recalls of the matched instances: the (dt, dtheta) grid and BOP19's AR_MSSD, AR_MSPD and
// AR_VSD (MSPD's thresholds scaled by width / 640, VSD's averaged over n_vsd_taus x its thetas).
void compute_recalls(EvalReport& report, double width, size_t n_vsd_taus) {
  report.targets = int(report.instances.size());
  const double n = std::max(1, report.targets);
  report.grid.assign(report.grid_dt.size(), std::vector<double>(report.grid_dtheta_deg.size(), 0));
  const std::vector<double> mssd_taus = steps(0.05, 0.05, 10), mspd_taus = steps(5, 5, 10), vsd_thetas = steps(0.05, 0.05, 10);
  double sum_mssd = 0, sum_mspd = 0, sum_vsd = 0;
  for (const InstanceEval& e : report.instances) {
    if (!e.matched) continue;
    ++report.matched;
    for (size_t a = 0; a < report.grid_dt.size(); ++a)
      for (size_t b = 0; b < report.grid_dtheta_deg.size(); ++b)
        if (e.te <= report.grid_dt[a] && e.re_deg <= report.grid_dtheta_deg[b]) report.grid[a][b] += 1 / n;
    for (double t : mssd_taus) sum_mssd += e.mssd < t * e.diameter;
    for (double t : mspd_taus) sum_mspd += e.mspd < t * width / 640;
    for (double err : e.vsd)
      for (double th : vsd_thetas) sum_vsd += err < th;
  }
  report.ar_mssd = sum_mssd / (n * double(mssd_taus.size()));
  report.ar_mspd = sum_mspd / (n * double(mspd_taus.size()));
  report.ar_vsd = sum_vsd / (n * double(n_vsd_taus * vsd_thetas.size()));
  report.ar = (report.ar_mssd + report.ar_mspd + report.ar_vsd) / 3;
}

// The targets file as image -> object id -> inst_count (empty without a file).
using Targets = std::map<std::pair<int, int>, std::map<int, int>>;
Targets read_targets(const std::string& path) {
  Targets t;
  if (path.empty()) return t;
  for (const BopTarget& e : read_bop_targets(path)) t[{e.scene_id, e.im_id}][e.obj_id] += e.inst_count;
  if (t.empty()) fail(SRP_E_FORMAT, path + ": no targets");
  return t;
}

// The results' row indices per (scene, image), each row checked against the dataset (the message
// names the CSV line).
std::map<std::pair<int, int>, std::vector<size_t>> results_by_image(const std::vector<BopResult>& results,
                                                                     const std::string& results_csv,
                                                                     const std::string& dataset_dir,
                                                                     const DatasetImages& loaded, const Catalog& catalog) {
  const std::vector<int> lines = csv_row_lines(results_csv);
  std::map<std::pair<int, int>, std::vector<size_t>> by_image;
  for (size_t r = 0; r < results.size(); ++r) {
    const BopResult& res = results[r];
    const std::string where = results_csv + ":" + std::to_string(r < lines.size() ? lines[r] : 0) + ": ";
    if (!std::binary_search(loaded.scene_ids.begin(), loaded.scene_ids.end(), res.scene_id))
      fail(SRP_E_INVALID_ARG, where + "scene_id: " + std::to_string(res.scene_id) + " is not a scene of " + dataset_dir);
    if (!loaded.images.count({res.scene_id, res.im_id}))
      fail(SRP_E_INVALID_ARG, where + "im_id: " + std::to_string(res.im_id) + " is not an image of scene " + std::to_string(res.scene_id));
    if (!catalog.find(res.obj_id))
      fail(SRP_E_INVALID_ARG, where + "obj_id: " + std::to_string(res.obj_id) + " is not in the dataset's models_info.json");
    by_image[{res.scene_id, res.im_id}].push_back(r);
  }
  return by_image;
}

// How many estimates of obj_id are scored in an image with n_gt instances of it: all n_gt, or,
// with a targets file (image_targets: its entries for the image), the inst_count it lists there
// (0 for an object it does not list).
int estimates_scored(const std::map<int, int>* image_targets, int obj_id, int n_gt) {
  if (!image_targets) return n_gt;
  const auto it = image_targets->find(obj_id);
  return it == image_targets->end() ? 0 : std::min(n_gt, it->second);
}

// Matches one image's estimates to its GT instances and measures their errors: estimates by
// descending score, each to the unmatched instance of its object with the lowest MSSD; estimates
// beyond the number scored (estimates_scored) are ignored. The model points and symmetries are
// computed once per object.
class ImageMatcher {
 public:
  ImageMatcher(const Catalog& catalog, const EvalOptions& options)
      : catalog_(catalog), options_(options), vsd_taus_(steps(0.05, 0.05, 10)), renderer_(options.render_threads) {}

  void match(const ImageData& img, const std::vector<BopResult>& results, const std::vector<size_t>& rows,
             const std::map<int, int>* image_targets, std::vector<InstanceEval>& inst) {
    std::vector<size_t> order = rows;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return results[a].score > results[b].score; });
    DepthImage test;
    Camera c = img.camera.camera;
    std::map<int, int> used_per_obj;
    for (size_t r : order) {
      const BopResult& res = results[r];
      const ObjectModel& model = *catalog_.find(res.obj_id);
      int n_gt = 0;
      for (const auto& g : img.gt) n_gt += g.obj_id == res.obj_id;
      if (used_per_obj[res.obj_id] >= estimates_scored(image_targets, res.obj_id, n_gt)) continue;
      if (!points_.count(model.id)) {
        points_[model.id] = model_points(model);
        symmetries_[model.id] = symmetry_transforms(model);
      }
      int best = -1;
      double best_mssd = 0;
      for (size_t g = 0; g < img.gt.size(); ++g) {
        if (img.gt[g].obj_id != res.obj_id || inst[g].matched) continue;
        const double e = mssd(points_[model.id], symmetries_[model.id], res.camera_from_model, img.gt[g].camera_from_model);
        if (best < 0 || e < best_mssd) best = int(g), best_mssd = e;
      }
      if (best < 0) continue;
      ++used_per_obj[res.obj_id];
      if (test.empty()) {
        test = read_depth_png(img.depth_path, img.camera.depth_scale);
        if (c.width <= 0 || c.height <= 0) c.width = test.width, c.height = test.height;
        if (test.width != c.width || test.height != c.height)
          fail(SRP_E_FORMAT, img.depth_path + ": depth is " + std::to_string(test.width) + "x" + std::to_string(test.height) +
                                 " but scene_camera.json says " + std::to_string(c.width) + "x" + std::to_string(c.height));
      }
      measure(model, res, img.gt[size_t(best)].camera_from_model, best_mssd, test, c, inst[size_t(best)]);
    }
  }

  const std::vector<double>& vsd_taus() const { return vsd_taus_; }

 private:
  // The errors of one matched estimate: MSSD (given), MSPD, translation and rotation, VSD.
  void measure(const ObjectModel& model, const BopResult& res, const Pose& gt_pose, double best_mssd, const DepthImage& test,
               const Camera& c, InstanceEval& e) {
    e.matched = true;
    e.score = res.score;
    e.mssd = best_mssd;
    e.mspd = mspd(points_[model.id], symmetries_[model.id], res.camera_from_model, gt_pose, c);
    const RotationTranslationError rt = rt_error(model, res.camera_from_model, gt_pose);
    e.te = rt.translation;
    e.re_deg = rt.rotation * 180 / M_PI;
    DepthImage de(c.width, c.height, 0.0f), dg(c.width, c.height, 0.0f);
    LabelImage le(c.width, c.height, -1), lg(c.width, c.height, -1);
    const RenderItem ie{&model.mesh, res.camera_from_model.cast<float>(), 0};
    const RenderItem ig{&model.mesh, gt_pose.cast<float>(), 0};
    renderer_.render(c, &ie, 1, de.data(), le.data());
    renderer_.render(c, &ig, 1, dg.data(), lg.data());
    std::vector<double> taus;
    for (double t : vsd_taus_) taus.push_back(t * model.diameter);
    e.vsd = vsd(test, de, dg, c, options_.vsd_delta, taus);
  }

  const Catalog& catalog_;
  const EvalOptions& options_;
  const std::vector<double> vsd_taus_;  // fractions of the diameter
  CpuRenderer renderer_;
  std::map<int, std::vector<Eigen::Vector3d>> points_;
  std::map<int, std::vector<Pose>> symmetries_;
};

// The time figures from the per-image times (each image's largest estimate time) and their sums
// per scene.
void score_times(const std::vector<double>& image_times, const std::map<int, double>& scene_times, EvalReport& report) {
  report.images_timed = int(image_times.size());
  if (image_times.empty()) return;
  report.time_per_image_median = median(image_times);
  double sum = 0;
  for (double t : image_times) sum += t;
  report.time_per_image_mean = sum / double(image_times.size());
  std::vector<double> per_scene;
  for (const auto& kv : scene_times) per_scene.push_back(kv.second);
  report.time_per_scene_median = median(per_scene);
}

}  // namespace

EvalReport evaluate(const std::string& dataset_dir, const std::string& results_csv, const EvalOptions& options) {
  const fs::path root(dataset_dir);
  if (!fs::is_directory(root)) fail(SRP_E_NOT_FOUND, "dataset folder '" + dataset_dir + "' does not exist");
  const fs::path split = fs::is_directory(root / "test") ? root / "test" : root;
  CatalogOptions copts;
  copts.lod_triangles.clear();  // evaluation uses the full meshes only
  Catalog catalog = load_bop_models(find_models_dir(root), copts);
  EvalReport report;
  report.symmetries = apply_symmetry_source(options, catalog);
  for (const ObjectModel& o : catalog.objects) report.object_symmetry[o.id] = describe_symmetry(o);
  const Targets targets = read_targets(options.targets_file);
  report.targets_source = targets.empty() ? "visible instances" : "file " + options.targets_file;

  const DatasetImages loaded = load_images(split, catalog, options);
  const std::map<std::pair<int, int>, ImageData>& images = loaded.images;

  const std::vector<BopResult> results = read_results_csv(results_csv);
  const auto by_image = results_by_image(results, results_csv, dataset_dir, loaded, catalog);
  report.estimates = int(results.size());
  ImageMatcher matcher(catalog, options);
  std::vector<double> image_times;
  std::map<int, double> scene_times;

  for (const auto& [key, img] : images) {
    const auto image_targets = targets.find(key);
    if (!targets.empty() && image_targets == targets.end()) continue;  // not a target image: not scored
    const std::map<int, int>* image_targets_or_null = targets.empty() ? nullptr : &image_targets->second;
    ++report.images;
    std::vector<InstanceEval> inst(img.gt.size());
    for (size_t g = 0; g < img.gt.size(); ++g) {
      inst[g].scene_id = key.first, inst[g].im_id = key.second, inst[g].obj_id = img.gt[g].obj_id;
      inst[g].gt_index = int(g);
      inst[g].visib_fract = img.info[g].visib_fract_known ? img.info[g].visib_fract : -1.0;
      inst[g].diameter = catalog.find(img.gt[g].obj_id)->diameter;
    }
    const auto it = by_image.find(key);
    if (it != by_image.end()) {
      double t = -1;
      for (size_t r : it->second) t = std::max(t, results[r].time);
      if (t >= 0) {
        image_times.push_back(t);
        scene_times[key.first] += t;
      }
      matcher.match(img, results, it->second, image_targets_or_null, inst);
    }
    for (auto& e : inst)
      if (counts_as_visible(img.info[size_t(e.gt_index)], options.min_visib_fract) &&
          estimates_scored(image_targets_or_null, e.obj_id, 1) > 0)
        report.instances.push_back(std::move(e));
  }

  double width = 640;
  if (!images.empty() && images.begin()->second.camera.camera.width > 0) width = images.begin()->second.camera.camera.width;
  compute_recalls(report, width, matcher.vsd_taus().size());
  score_times(image_times, scene_times, report);
  return report;
}

std::string format_report(const EvalReport& r) {
  std::string s;
  char buf[256];
  std::snprintf(buf, sizeof buf, "targets %d (visib >= 0.1), matched %d, estimates %d, images %d\n", r.targets,
                r.matched, r.estimates, r.images);
  s += buf;
  s += "targets from: " + r.targets_source + "\n";
  s += "symmetries: " + r.symmetries;
  if (r.symmetries != "annotated") {
    std::string sep = " — ";
    for (const auto& [id, what] : r.object_symmetry)
      if (what != "none") s += sep + std::to_string(id) + ": " + what, sep = ", ";
  }
  s += "\n";
  s += "recall (te <= dt and re <= dtheta):\n          ";
  for (double th : r.grid_dtheta_deg) {
    std::snprintf(buf, sizeof buf, "%7.0f deg", th);
    s += buf;
  }
  s += "\n";
  for (size_t a = 0; a < r.grid_dt.size(); ++a) {
    std::snprintf(buf, sizeof buf, "  %4.0f cm ", r.grid_dt[a] * 100);
    s += buf;
    for (double v : r.grid[a]) {
      std::snprintf(buf, sizeof buf, "%11.3f", v);
      s += buf;
    }
    s += "\n";
  }
  std::snprintf(buf, sizeof buf, "AR %.3f  (AR_VSD %.3f, AR_MSSD %.3f, AR_MSPD %.3f)\n", r.ar, r.ar_vsd, r.ar_mssd, r.ar_mspd);
  s += buf;
  if (r.images_timed > 0) {
    std::snprintf(buf, sizeof buf, "time per image: median %.3f s, mean %.3f s; per scene: median %.3f s (%d images timed)\n",
                  r.time_per_image_median, r.time_per_image_mean, r.time_per_scene_median, r.images_timed);
    s += buf;
  } else {
    s += "time: not given in the CSV\n";
  }
  return s;
}

nlohmann::json report_to_json(const EvalReport& r, bool per_instance) {
  using nlohmann::json;
  json j;
  j["targets"] = r.targets, j["matched"] = r.matched, j["estimates"] = r.estimates, j["images"] = r.images;
  j["symmetries"] = r.symmetries;
  j["targets_from"] = r.targets_source;
  json per_object = json::object();
  for (const auto& [id, what] : r.object_symmetry) per_object[std::to_string(id)] = what;
  j["object_symmetries"] = per_object;
  json grid = json::array();
  for (size_t a = 0; a < r.grid_dt.size(); ++a)
    for (size_t b = 0; b < r.grid_dtheta_deg.size(); ++b)
      grid.push_back({{"dt_m", r.grid_dt[a]}, {"dtheta_deg", r.grid_dtheta_deg[b]}, {"recall", r.grid[a][b]}});
  j["grid"] = grid;
  j["ar"] = r.ar, j["ar_vsd"] = r.ar_vsd, j["ar_mssd"] = r.ar_mssd, j["ar_mspd"] = r.ar_mspd;
  j["time_per_image_median_s"] = r.time_per_image_median;
  j["time_per_image_mean_s"] = r.time_per_image_mean;
  j["time_per_scene_median_s"] = r.time_per_scene_median;
  if (per_instance) {
    json list = json::array();
    for (const auto& e : r.instances) {
      json i = {{"scene_id", e.scene_id}, {"im_id", e.im_id}, {"obj_id", e.obj_id}, {"gt_index", e.gt_index},
                {"visib_fract", e.visib_fract >= 0 ? json(e.visib_fract) : json()}, {"matched", e.matched}};
      if (e.matched) {
        i["te_m"] = e.te, i["re_deg"] = e.re_deg, i["mssd_m"] = e.mssd, i["mspd_px"] = e.mspd, i["vsd"] = e.vsd;
        i["score"] = e.score;
      }
      list.push_back(i);
    }
    j["instances"] = list;
  }
  return j;
}

}  // namespace srp::eval
