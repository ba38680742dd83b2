// The segment detector (see segment_detector.hpp): foreground above the table, regions cut at
// depth jumps and concave creases, small regions merged, each region measured and labelled.
#include "perceive/segment_detector.hpp"

#include "core/error.hpp"
#include "model/catalog.hpp"
#include "perceive/linemod_detector.hpp"
#include "perceive/table_plane.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <set>

namespace srp {
namespace {

constexpr int kNone = -1;

// The frame as points: camera-frame positions, depth, height above the table, foreground flag.
struct Cloud {
  int w = 0, h = 0;
  std::vector<Eigen::Vector3f> p;
  std::vector<float> z, height;
  std::vector<uint8_t> fg;
  size_t at(int x, int y) const { return size_t(y) * size_t(w) + size_t(x); }
};

Cloud make_cloud(const DepthImage& depth, const Camera& camera, const Pose& camera_from_table, double min_height,
                 double max_height) {
  Cloud c;
  c.w = depth.width, c.h = depth.height;
  const size_t n = depth.pixels.size();
  c.p.assign(n, Eigen::Vector3f::Zero());
  c.z.assign(n, 0.f);
  c.height.assign(n, 0.f);
  c.fg.assign(n, 0);
  const Pose table_from_camera = camera_from_table.inverse();
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x) {
      const size_t i = c.at(x, y);
      const float z = depth.pixels[i];
      if (!(z > 0) || !std::isfinite(z)) continue;
      const Eigen::Vector3d pt = camera.unproject(x, y, z);
      c.p[i] = pt.cast<float>();
      c.z[i] = z;
      const double hh = (table_from_camera * pt).z();
      c.height[i] = float(hh);
      c.fg[i] = hh > min_height && hh < max_height;
    }
  return c;
}

struct JumpTest {
  float per_m2 = 0, floor = 0;
  bool operator()(float za, float zb, float scale = 1.f) const {
    const float z = std::max(za, zb);
    return std::fabs(za - zb) > scale * std::max(floor, per_m2 * z * z);
  }
};

// Normals from the points normal_step pixels away (zero where a neighbour is missing or across a
// jump), facing the camera.
std::vector<Eigen::Vector3f> make_normals(const Cloud& c, int s, const JumpTest& jump) {
  std::vector<Eigen::Vector3f> n(c.p.size(), Eigen::Vector3f::Zero());
  for (int y = s; y < c.h - s; ++y)
    for (int x = s; x < c.w - s; ++x) {
      const size_t i = c.at(x, y);
      if (!c.fg[i]) continue;
      const size_t l = c.at(x - s, y), r = c.at(x + s, y), u = c.at(x, y - s), d = c.at(x, y + s);
      bool ok = true;
      for (size_t k : {l, r, u, d}) ok = ok && c.z[k] > 0 && !jump(c.z[k], c.z[i], float(s));
      if (!ok) continue;
      Eigen::Vector3f v = (c.p[r] - c.p[l]).cross(c.p[d] - c.p[u]);
      const float len = v.norm();
      if (len < 1e-12f) continue;
      v /= len;
      if (v.dot(c.p[i]) > 0) v = -v;
      n[i] = v;
    }
  return n;
}

// Pixels where the surface folds inwards: the normals s pixels either side (along x, y or a
// diagonal) meet concavely at more than the angle.
std::vector<uint8_t> concave_barrier(const Cloud& c, const std::vector<Eigen::Vector3f>& n, int s, double angle_deg,
                                     const JumpTest& jump) {
  std::vector<uint8_t> b(c.p.size(), 0);
  const float cos_max = float(std::cos(angle_deg * M_PI / 180.0));
  const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  for (int y = s; y < c.h - s; ++y)
    for (int x = s; x < c.w - s; ++x) {
      const size_t i = c.at(x, y);
      if (!c.fg[i]) continue;
      for (const auto& d : dirs) {
        const size_t p = c.at(x - s * d[0], y - s * d[1]), q = c.at(x + s * d[0], y + s * d[1]);
        if (!c.fg[p] || !c.fg[q] || n[p].isZero() || n[q].isZero()) continue;
        if (jump(c.z[p], c.z[i], float(s)) || jump(c.z[q], c.z[i], float(s))) continue;
        if (n[p].dot(n[q]) > cos_max) continue;
        if ((n[q] - n[p]).dot(c.p[q] - c.p[p]) < 0) {
          b[i] = 1;
          break;
        }
      }
    }
  return b;
}

// Visits the 4-neighbours of pixel i that are foreground and not across a jump.
template <class F>
void for_joined_neighbours(const Cloud& c, size_t i, const JumpTest& jump, F&& f) {
  const int x = int(i % size_t(c.w)), y = int(i / size_t(c.w));
  const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
  for (int k = 0; k < 4; ++k) {
    if (nx[k] < 0 || ny[k] < 0 || nx[k] >= c.w || ny[k] >= c.h) continue;
    const size_t j = c.at(nx[k], ny[k]);
    if (c.fg[j] && !jump(c.z[i], c.z[j])) f(j);
  }
}

// Regions: connected non-barrier foreground, then the barrier pixels grown in from the regions
// next to them, then whatever is left (cut off by jumps on every side) as regions of its own.
std::vector<int> grow_regions(const Cloud& c, const std::vector<uint8_t>& barrier, const JumpTest& jump, int& count) {
  std::vector<int> label(c.p.size(), kNone);
  count = 0;
  std::deque<size_t> queue;
  auto flood = [&](bool allow_barrier) {
    for (size_t s = 0; s < label.size(); ++s) {
      if (!c.fg[s] || label[s] != kNone || (!allow_barrier && barrier[s])) continue;
      label[s] = count;
      queue.push_back(s);
      while (!queue.empty()) {
        const size_t i = queue.front();
        queue.pop_front();
        for_joined_neighbours(c, i, jump, [&](size_t j) {
          if (label[j] == kNone && (allow_barrier || !barrier[j])) label[j] = count, queue.push_back(j);
        });
      }
      ++count;
    }
  };
  flood(false);
  for (size_t i = 0; i < label.size(); ++i)
    if (label[i] != kNone) queue.push_back(i);
  while (!queue.empty()) {
    const size_t i = queue.front();
    queue.pop_front();
    for_joined_neighbours(c, i, jump, [&](size_t j) {
      if (label[j] == kNone) label[j] = label[i], queue.push_back(j);
    });
  }
  flood(true);
  return label;
}

int find_root(std::vector<int>& parent, int a) {
  while (parent[size_t(a)] != a) a = parent[size_t(a)] = parent[size_t(parent[size_t(a)])];
  return a;
}

// Regions under min_pixels join the neighbour they share most border with (smallest first; a few
// passes, so a chain of fragments ends up in one object). Relabels `label` to the merged roots.
void merge_small(const Cloud& c, const JumpTest& jump, int min_pixels, int count, std::vector<int>& label) {
  std::vector<int> parent(static_cast<size_t>(count)), size(static_cast<size_t>(count), 0);
  std::iota(parent.begin(), parent.end(), 0);
  for (int l : label)
    if (l != kNone) ++size[size_t(l)];
  for (int pass = 0; pass < 3; ++pass) {
    std::map<std::pair<int, int>, int> border;  // (small root, neighbour root) -> shared pixel edges
    for (size_t i = 0; i < label.size(); ++i) {
      if (label[i] == kNone) continue;
      const int a = find_root(parent, label[i]);
      if (size[size_t(a)] >= min_pixels) continue;
      for_joined_neighbours(c, i, jump, [&](size_t j) {
        const int b = find_root(parent, label[j]);
        if (b != a) ++border[{a, b}];
      });
    }
    if (border.empty()) break;
    std::vector<int> order;
    for (int r = 0; r < count; ++r)
      if (find_root(parent, r) == r && size[size_t(r)] < min_pixels) order.push_back(r);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return size[size_t(a)] < size[size_t(b)]; });
    bool merged = false;
    for (int a : order) {
      int best = kNone, best_count = 0;
      for (auto it = border.lower_bound({a, INT32_MIN}); it != border.end() && it->first.first == a; ++it)
        if (it->second > best_count) best = it->first.second, best_count = it->second;
      if (best == kNone) continue;
      const int ra = find_root(parent, a), rb = find_root(parent, best);
      if (ra == rb) continue;
      parent[size_t(ra)] = rb;
      size[size_t(rb)] += size[size_t(ra)];
      merged = true;
    }
    if (!merged) break;
  }
  for (int& l : label)
    if (l != kNone) l = find_root(parent, l);
}

