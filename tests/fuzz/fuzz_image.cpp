// Image views through the C ABI: a frame of random size, stride, format, depth scale, intrinsics and
// table pose goes through srp_frame_validate and, when valid and small, srp_estimate (a tiny particle
// filter); intrinsics, ROI, output size and poses from the input drive srp_render over a background.
// Oracle: no crash or sanitizer report, every status documented (never SRP_E_INTERNAL), a non-empty
// message on failure, and sane outputs on success (labels in [-1, count), depth finite and >= 0).
#include <srp/srp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

srp_catalog* g_catalog = nullptr;

struct Input {
  const uint8_t* p;
  size_t n;
  template <class T>
  T get() {
    T v{};
    if (n >= sizeof v) {
      std::memcpy(&v, p, sizeof v);
      p += sizeof v;
      n -= sizeof v;
    }
    return v;
  }
  // A double that is usually reasonable: raw bits (NaN, inf, denormals, huge) one time in four.
  double number(double lo, double hi) {
    const uint8_t mode = get<uint8_t>();
    if (mode % 4 == 0) return get<double>();
    return lo + (hi - lo) * (get<uint16_t>() / 65535.0);
  }
};

void check(srp_status s, const char* what, bool may_be_too_small = false) {
  const bool documented = s == SRP_OK || s == SRP_E_INVALID_ARG || s == SRP_E_NOT_FOUND || s == SRP_E_NO_SOLUTION ||
                          (may_be_too_small && s == SRP_E_BUFFER_TOO_SMALL);
  if (!documented) {
    std::fprintf(stderr, "%s returned %d (%s): %s\n", what, int(s), srp_status_str(s), srp_last_error());
    std::abort();
  }
  if (s != SRP_OK && srp_last_error()[0] == '\0') {
    std::fprintf(stderr, "%s failed with an empty message\n", what);
    std::abort();
  }
}

