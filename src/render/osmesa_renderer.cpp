// OSMesa reference renderer. See renderer.hpp for the contract and osmesa_renderer.hpp for the shape.
//
// How the contract maps onto OpenGL:
//  - Image row v is drawn into GL window row v (no flip): the projection sends pixel centre (u, v) to
//    window coordinates (u + 0.5, v + 0.5), where GL samples, and glReadPixels returns window row 0
//    first, which is then image row 0. Because this mirrors y relative to a y-up window, a triangle
//    that is counter-clockwise seen from outside appears clockwise in window space, so the front
//    face is GL_CW (checked by tests/test_osmesa_renderer.cpp).
//  - Depth is linear view-space z written to an R32F colour attachment (perspective-correct
//    interpolation of z is exact for planar triangles), the label to an R32I attachment; a 32-bit
//    float depth renderbuffer does the visibility test. The clip-space z maps [near_plane,
//    far_plane] to [-1, 1] so GL's own clipping does the near-plane clip.
//  - Compositing over the caller's buffers is done on the CPU after read-back (nearer wins, 0 =
//    empty), which is exactly the contract and avoids uploading the incoming depth.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include "render/osmesa_renderer.hpp"

#include "core/error.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace srp {
namespace {

// OSMesa makes a context current per thread and llvmpipe is not safe to drive from two threads at
// once through different contexts sharing process state, so every GL call in this file runs under
// this lock.
std::mutex& gl_mutex() {
  static std::mutex m;
  return m;
}

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 clip_from_object;   // projection * camera_from_object
uniform vec4 z_from_object;      // third row of camera_from_object: view-space z
out float view_z;
void main() {
  vec4 p = vec4(position, 1.0);
  view_z = dot(z_from_object, p);
  gl_Position = clip_from_object * p;
}
)";

const char* kFragmentShader = R"(#version 330 core
in float view_z;
uniform int label;
layout(location = 0) out float out_z;
layout(location = 1) out int out_label;
void main() {
  out_z = view_z;
  out_label = label;
}
)";

[[noreturn]] void backend_fail(const std::string& what) {
  fail(SRP_E_BACKEND, "OsmesaRenderer: " + what);
}

GLuint compile_shader(GLenum type, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[1024] = {0};
    glGetShaderInfoLog(shader, sizeof(log) - 1, nullptr, log);
    glDeleteShader(shader);
    backend_fail(std::string(name) + " shader failed to compile: " + log);
  }
  return shader;
}

// A cheap fingerprint of a mesh's contents: up to 64 evenly spaced vertices and triangles. Together
// with the address and the sizes it keys the upload cache, so that a mesh freed and another one
// allocated at the same address is (almost always) noticed. It is not a full hash: mutating a mesh
// in place while a renderer caches it is not supported.
uint64_t fingerprint(const Mesh& mesh) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  auto mix = [&h](const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  const size_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
  const size_t sv = nv > 64 ? nv / 64 : 1, st = nt > 64 ? nt / 64 : 1;
  for (size_t i = 0; i < nv; i += sv) mix(mesh.vertices[i].data(), sizeof(float) * 3);
  for (size_t i = 0; i < nt; i += st) mix(mesh.triangles[i].data(), sizeof(uint32_t) * 3);
  return h;
}

}  // namespace

struct OsmesaRenderer::Impl {
  struct GpuMesh {
    GLuint vao = 0, vbo = 0, ibo = 0;
    GLsizei index_count = 0;
    size_t num_vertices = 0, num_triangles = 0;
    uint64_t print = 0;
    uint64_t last_used = 0;
  };

  OSMesaContext context = nullptr;
  std::array<uint8_t, 4 * 4 * 4> client_buffer{};  // OSMesaMakeCurrent needs one; we draw to an FBO
  GLuint program = 0;
  GLint loc_clip = -1, loc_z = -1, loc_label = -1;
  GLuint fbo = 0, rb_z = 0, rb_label = 0, rb_depth = 0;
  int fbo_width = 0, fbo_height = 0;
  GLint max_size = 0;
  std::unordered_map<const Mesh*, GpuMesh> meshes;
  uint64_t frame = 0;
  std::vector<float> read_z;       // read-back scratch, grown once per resolution
  std::vector<int32_t> read_label;

  static constexpr size_t kMaxCachedMeshes = 256;

  void make_current() {
    if (!OSMesaMakeCurrent(context, client_buffer.data(), GL_UNSIGNED_BYTE, 4, 4))
      backend_fail("OSMesaMakeCurrent failed");
  }

  // Makes the context current for one call and releases it afterwards, so that no thread keeps a
  // pointer to a context that another thread may destroy (Mesa flushes the previous current
  // context when a thread makes a new one current).
  struct Current {
    explicit Current(Impl& im) { im.make_current(); }
    ~Current() { OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }
    Current(const Current&) = delete;
    Current& operator=(const Current&) = delete;
  };