double percentile(std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

struct Measured {
  Proposal proposal;
  double top = 0;          // above the table
  bool on_table = false;   // its base is near the table
  Eigen::Vector2d major{1, 0};  // the footprint's long axis in the table plane
};

// Box, pixel count and table-frame extent of one region's pixels.
Measured measure(const Cloud& c, const std::vector<size_t>& pixels, const Pose& table_from_camera, double min_height) {
  Measured m;
  Proposal& p = m.proposal;
  int x0 = c.w, y0 = c.h, x1 = -1, y1 = -1;
  std::vector<double> hs;
  std::vector<Eigen::Vector2d> xy;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (size_t i : pixels) {
    const int x = int(i % size_t(c.w)), y = int(i / size_t(c.w));
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    const Eigen::Vector3d q = table_from_camera * c.p[i].cast<double>();
    hs.push_back(q.z());
    xy.push_back(q.head<2>());
    mean += q.head<2>();
  }
  p.box = {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  p.pixels = int(pixels.size());
  mean /= double(std::max<size_t>(1, xy.size()));
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& v : xy) cov += (v - mean) * (v - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  double len[2];
  Eigen::Vector2d centre = mean;
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector2d axis = es.eigenvectors().col(1 - a);  // major first
    std::vector<double> proj;
    for (const auto& v : xy) proj.push_back(axis.dot(v - mean));
    const double lo = percentile(proj, 0.02), hi = percentile(proj, 0.98);
    len[a] = hi - lo;
    centre += axis * 0.5 * (lo + hi);
    if (a == 0) m.major = axis;
  }
  m.top = percentile(hs, 0.98);
  const double base = percentile(hs, 0.02);
  m.on_table = base < min_height + 0.02;
  p.extent = {std::max(0.0, m.on_table ? m.top : m.top - base), len[0], len[1]};
  p.centre = {centre.x(), centre.y(), m.top};
  return m;
}

// Whether region a lies inside region b's footprint no higher than b's top: the floor and far
// inner wall of a bowl or mug, which its near rim cuts off by a depth jump. (An object standing
// on another is higher than its support, and one beside another has its centre outside it.)
bool inside_of(const Measured& a, const Measured& b) {
  const Eigen::Vector2d d = a.proposal.centre.head<2>() - b.proposal.centre.head<2>();
  const Eigen::Vector2d minor(-b.major.y(), b.major.x());
  const Eigen::Vector3d& e = b.proposal.extent;
  return a.proposal.pixels < b.proposal.pixels && a.top <= b.top + 0.01 && std::fabs(d.dot(b.major)) < 0.5 * e[1] &&
         std::fabs(d.dot(minor)) < 0.5 * e[2] && a.proposal.extent[1] <= e[1] + 0.01;
}

// Regions inside another's footprint and below its top join it (inside_of), largest hosts first.
void merge_contained(const Cloud& c, const Pose& table_from_camera, double min_height,
                     std::map<int, std::vector<size_t>>& regions) {
  std::map<int, Measured> m;
  for (const auto& [id, px] : regions)
    if (px.size() >= 20) m[id] = measure(c, px, table_from_camera, min_height);
  std::vector<int> hosts;
  for (const auto& kv : m) hosts.push_back(kv.first);
  std::stable_sort(hosts.begin(), hosts.end(),
                   [&](int a, int b) { return m[a].proposal.pixels > m[b].proposal.pixels; });
  std::set<int> merged;
  for (int b : hosts) {
    if (merged.count(b)) continue;
    for (int a : hosts) {
      if (a == b || merged.count(a) || !inside_of(m[a], m[b])) continue;
      std::vector<size_t>& host = regions[b];
      host.insert(host.end(), regions[a].begin(), regions[a].end());
      regions.erase(a);
      merged.insert(a);
    }
  }
}

std::string mm(double metres) { return std::to_string(int(std::lround(metres * 1000))); }

}  // namespace

