#include "naobox/render/renderer.h"
#include "naobox/render/look.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "gl_functions.h"
#include "meshes.h"
#include "overlay.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// After glcorearb.h: osmesa.h pulls in the legacy GL/gl.h, whose declarations agree.
#include <GL/osmesa.h>

namespace naobox::render {
namespace {

using internal::GlFunctions;
using internal::MeshData;

constexpr double kPi = 3.14159265358979323846;

// Round shapes come in levels of detail: llvmpipe's cost grows with triangle
// count (setup and binning), so each sphere or cylinder gets the fewest
// segments whose polygon stays within kSagittaTolerancePx of the true outline.
constexpr int kLods = 4;
constexpr std::array<int, kLods> kRoundSegments = {6, 10, 16, 28};
constexpr double kSagittaTolerancePx = 0.5;
// Mesh slots: the box, then the sphere and the cylinder at each level.
constexpr int kBoxSlot = 0;
constexpr int kMeshSlots = 1 + 2 * kLods;
constexpr int SphereSlot(int lod) { return 1 + lod; }
constexpr int CylinderSlot(int lod) { return 1 + kLods + lod; }

// Smallest scale along any axis (m): keeps the normal correction finite for
// flat or degenerate primitives.
constexpr double kMinScaleM = 1e-5;
// Shadows lie this far above z = 0 so that they win the depth test against the mat.
constexpr double kShadowLiftM = 0.0015;
// The ring's sizes and colours and the lighting: look.h.
constexpr std::array<float, 4> kShadowColor = {0.0f, 0.0f, 0.0f, 0.45f};

// Lighting runs per vertex (Gouraud): on llvmpipe the per-fragment version
// (normalize, diffuse, pow for sRGB) was the largest cost of a frame, 6.9 ms
// against 3.5 ms single-threaded at 640x480, and looks the same at these sizes.
constexpr const char* kVertexShader = R"(#version 450 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in mat4 i_model;        // world from unit mesh, scale included
layout(location = 6) in vec3 i_inv_scale2;   // 1 / scale^2 per axis, for the normals
layout(location = 7) in vec4 i_color;        // linear RGB
uniform mat4 u_clip_from_world;
uniform vec3 u_to_light_W;  // unit vector towards the directional light
uniform int u_emissive;     // 1 for markers: bright whatever the light
uniform vec3 u_light_terms; // ambient, ambient towards the sky, diffuse (look.h)
out vec3 v_color_srgb;
void main() {
  gl_Position = u_clip_from_world * (i_model * vec4(a_position, 1.0));
  // mat3(model) = R S, so R S (n / s^2) = R (n / s): the inverse-transpose normal.
  vec3 n = normalize(mat3(i_model) * (a_normal * i_inv_scale2));
  float diffuse = max(dot(n, u_to_light_W), 0.0);
  // Ambient rises a little towards the sky so that faces away from the light keep their shape.
  float ambient = u_light_terms.x + u_light_terms.y * n.z;
  vec3 linear = i_color.rgb * (u_emissive == 1 ? 0.8 + 0.35 * diffuse : ambient + u_light_terms.z * diffuse);
  v_color_srgb = pow(clamp(linear, 0.0, 1.0), vec3(1.0 / 2.2));
}
)";

constexpr const char* kFragmentShader = R"(#version 450 core
in vec3 v_color_srgb;
out vec4 o_color;
void main() { o_color = vec4(v_color_srgb, 1.0); }
)";

// Shadows need positions only: a separate program keeps llvmpipe from
// interpolating unused normals and colours over the flattened triangles.
constexpr const char* kShadowVertexShader = R"(#version 450 core
layout(location = 0) in vec3 a_position;
layout(location = 2) in mat4 i_model;
uniform mat4 u_clip_from_world;
uniform mat4 u_flatten;  // projects onto the floor along the light
void main() {
  gl_Position = u_clip_from_world * (u_flatten * (i_model * vec4(a_position, 1.0)));
}
)";