  void create() {
    // llvmpipe's worker threads only cost time for the small renders this library does; respect a
    // value the user set.
    setenv("LP_NUM_THREADS", "0", 0);
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context) backend_fail("OSMesaCreateContextAttribs (OpenGL 3.3 core) returned no context");
    const Current current(*this);
    if (!glGetString(GL_VERSION))
      backend_fail("glGetString(GL_VERSION) is NULL: is libGL linked before libOSMesa?");

    const GLuint vs = compile_shader(GL_VERTEX_SHADER, kVertexShader, "vertex");
    const GLuint fs = compile_shader(GL_FRAGMENT_SHADER, kFragmentShader, "fragment");
    program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
      char log[1024] = {0};
      glGetProgramInfoLog(program, sizeof(log) - 1, nullptr, log);
      backend_fail(std::string("shader program failed to link: ") + log);
    }
    loc_clip = glGetUniformLocation(program, "clip_from_object");
    loc_z = glGetUniformLocation(program, "z_from_object");
    loc_label = glGetUniformLocation(program, "label");
    if (loc_clip < 0 || loc_z < 0 || loc_label < 0) backend_fail("shader uniforms not found");

    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &rb_z);
    glGenRenderbuffers(1, &rb_label);
    glGenRenderbuffers(1, &rb_depth);
    check_gl("context setup");
  }

  void destroy() {
    if (!context) return;
    {
      const Current current(*this);
      for (auto& [mesh, g] : meshes) release(g);
      meshes.clear();
      glDeleteRenderbuffers(1, &rb_z);
      glDeleteRenderbuffers(1, &rb_label);
      glDeleteRenderbuffers(1, &rb_depth);
      glDeleteFramebuffers(1, &fbo);
      if (program) glDeleteProgram(program);
    }
    OSMesaDestroyContext(context);
    context = nullptr;
  }

  static void release(GpuMesh& g) {
    glDeleteVertexArrays(1, &g.vao);
    glDeleteBuffers(1, &g.vbo);
    glDeleteBuffers(1, &g.ibo);
  }

  void check_gl(const char* stage) {
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) backend_fail(std::string("OpenGL error 0x") + hex(err) + " during " + stage);
  }
  static std::string hex(unsigned v) {
    char buf[16];
    std::snprintf(buf, sizeof(buf), "%04x", v);
    return buf;
  }

  void resize(int width, int height) {
    if (width == fbo_width && height == fbo_height) return;
    if (width > max_size || height > max_size)
      fail(SRP_E_INVALID_ARG, "OsmesaRenderer::render: camera " + std::to_string(width) + "x" +
                                  std::to_string(height) + " exceeds the renderbuffer limit " +
                                  std::to_string(max_size));
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_z);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_z);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_label);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R32I, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, rb_label);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb_depth);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      backend_fail("framebuffer incomplete (status 0x" + hex(status) + ") at " + std::to_string(width) +
                   "x" + std::to_string(height));
    check_gl("framebuffer setup");
    fbo_width = width;
    fbo_height = height;
    const size_t n = size_t(width) * size_t(height);
    read_z.resize(n);
    read_label.resize(n);
  }

  const GpuMesh& upload(const Mesh& mesh, size_t item) {
    const uint64_t print = fingerprint(mesh);
    auto it = meshes.find(&mesh);
    if (it != meshes.end()) {
      GpuMesh& g = it->second;
      if (g.num_vertices == mesh.vertices.size() && g.num_triangles == mesh.triangles.size() &&
          g.print == print) {
        g.last_used = frame;
        return g;
      }
      release(g);
      meshes.erase(it);
    }
    // Out-of-range indices would make GL read outside the vertex buffer: check once per upload.
    const size_t nv = mesh.vertices.size();
    for (const auto& t : mesh.triangles)
      if (t[0] >= nv || t[1] >= nv || t[2] >= nv)
        fail(SRP_E_INVALID_ARG, "OsmesaRenderer::render: items[" + std::to_string(item) +
                                    "].mesh has a triangle index out of range (" +
                                    std::to_string(nv) + " vertices)");
    if (mesh.triangles.size() * 3 > size_t(INT32_MAX))
      fail(SRP_E_INVALID_ARG, "OsmesaRenderer::render: items[" + std::to_string(item) + "].mesh is too large");
    if (meshes.size() >= kMaxCachedMeshes) evict_oldest();

    GpuMesh g;
    g.num_vertices = nv;
    g.num_triangles = mesh.triangles.size();
    g.index_count = GLsizei(mesh.triangles.size() * 3);
    g.print = print;
    g.last_used = frame;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    // Eigen::Vector3f is three packed floats, std::array<uint32_t, 3> three packed indices.
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "packed vertices");
    static_assert(sizeof(std::array<uint32_t, 3>) == 3 * sizeof(uint32_t), "packed triangles");
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(nv * sizeof(Eigen::Vector3f)), mesh.vertices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
    glGenBuffers(1, &g.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.triangles.size() * sizeof(mesh.triangles[0])),
                 mesh.triangles.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    check_gl("mesh upload");
    return meshes.emplace(&mesh, g).first->second;
  }

  void evict_oldest() {
    auto oldest = meshes.begin();
    for (auto it = meshes.begin(); it != meshes.end(); ++it)
      if (it->second.last_used < oldest->second.last_used) oldest = it;
    release(oldest->second);
    meshes.erase(oldest);
  }
};