void check_segment_options(const SegmentOptions& o, const std::string& prefix) {
  auto bad = [&](const std::string& field, const std::string& why) { fail(SRP_E_INVALID_ARG, prefix + field + ": " + why); };
  auto finite_in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!finite_in(o.min_height, 0, 1)) bad("min_height", "must be in [0, 1] metres");
  if (!finite_in(o.depth_jump, 1e-4, 1)) bad("depth_jump", "must be in [0.0001, 1] (metres per metre squared)");
  if (!finite_in(o.min_depth_jump, 1e-4, 1)) bad("min_depth_jump", "must be in [0.0001, 1] metres");
  if (!(std::isfinite(o.concave_angle_deg) && o.concave_angle_deg > 0 && o.concave_angle_deg < 180))
    bad("concave_angle_deg", "must be in (0, 180) degrees");
  if (o.normal_step < 1 || o.normal_step > 16) bad("normal_step", "must be in [1, 16] pixels");
  if (o.min_pixels < 1 || o.min_pixels > 1000000) bad("min_pixels", "must be in [1, 1000000]");
  if (!finite_in(o.max_size_factor, 1, 100)) bad("max_size_factor", "must be in [1, 100]");
  if (o.top_k < 1 || o.top_k > 64) bad("top_k", "must be in [1, 64]");
  if (!(std::isfinite(o.min_label_score) && o.min_label_score > 0 && o.min_label_score < 1))
    bad("min_label_score", "must be in (0, 1)");
  if (o.max_proposals < 1 || o.max_proposals > 1000) bad("max_proposals", "must be in [1, 1000]");
}