constexpr const char* kShadowFragmentShader = R"(#version 450 core
uniform vec4 u_shadow_color;
out vec4 o_color;
void main() { o_color = u_shadow_color; }
)";

// Per-instance attributes, laid out as the vertex shader reads them.
struct Instance {
  std::array<float, 16> model;  // column-major
  std::array<float, 3> inv_scale2;
  std::array<float, 4> color;
};
static_assert(sizeof(Instance) == 23 * sizeof(float));

// Instances to draw, one list per mesh slot.
using Runs = std::array<std::vector<Instance>, kMeshSlots>;

// A run of instances of one mesh slot in the instance buffer.
struct Batch {
  int slot = kBoxSlot;
  GLuint first = 0;
  GLsizei count = 0;
};

// Picks the level of detail for a round shape of a radius at a world point.
class LodChooser {
 public:
  LodChooser(const Eigen::Matrix4d& view_from_world, double focal_px)
      : view_from_world_(view_from_world), focal_px_(focal_px) {}

  int operator()(const Eigen::Vector3d& p_W, double radius_m) const {
    const double depth = -(view_from_world_ * p_W.homogeneous()).z();
    const double radius_px = std::abs(radius_m) * focal_px_ / std::max(depth, 0.05);
    for (int lod = 0; lod < kLods; ++lod) {
      const double sagitta_px =
          radius_px * (1.0 - std::cos(kPi / kRoundSegments[static_cast<std::size_t>(lod)]));
      if (sagitta_px <= kSagittaTolerancePx) return lod;
    }
    return kLods - 1;
  }

 private:
  Eigen::Matrix4d view_from_world_;
  double focal_px_;
};

Instance MakeInstance(const Eigen::Isometry3d& X_WP, const Eigen::Vector3d& scale,
                      const Color& color) {
  const Eigen::Vector3d s = scale.cwiseAbs().cwiseMax(Eigen::Vector3d::Constant(kMinScaleM));
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
  model.topLeftCorner<3, 3>() = X_WP.linear() * s.asDiagonal();
  model.topRightCorner<3, 1>() = X_WP.translation();
  Instance instance;
  const Eigen::Matrix4f model_f = model.cast<float>();
  std::copy(model_f.data(), model_f.data() + 16, instance.model.begin());
  for (int i = 0; i < 3; ++i) {
    instance.inv_scale2[static_cast<std::size_t>(i)] = static_cast<float>(1.0 / (s[i] * s[i]));
  }
  instance.color = {color.r, color.g, color.b, color.a};
  return instance;
}

Eigen::Isometry3d Translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Instance PrimitiveInstance(const Primitive& primitive) {
  switch (primitive.type) {
    case PrimitiveType::kBox:
      return MakeInstance(primitive.X_WP, primitive.box_size_m, primitive.color);
    case PrimitiveType::kSphere:
      return MakeInstance(primitive.X_WP, Eigen::Vector3d::Constant(primitive.radius_m),
                          primitive.color);
    case PrimitiveType::kCylinder:
      return MakeInstance(
          primitive.X_WP,
          Eigen::Vector3d(primitive.radius_m, primitive.radius_m, primitive.length_m),
          primitive.color);
  }
  return MakeInstance(primitive.X_WP, Eigen::Vector3d::Zero(), primitive.color);
}

// The ring's primitives, each round one at the detail its nearer end needs
// (a rope is long).
void AddRing(const Ring& ring, const LodChooser& lod, Runs* runs) {
  for (const Primitive& p : RingPrimitives(ring)) {
    const Instance instance = PrimitiveInstance(p);
    if (p.type == PrimitiveType::kBox) {
      (*runs)[kBoxSlot].push_back(instance);
      continue;
    }
    const Eigen::Vector3d axis = p.X_WP.linear().col(2) * (0.5 * p.length_m);
    const int detail = std::max(lod(p.X_WP.translation() - axis, p.radius_m), lod(p.X_WP.translation() + axis, p.radius_m));
    (*runs)[p.type == PrimitiveType::kSphere ? SphereSlot(detail) : CylinderSlot(detail)].push_back(instance);
  }
}