OsmesaRenderer::OsmesaRenderer() : impl_(std::make_unique<Impl>()) {
  std::lock_guard<std::mutex> lock(gl_mutex());
  try {
    impl_->create();
  } catch (...) {
    impl_->destroy();
    throw;
  }
}

OsmesaRenderer::~OsmesaRenderer() {
  std::lock_guard<std::mutex> lock(gl_mutex());
  try {
    impl_->destroy();
  } catch (...) {
    // A destructor must not throw; the context is gone with the process at worst.
  }
}

void OsmesaRenderer::render(const Camera& camera, const RenderItem* items, size_t count, float* depth,
                            int32_t* labels) {
  const char* fn = "OsmesaRenderer::render: ";
  if (!(camera.width > 0 && camera.height > 0))
    fail(SRP_E_INVALID_ARG, std::string(fn) + "camera width/height must be positive");
  if (!(std::isfinite(camera.fx) && std::isfinite(camera.fy) && camera.fx > 0 && camera.fy > 0 &&
        std::isfinite(camera.cx) && std::isfinite(camera.cy)))
    fail(SRP_E_INVALID_ARG, std::string(fn) + "camera fx/fy must be positive and cx/cy finite");
  if (!depth || !labels) fail(SRP_E_INVALID_ARG, std::string(fn) + "depth and labels must not be NULL");
  if (count > 0 && !items) fail(SRP_E_INVALID_ARG, std::string(fn) + "items is NULL with count > 0");
  bool any = false;
  for (size_t i = 0; i < count; ++i) {
    if (!items[i].mesh) fail(SRP_E_INVALID_ARG, std::string(fn) + "items[" + std::to_string(i) + "].mesh is NULL");
    if (!items[i].camera_from_object.matrix().allFinite())
      fail(SRP_E_INVALID_ARG, std::string(fn) + "items[" + std::to_string(i) + "].camera_from_object is not finite");
    any = any || !items[i].mesh->triangles.empty();
  }
  if (!any) return;  // nothing to draw: the buffers stay as they are

  std::lock_guard<std::mutex> lock(gl_mutex());
  Impl& im = *impl_;
  const Impl::Current current(im);
  ++im.frame;
  const int w = camera.width, h = camera.height;
  im.resize(w, h);

  // Projection from camera space (x right, y down, z forward) to GL clip space with pixel centre
  // (u, v) at window (u + 0.5, v + 0.5): x_ndc = (2 (fx x / z + cx) + 1) / W - 1, likewise y; clip
  // w = z; clip z maps [near, far] to [-1, 1].
  const double n = DepthRenderer::near_plane, f = DepthRenderer::far_plane;
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = 2.0 * camera.fx / w;
  proj(0, 2) = (2.0 * camera.cx + 1.0) / w - 1.0;
  proj(1, 1) = 2.0 * camera.fy / h;
  proj(1, 2) = (2.0 * camera.cy + 1.0) / h - 1.0;
  proj(2, 2) = (f + n) / (f - n);
  proj(2, 3) = -2.0 * f * n / (f - n);
  proj(3, 2) = 1.0;

  glBindFramebuffer(GL_FRAMEBUFFER, im.fbo);
  const GLenum draw_buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, draw_buffers);
  glViewport(0, 0, w, h);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CW);  // image y is down: see the note at the top of this file
  const GLfloat clear_z[4] = {0, 0, 0, 0};
  const GLint clear_label[4] = {-1, 0, 0, 0};
  const GLfloat clear_depth = 1.0f;
  glClearBufferfv(GL_COLOR, 0, clear_z);
  glClearBufferiv(GL_COLOR, 1, clear_label);
  glClearBufferfv(GL_DEPTH, 0, &clear_depth);
  glUseProgram(im.program);

  for (size_t i = 0; i < count; ++i) {
    const RenderItem& item = items[i];
    if (item.mesh->triangles.empty()) continue;
    const Impl::GpuMesh& g = im.upload(*item.mesh, i);
    const Eigen::Matrix4d view = item.camera_from_object.matrix().cast<double>();
    const Eigen::Matrix4f clip = (proj * view).cast<float>();
    const Eigen::Vector4f zrow = view.row(2).transpose().cast<float>();
    glUniformMatrix4fv(im.loc_clip, 1, GL_FALSE, clip.data());  // Eigen is column-major like GL
    glUniform4fv(im.loc_z, 1, zrow.data());
    glUniform1i(im.loc_label, item.label);
    glBindVertexArray(g.vao);
    glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);

  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, im.read_z.data());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_INT, im.read_label.data());
  im.check_gl("render");

  // Composite: nearer wins, 0 in the caller's depth means empty.
  const size_t total = size_t(w) * size_t(h);
  const float* rz = im.read_z.data();
  const int32_t* rl = im.read_label.data();
  for (size_t p = 0; p < total; ++p) {
    const float z = rz[p];
    if (z > 0.0f && (depth[p] == 0.0f || z < depth[p])) {
      depth[p] = z;
      labels[p] = rl[p];
    }
  }
}

}  // namespace srp