SegmentDetector::SegmentDetector(const Catalog& catalog, const SegmentOptions& options)
    : options_(options), labeller_(catalog) {
  check_segment_options(options);
  if (catalog.objects.empty()) fail(SRP_E_INVALID_ARG, "catalog: has no objects");
  catalog_fingerprint_ = srp::catalog_fingerprint(catalog);
  min_object_side_ = 1e300;
  for (const ObjectModel& m : catalog.objects) {
    max_object_size_ = std::max(max_object_size_, m.bbox.sizes().maxCoeff());
    min_object_side_ = std::min(min_object_side_, m.bbox.sizes().minCoeff());
  }
}

SegmentResult SegmentDetector::segment(const DepthImage& depth, const Camera& camera,
                                       const std::optional<Pose>& camera_from_table) const {
  if (depth.width != camera.width || depth.height != camera.height ||
      depth.pixels.size() != size_t(depth.width) * size_t(depth.height))
    fail(SRP_E_INVALID_ARG, "depth: " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                                " does not match the camera's " + std::to_string(camera.width) + "x" +
                                std::to_string(camera.height));
  const SegmentOptions& o = options_;
  SegmentResult res;
  if (camera_from_table) {
    res.camera_from_table = *camera_from_table;
  } else {
    TablePlaneOptions tpo;
    tpo.seed = o.seed;
    res.camera_from_table = fit_table_plane(depth, camera, tpo).camera_from_table;
    res.table_fitted = true;
  }
  const double max_size = max_object_size_ * o.max_size_factor;
  const Cloud cloud = make_cloud(depth, camera, res.camera_from_table, o.min_height, max_size);
  const JumpTest jump{float(o.depth_jump), float(o.min_depth_jump)};
  const std::vector<Eigen::Vector3f> normals = make_normals(cloud, o.normal_step, jump);
  const std::vector<uint8_t> barrier = concave_barrier(cloud, normals, o.normal_step, o.concave_angle_deg, jump);
  int count = 0;
  std::vector<int> label = grow_regions(cloud, barrier, jump, count);
  const int min_pixels =
      std::max(1, int(std::lround(o.min_pixels * double(depth.width) * depth.height / (640.0 * 480.0))));
  merge_small(cloud, jump, min_pixels, count, label);

  std::map<int, std::vector<size_t>> regions;
  for (size_t i = 0; i < label.size(); ++i)
    if (label[i] != kNone) regions[label[i]].push_back(i);
  const Pose table_from_camera = res.camera_from_table.inverse();
  merge_contained(cloud, table_from_camera, o.min_height, regions);
  const double flat = std::max(o.min_height + 0.005, 0.6 * min_object_side_);
  std::vector<std::pair<Proposal, const std::vector<size_t>*>> kept, dropped;
  for (const auto& [id, pixels] : regions) {
    Measured m = measure(cloud, pixels, table_from_camera, o.min_height);
    Proposal& p = m.proposal;
    const Eigen::Vector3d& e = p.extent;
    if (p.pixels < min_pixels) {
      p.dropped = "too small: " + std::to_string(p.pixels) + " pixels (min_pixels " + std::to_string(min_pixels) + ")";
    } else if (m.top < flat) {
      p.dropped = "too flat: " + mm(m.top) + " mm above the table (below " + mm(flat) + " mm)";
    } else if (e.maxCoeff() > max_size) {
      p.dropped = "too large: " + mm(e[0]) + " x " + mm(e[1]) + " x " + mm(e[2]) + " mm, the largest catalog object " +
                  mm(max_object_size_) + " mm";
    } else {
      // A base above the table may be a support (stacked) or an occluder in front: both heights.
      p.scores = labeller_.top_labels(e, o.top_k, o.min_label_score);
      if (!m.on_table) {
        const std::map<int, double> from_table =
            labeller_.top_labels({m.top, e[1], e[2]}, o.top_k, o.min_label_score);
        for (const auto& [k, s] : from_table) p.scores[k] = std::max(p.scores[k], s);
        while (int(p.scores.size()) > o.top_k)  // keep the top_k of the union
          p.scores.erase(std::min_element(p.scores.begin(), p.scores.end(), [](const auto& a, const auto& b) {
            return a.second != b.second ? a.second < b.second : a.first > b.first;
          }));
      }
      if (p.scores.empty())
        p.dropped = "no catalog object fits its extent " + mm(e[0]) + " x " + mm(e[1]) + " x " + mm(e[2]) + " mm";
    }
    (p.dropped.empty() ? kept : dropped).push_back({p, &pixels});
  }
  auto best = [](const Proposal& p) {
    double s = 0;
    for (const auto& kv : p.scores) s = std::max(s, kv.second);
    return s;
  };
  std::stable_sort(kept.begin(), kept.end(), [&](const auto& a, const auto& b) {
    const double sa = best(a.first), sb = best(b.first);
    return sa != sb ? sa > sb : a.first.pixels > b.first.pixels;
  });
  if (int(kept.size()) > o.max_proposals) {
    // The largest max_proposals stay; the rest are dropped with the reason.
    std::vector<size_t> by_size(kept.size());
    std::iota(by_size.begin(), by_size.end(), 0);
    std::stable_sort(by_size.begin(), by_size.end(),
                     [&](size_t a, size_t b) { return kept[a].first.pixels > kept[b].first.pixels; });
    std::vector<uint8_t> stays(kept.size(), 0);
    for (int k = 0; k < o.max_proposals; ++k) stays[by_size[size_t(k)]] = 1;
    std::vector<std::pair<Proposal, const std::vector<size_t>*>> still;
    for (size_t k = 0; k < kept.size(); ++k) {
      if (stays[k]) {
        still.push_back(kept[k]);
        continue;
      }
      kept[k].first.dropped = "beyond max_proposals (" + std::to_string(o.max_proposals) + ")";
      dropped.push_back(kept[k]);
    }
    kept.swap(still);
  }
  res.segments = LabelImage(depth.width, depth.height, -1);
  for (size_t k = 0; k < kept.size(); ++k) {
    for (size_t i : *kept[k].second) res.segments.pixels[i] = int32_t(k);
    res.kept.push_back(kept[k].first);
  }
  for (size_t k = 0; k < dropped.size(); ++k) {
    for (size_t i : *dropped[k].second) res.segments.pixels[i] = -2 - int32_t(k);
    res.dropped.push_back(dropped[k].first);
  }
  return res;
}

std::vector<Detection> SegmentDetector::to_detections(const SegmentResult& result) {
  std::vector<Detection> out;
  for (const Proposal& p : result.kept) out.push_back({p.box, p.scores});
  return out;
}

}  // namespace srp