std::array<float, 16> ToFloat(const Eigen::Matrix4d& m) {
  std::array<float, 16> out;
  const Eigen::Matrix4f m_f = m.cast<float>();
  std::copy(m_f.data(), m_f.data() + 16, out.begin());
  return out;
}

// Flattens points onto the plane z = lift along the light direction.
Eigen::Matrix4d FlattenAlong(const Eigen::Vector3d& to_light_W, double lift) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  const double lz = to_light_W.z();
  m(0, 2) = -to_light_W.x() / lz;
  m(1, 2) = -to_light_W.y() / lz;
  m(0, 3) = to_light_W.x() * lift / lz;
  m(1, 3) = to_light_W.y() * lift / lz;
  m(2, 2) = 0.0;
  m(2, 3) = lift;
  return m;
}

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

int SlotFor(const Primitive& primitive, const LodChooser& lod) {
  switch (primitive.type) {
    case PrimitiveType::kBox:
      return kBoxSlot;
    case PrimitiveType::kSphere:
      return SphereSlot(lod(primitive.X_WP.translation(), primitive.radius_m));
    case PrimitiveType::kCylinder:
      return CylinderSlot(lod(primitive.X_WP.translation(), primitive.radius_m));
  }
  return kBoxSlot;
}

// The coarsest mesh of a slot's shape: shadows are flat and half transparent.
int ShadowSlot(int slot) {
  if (slot == kBoxSlot) return kBoxSlot;
  return slot < CylinderSlot(0) ? SphereSlot(0) : CylinderSlot(0);
}

}  // namespace

struct Renderer::Impl {
  RenderOptions options;
  OSMesaContext context = nullptr;
  GlFunctions gl;
  std::string version;
  // OSMesa's colour buffer, bound once: every OSMesaMakeCurrent re-creates the
  // framebuffer's textures, so frames are copied out of here instead of
  // binding the caller's image.
  std::vector<std::uint8_t> framebuffer;

  GLuint program = 0, shadow_program = 0;
  GLint u_clip_from_world = -1, u_emissive = -1, u_to_light = -1, u_light_terms = -1;
  GLint u_shadow_clip_from_world = -1, u_flatten = -1, u_shadow_color = -1;
  std::array<GLuint, kMeshSlots> vaos{};
  std::array<GLuint, kMeshSlots> vertex_buffers{};
  std::array<GLuint, kMeshSlots> index_buffers{};
  std::array<GLsizei, kMeshSlots> index_counts{};
  GLuint instance_buffer = 0;
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;

  // Reused between frames so that a frame allocates nothing once warm.
  Runs cast_runs, ring_runs, marker_runs;
  std::vector<Instance> instances;
  RenderTiming timing;

  explicit Impl(const RenderOptions& opts) : options(opts) {}
  ~Impl() { Destroy(); }

  void Create();
  void Destroy();
  void MakeCurrent();
  GLuint Compile(GLenum type, const char* source);
  GLuint Link(const char* vertex_source, const char* fragment_source);
  void UploadMesh(int slot, const MeshData& mesh);
  void Draw(const Batch& batch, int slot);
  void RenderFrame(const Scene& scene, const CameraView& camera, Image* image);
};

void Renderer::Impl::MakeCurrent() {
  if (!OSMesaMakeCurrent(context, framebuffer.data(), GL_UNSIGNED_BYTE, options.width,
                         options.height)) {
    throw std::runtime_error("OSMesa renderer: OSMesaMakeCurrent failed");
  }
  // Top row first in memory: OSMesa flips while copying out, cheaper than us.
  OSMesaPixelStore(OSMESA_Y_UP, 0);
}