srp_pose pose_from(Input& in) {
  srp_pose p;
  p.p[0] = in.number(-0.3, 0.3);
  p.p[1] = in.number(-0.3, 0.3);
  p.p[2] = in.number(-0.2, 2.0);
  for (double& q : p.q) q = in.number(-1, 1);
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* tmp = std::getenv("TMPDIR");
  static const std::string dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/srp-fuzz-image-" + std::to_string(::getpid());
  if (srp_tableware_write(dir.c_str(), &g_catalog) != SRP_OK) {
    std::fprintf(stderr, "fuzz_image: tableware: %s\n", srp_last_error());
    std::abort();
  }
  std::atexit([] {
    srp_catalog_destroy(g_catalog);
    const std::string cmd = "rm -rf '" + dir + "'";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "fuzz_image: could not remove %s\n", dir.c_str());
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Input in{data, size};
  const uint8_t flags = in.get<uint8_t>();
  srp_frame f;
  srp_frame_init(&f);
  // Sizes: mostly small, sometimes anything (0, negative, 100000, INT32_MIN).
  const bool raw_size = (flags & 1) != 0;
  const int32_t w = raw_size ? in.get<int32_t>() : int32_t(in.get<uint8_t>() % 96);
  const int32_t h = raw_size ? in.get<int32_t>() : int32_t(in.get<uint8_t>() % 96);
  f.depth.format = (flags & 2) ? SRP_DEPTH_F32 : (flags & 4) ? SRP_DEPTH_U16 : int32_t(in.get<int8_t>());
  const int bpp = f.depth.format == SRP_DEPTH_F32 ? 4 : 2;
  f.depth.width = w;
  f.depth.height = h;
  f.depth.stride_bytes = int32_t(int64_t(w) * bpp + in.get<int8_t>());  // sometimes short of a row
  f.depth.depth_scale = (flags & 8) ? in.get<double>() : 0.001;
  f.intrinsics.width = (flags & 16) ? in.get<int32_t>() : w;
  f.intrinsics.height = (flags & 16) ? in.get<int32_t>() : h;
  f.intrinsics.fx = in.number(1, 2000);
  f.intrinsics.fy = in.number(1, 2000);
  f.intrinsics.cx = in.number(-10, 200);
  f.intrinsics.cy = in.number(-10, 200);
  f.has_camera_from_table = (flags & 32) ? int32_t(in.get<uint8_t>() % 3) : 0;
  if (f.has_camera_from_table) f.camera_from_table = pose_from(in);
  const bool with_color = (flags & 64) != 0;
  std::vector<uint8_t> color;
  if (with_color) {
    f.color.width = (flags & 128) ? in.get<int32_t>() : w;
    f.color.height = h;
    f.color.stride_bytes = int32_t(int64_t(f.color.width) * 3 + in.get<int8_t>());
    f.color.format = int32_t(in.get<uint8_t>() % 3);
  }

  // The buffers hold what the views claim (the caller's side of the contract), when that is small.
  const int64_t depth_bytes = w > 0 && h > 0 && f.depth.stride_bytes > 0 ? int64_t(f.depth.stride_bytes) * h : 0;
  const int64_t color_bytes = with_color && f.color.width > 0 && f.color.height > 0 && f.color.stride_bytes > 0
                                  ? int64_t(f.color.stride_bytes) * f.color.height
                                  : 0;
  const bool small = depth_bytes > 0 && depth_bytes <= (1 << 20) && color_bytes <= (1 << 20);
  std::vector<uint8_t> pixels(small ? size_t(depth_bytes) : 1);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = in.n ? in.p[i % in.n] : uint8_t(i * 131);
  f.depth.data = pixels.data();
  if (with_color) {
    color.assign(small ? size_t(std::max<int64_t>(color_bytes, 1)) : 1, 200);
    f.color.data = color.data();
  }

  srp_clear_error();
  const srp_status valid = srp_frame_validate(&f);
  check(valid, "srp_frame_validate");
  if (valid == SRP_OK && !small) {
    std::fprintf(stderr, "srp_frame_validate accepted %dx%d (stride %d) that this harness did not allocate\n", w, h,
                 f.depth.stride_bytes);
    std::abort();  // only possible when sizes > 16384 slipped through
  }

  // srp_estimate on small valid frames, with a tiny filter.
  if (valid == SRP_OK && int64_t(w) * h <= 48 * 48) {
    srp_detection det{};
    det.x = in.number(-20, 60);
    det.y = in.number(-20, 60);
    det.width = in.number(0.5, 60);
    det.height = in.number(0.5, 60);
    det.label = 1 + in.get<uint8_t>() % 8;  // 8 is not in the catalog
    det.score = in.number(0, 1);
    srp_estimate_options o;
    srp_estimate_options_init(&o);
    o.particles = 2;
    o.iterations = 2;
    o.threads = 1;
    o.max_hypotheses = 2;
    o.mode = in.get<uint8_t>() % 2;
    srp_scene* scene = nullptr;
    srp_clear_error();
    check(srp_estimate(g_catalog, &f, &det, 1, 1, &o, &scene), "srp_estimate");
    srp_scene_destroy(scene);
  }

  // srp_render with the frame's intrinsics, an ROI and an output size, over a background.
  {
    srp_render_options o;
    srp_render_options_init(&o);
    o.threads = 1;
    o.lod = in.get<uint8_t>() % 4;
    if (in.get<uint8_t>() & 1) {
      o.roi_x = in.get<int16_t>();
      o.roi_y = in.get<int16_t>();
      o.roi_width = in.get<int16_t>();
      o.roi_height = in.get<int16_t>();
      o.out_width = in.get<int8_t>();
      o.out_height = in.get<int8_t>();
    }
    srp_placement placements[2];
    const size_t count = in.get<uint8_t>() % 3;
    for (size_t i = 0; i < count; ++i) {
      placements[i].object_id = 1 + in.get<uint8_t>() % 8;
      placements[i].camera_from_object = pose_from(in);
    }
    constexpr size_t kCapacity = 128 * 128;
    std::vector<float> depth(kCapacity), background(kCapacity);
    std::vector<int32_t> labels(kCapacity, -1);
    for (size_t i = 0; i < kCapacity; ++i) {
      float v = 0;
      if (in.n >= 4) std::memcpy(&v, in.p + (4 * i) % (in.n - 3), 4);
      background[i] = v;
    }
    srp_render_output out{};
    out.depth = depth.data();
    out.depth_capacity = kCapacity;
    out.labels = labels.data();
    out.labels_capacity = kCapacity;
    out.background_depth = (flags & 2) ? background.data() : nullptr;
    srp_clear_error();
    const srp_status s = srp_render(g_catalog, &f.intrinsics, placements, count, &o, &out);
    check(s, "srp_render", true);
    if (s == SRP_OK)
      for (size_t i = 0; i < kCapacity; ++i) {
        if (labels[i] < -1 || labels[i] >= int32_t(count) || !(depth[i] >= 0) || !std::isfinite(depth[i])) {
          std::fprintf(stderr, "srp_render output %zu: label %d, depth %g\n", i, labels[i], double(depth[i]));
          std::abort();
        }
      }
  }
  return 0;
}