GLuint Renderer::Impl::Compile(GLenum type, const char* source) {
  const GLuint shader = gl.CreateShader(type);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log(4096, '\0');
    GLsizei length = 0;
    gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), &length, log.data());
    log.resize(static_cast<std::size_t>(std::max(length, 0)));
    gl.DeleteShader(shader);
    throw std::runtime_error("OSMesa renderer: shader does not compile: " + log);
  }
  return shader;
}

GLuint Renderer::Impl::Link(const char* vertex_source, const char* fragment_source) {
  const GLuint vs = Compile(GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, fragment_source);
  const GLuint linked_program = gl.CreateProgram();
  gl.AttachShader(linked_program, vs);
  gl.AttachShader(linked_program, fs);
  gl.LinkProgram(linked_program);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint linked = GL_FALSE;
  gl.GetProgramiv(linked_program, GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) {
    std::string log(4096, '\0');
    GLsizei length = 0;
    gl.GetProgramInfoLog(linked_program, static_cast<GLsizei>(log.size()), &length, log.data());
    log.resize(static_cast<std::size_t>(std::max(length, 0)));
    throw std::runtime_error("OSMesa renderer: shader program does not link: " + log);
  }
  return linked_program;
}

void Renderer::Impl::UploadMesh(int slot, const MeshData& mesh) {
  const auto k = static_cast<std::size_t>(slot);
  gl.GenVertexArrays(1, &vaos[k]);
  gl.GenBuffers(1, &vertex_buffers[k]);
  gl.GenBuffers(1, &index_buffers[k]);
  gl.BindVertexArray(vaos[k]);
  gl.BindBuffer(GL_ARRAY_BUFFER, vertex_buffers[k]);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)),
                mesh.vertices.data(), GL_STATIC_DRAW);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffers[k]);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                mesh.indices.data(), GL_STATIC_DRAW);
  index_counts[k] = static_cast<GLsizei>(mesh.indices.size());
  // GL takes buffer offsets as pointers.
  const auto offset = [](std::size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), offset(0));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), offset(3 * sizeof(float)));
  gl.BindBuffer(GL_ARRAY_BUFFER, instance_buffer);
  for (GLuint column = 0; column < 4; ++column) {
    gl.EnableVertexAttribArray(2 + column);
    gl.VertexAttribPointer(2 + column, 4, GL_FLOAT, GL_FALSE, sizeof(Instance),
                           offset(offsetof(Instance, model) + column * 4 * sizeof(float)));
    gl.VertexAttribDivisor(2 + column, 1);
  }
  gl.EnableVertexAttribArray(6);
  gl.VertexAttribPointer(6, 3, GL_FLOAT, GL_FALSE, sizeof(Instance),
                         offset(offsetof(Instance, inv_scale2)));
  gl.VertexAttribDivisor(6, 1);
  gl.EnableVertexAttribArray(7);
  gl.VertexAttribPointer(7, 4, GL_FLOAT, GL_FALSE, sizeof(Instance),
                         offset(offsetof(Instance, color)));
  gl.VertexAttribDivisor(7, 1);
  gl.BindVertexArray(0);
}

void Renderer::Impl::Create() {
#if defined(__GLIBC__)
  // llvmpipe mallocs its triangle bins in 64 KB blocks (megabytes per frame)
  // and frees them after every frame; with glibc's default 128 KB trim
  // threshold the heap shrinks and every frame page-faults it back (measured:
  // 25 ms instead of 11 ms of CPU per 640x480 frame). Keeping up to 64 MB of
  // freed heap is process-wide but harmless.
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  // Setting the trim threshold also freezes glibc's mmap threshold at 128 KB
  // (mallopt(3)), so every frame-sized buffer (the PNG encoder's, a few
  // hundred KB to a few MB) would be a fresh mmap, page-faulted in and
  // unmapped again; 32 MB is glibc's largest.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
  // llvmpipe rasterises on LP_NUM_THREADS threads (default: one per core),
  // read once per process when the first context creates its screen. On two
  // cores shared with the PNG encoder (and the physics) its threads only wait
  // for one another: drawing on the calling thread and encoding on the other
  // core measured 3.8 against 5.7 ms per pipelined 640x480 frame (loaded
  // machine). A value the user set is kept.
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  const bool msaa = options.msaa_samples > 1;
  // Without MSAA the OSMesa framebuffer itself needs depth and stencil.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            msaa ? 0 : 24,
                            OSMESA_STENCIL_BITS,
                            msaa ? 0 : 8,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) {
    throw std::runtime_error(
        "OSMesa renderer: cannot create an OpenGL 3.3+ core context "
        "(OSMesaCreateContextAttribs failed; is libOSMesa from Mesa >= 17 with llvmpipe?)");
  }
  framebuffer.resize(static_cast<std::size_t>(options.width) *
                     static_cast<std::size_t>(options.height) * Image::kChannels);
  MakeCurrent();
  internal::LoadGlFunctions(&gl);
  const auto* version_string = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  if (version_string == nullptr) {
    throw std::runtime_error("OSMesa renderer: glGetString(GL_VERSION) returned null");
  }
  version = version_string;

  program = Link(kVertexShader, kFragmentShader);
  u_clip_from_world = gl.GetUniformLocation(program, "u_clip_from_world");
  u_emissive = gl.GetUniformLocation(program, "u_emissive");
  u_to_light = gl.GetUniformLocation(program, "u_to_light_W");
  u_light_terms = gl.GetUniformLocation(program, "u_light_terms");
  shadow_program = Link(kShadowVertexShader, kShadowFragmentShader);
  u_shadow_clip_from_world = gl.GetUniformLocation(shadow_program, "u_clip_from_world");
  u_flatten = gl.GetUniformLocation(shadow_program, "u_flatten");
  u_shadow_color = gl.GetUniformLocation(shadow_program, "u_shadow_color");

  gl.GenBuffers(1, &instance_buffer);
  UploadMesh(kBoxSlot, internal::MakeUnitBox());
  for (int lod = 0; lod < kLods; ++lod) {
    const int segments = kRoundSegments[static_cast<std::size_t>(lod)];
    UploadMesh(SphereSlot(lod), internal::MakeUnitSphere(segments, std::max(3, segments / 2 + 1)));
    UploadMesh(CylinderSlot(lod), internal::MakeUnitCylinder(segments));
  }

  if (msaa) {
    GLint max_samples = 0;
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (options.msaa_samples > max_samples) {
      throw std::runtime_error(
          "OSMesa renderer: msaa_samples = " + std::to_string(options.msaa_samples) +
          " but this OpenGL allows " + std::to_string(max_samples));
    }
    gl.GenFramebuffers(1, &msaa_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    gl.GenRenderbuffers(1, &msaa_color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_color);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, options.msaa_samples, GL_RGBA8,
                                      options.width, options.height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color);
    gl.GenRenderbuffers(1, &msaa_depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, options.msaa_samples, GL_DEPTH24_STENCIL8,
                                      options.width, options.height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                               msaa_depth);
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("OSMesa renderer: multisample framebuffer incomplete (status " +
                               std::to_string(status) + ")");
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    throw std::runtime_error("OSMesa renderer: OpenGL error " + std::to_string(error) +
                             " while setting up");
  }
}

void Renderer::Impl::Destroy() {
  if (context == nullptr) return;
  // GL objects die with the context; deleting them first would need it current.
  OSMesaDestroyContext(context);
  context = nullptr;
}

void Renderer::Impl::Draw(const Batch& batch, int slot) {
  if (batch.count == 0) return;
  const auto k = static_cast<std::size_t>(slot);
  gl.BindVertexArray(vaos[k]);
  gl.DrawElementsInstancedBaseInstance(GL_TRIANGLES, index_counts[k], GL_UNSIGNED_INT, nullptr,
                                       batch.count, batch.first);
}

void Renderer::Impl::RenderFrame(const Scene& scene, const CameraView& camera, Image* image) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  image->Resize(options.width, options.height);
  // Only after another renderer or thread used OSMesa (see `framebuffer`).
  if (OSMesaGetCurrentContext() != context) MakeCurrent();

  const double aspect = static_cast<double>(options.width) / options.height;
  const Eigen::Matrix4d view_from_world = ViewFromWorld(camera);
  const Eigen::Matrix4d clip_from_view = ClipFromView(camera, aspect);
  const Eigen::Matrix4d clip_from_world = clip_from_view * view_from_world;
  const LodChooser lod(view_from_world, 0.5 * options.height * clip_from_view(1, 1));

  // Instances by mesh slot: primitives (which cast shadows), the ring, markers.
  for (Runs* runs : {&cast_runs, &ring_runs, &marker_runs}) {
    for (std::vector<Instance>& run : *runs) run.clear();
  }
  for (const Primitive& primitive : scene.primitives) {
    cast_runs[static_cast<std::size_t>(SlotFor(primitive, lod))].push_back(
        PrimitiveInstance(primitive));
  }
  AddRing(scene.ring, lod, &ring_runs);
  for (const Marker& marker : scene.markers) {
    marker_runs[static_cast<std::size_t>(SphereSlot(lod(marker.p_W, marker.radius_m)))].push_back(
        MakeInstance(Translation(marker.p_W.x(), marker.p_W.y(), marker.p_W.z()),
                     Eigen::Vector3d::Constant(marker.radius_m), marker.color));
  }
  instances.clear();
  const auto append = [this](const Runs& runs) {
    std::array<Batch, kMeshSlots> batches;
    for (int slot = 0; slot < kMeshSlots; ++slot) {
      const std::vector<Instance>& run = runs[static_cast<std::size_t>(slot)];
      batches[static_cast<std::size_t>(slot)] = {slot, static_cast<GLuint>(instances.size()),
                                                 static_cast<GLsizei>(run.size())};
      instances.insert(instances.end(), run.begin(), run.end());
    }
    return batches;
  };
  const std::array<Batch, kMeshSlots> cast_batches = append(cast_runs);
  const std::array<Batch, kMeshSlots> ring_batches = append(ring_runs);
  const std::array<Batch, kMeshSlots> marker_batches = append(marker_runs);

  gl.BindBuffer(GL_ARRAY_BUFFER, instance_buffer);
  const auto bytes = static_cast<GLsizeiptr>(instances.size() * sizeof(Instance));
  // Orphan and refill: lets the driver skip waiting on the previous frame.
  gl.BufferData(GL_ARRAY_BUFFER, std::max<GLsizeiptr>(bytes, 1), instances.data(), GL_STREAM_DRAW);

  const Lighting& lighting = FrameLighting();
  const Eigen::Vector3d& to_light_W = lighting.to_light_W;
  const std::array<float, 3> light_terms_f = {static_cast<float>(lighting.ambient),
                                              static_cast<float>(lighting.ambient_sky),
                                              static_cast<float>(lighting.diffuse)};
  const std::array<float, 16> clip_f = ToFloat(clip_from_world);
  const std::array<float, 16> flatten_f = ToFloat(FlattenAlong(to_light_W, kShadowLiftM));
  const std::array<float, 3> to_light_f = {static_cast<float>(to_light_W.x()),
                                           static_cast<float>(to_light_W.y()),
                                           static_cast<float>(to_light_W.z())};

  gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  gl.Viewport(0, 0, options.width, options.height);
  gl.ClearColor(lighting.clear_srgb[0], lighting.clear_srgb[1], lighting.clear_srgb[2], 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  gl.UseProgram(program);
  gl.UniformMatrix4fv(u_clip_from_world, 1, GL_FALSE, clip_f.data());
  gl.Uniform3fv(u_to_light, 1, to_light_f.data());
  gl.Uniform3fv(u_light_terms, 1, light_terms_f.data());
  gl.Uniform1i(u_emissive, 0);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_BACK);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_STENCIL_TEST);
  // Robots first: they hide much of the mat, which then fails the early depth test.
  for (const Batch& batch : cast_batches) Draw(batch, batch.slot);
  for (const Batch& batch : ring_batches) Draw(batch, batch.slot);
  gl.Uniform1i(u_emissive, 1);
  for (const Batch& batch : marker_batches) Draw(batch, batch.slot);

  if (options.shadows && !scene.primitives.empty()) {
    // Each pixel darkens once however many shadows overlap: the stencil counts.
    gl.UseProgram(shadow_program);
    gl.UniformMatrix4fv(u_shadow_clip_from_world, 1, GL_FALSE, clip_f.data());
    gl.UniformMatrix4fv(u_flatten, 1, GL_FALSE, flatten_f.data());
    gl.Uniform4fv(u_shadow_color, 1, kShadowColor.data());
    gl.Disable(GL_CULL_FACE);  // flattening flips the winding of half the faces
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilFunc(GL_EQUAL, 0, 0xFF);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    for (const Batch& batch : cast_batches) Draw(batch, ShadowSlot(batch.slot));
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_BLEND);
    gl.DepthMask(GL_TRUE);
  }
  gl.BindVertexArray(0);

  Clock::time_point t1 = t0;
  if (options.profile) {
    gl.Finish();
    t1 = Clock::now();
  }
  if (msaa_fbo != 0) {
    // Resolve into the OSMesa framebuffer, which glFinish copies into `framebuffer`.
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl.BlitFramebuffer(0, 0, options.width, options.height, 0, 0, options.width, options.height,
                       GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  gl.Finish();
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    throw std::runtime_error("OSMesa renderer: OpenGL error " + std::to_string(error) +
                             " while drawing");
  }
  std::copy(framebuffer.begin(), framebuffer.end(), image->pixels.begin());
  const Clock::time_point t2 = Clock::now();
  if (options.overlay) internal::DrawOverlay(scene, clip_from_world, image);
  const Clock::time_point t3 = Clock::now();
  if (options.profile) {
    timing.draw_s = Seconds(t0, t1);
    timing.read_back_s = Seconds(t1, t2);
  } else {
    timing.draw_s = Seconds(t0, t2);
    timing.read_back_s = 0.0;
  }
  timing.overlay_s = Seconds(t2, t3);
}

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>(options)) {
  for (int side : {options.width, options.height}) {
    if (side < kMinImageSide || side > kMaxImageSide) {
      throw std::runtime_error("OSMesa renderer: image size " + std::to_string(options.width) + "x" +
                                  std::to_string(options.height) + " out of range (" +
                                  std::to_string(kMinImageSide) + ".." + std::to_string(kMaxImageSide) +
                                  " per side)");
    }
  }
  if (options.msaa_samples < 0) {
    throw std::runtime_error("OSMesa renderer: msaa_samples must be >= 0");
  }
  impl_->Create();
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::Render(const Scene& scene, Image* image) {
  const double aspect = static_cast<double>(impl_->options.width) / impl_->options.height;
  impl_->RenderFrame(scene, FitCamera(impl_->options.camera, scene, aspect), image);
}

void Renderer::Render(const Scene& scene, const CameraView& camera, Image* image) {
  impl_->RenderFrame(scene, camera, image);
}

Image Renderer::Render(const Scene& scene) {
  Image image;
  Render(scene, &image);
  return image;
}

const RenderOptions& Renderer::options() const { return impl_->options; }
const char* Renderer::gl_version() const { return impl_->version.c_str(); }
const RenderTiming& Renderer::last_timing() const { return impl_->timing; }

}  // namespace naobox::render
