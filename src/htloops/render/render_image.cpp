#include "htloops/render/render_image.hpp"

#define GL_GLEXT_PROTOTYPES 1
#define EGL_EGLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

#include "htloops/core/errors.hpp"
#include "htloops/render/camera.hpp"
#include "htloops/render/tubes.hpp"

namespace htloops {
namespace {

constexpr int kMaxSize = 8192;

[[noreturn]] void no_render(const std::string& why) {
  throw Error(ErrorKind::Output, "cannot render: " + why);
}

// An OpenGL 3.3 core context without a window: EGL's surfaceless platform (Mesa), else
// the first EGL device. Rendering goes to framebuffer objects.
class GlContext {
 public:
  GlContext() {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) no_render("EGL has no eglGetPlatformDisplayEXT (install libegl-mesa0)");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr)) {
      display_ = EGL_NO_DISPLAY;
      auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
      EGLDeviceEXT device{};
      EGLint count = 0;
      if (query_devices && query_devices(1, &device, &count) && count > 0)
        display_ = get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
      if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr))
        no_render("no EGL display without a window system (install libegl-mesa0 and libgl1-mesa-dri)");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) no_render("EGL cannot bind OpenGL");
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) {
      // Without EGL_KHR_no_config_context, any OpenGL config will do: we draw into
      // framebuffer objects, never into an EGL surface.
      const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLConfig config{};
      EGLint count = 0;
      if (eglChooseConfig(display_, wanted, &config, 1, &count) && count > 0)
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, attributes);
    }
    if (context_ == EGL_NO_CONTEXT) {
      eglTerminate(display_);
      no_render("no OpenGL 3.3 context (EGL error " + std::to_string(eglGetError()) + ")");
    }
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      eglDestroyContext(display_, context_);
      eglTerminate(display_);
      no_render("cannot make the OpenGL context current");
    }
  }
  ~GlContext() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
uniform mat4 u_view;
uniform mat4 u_projection;
out vec3 v_position;
out vec3 v_normal;
out vec4 v_color;
void main() {
  vec4 p = u_view * vec4(a_position, 1.0);
  v_position = p.xyz;
  v_normal = mat3(u_view) * a_normal;
  v_color = a_color;
  gl_Position = u_projection * p;
}
)";

// A key light from the upper left and a head light; u_flat = 1 writes the colour as it is
// (ids for best_view).
const char* kFragmentShader = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
in vec4 v_color;
uniform float u_alpha;
uniform float u_ambient;
uniform float u_specular;
uniform int u_flat;
out vec4 o_color;
void main() {
  if (u_flat == 1) { o_color = v_color; return; }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 to_eye = normalize(-v_position);
  vec3 key = normalize(vec3(-0.45, 0.6, 0.65));
  float diffuse = 0.45 * max(dot(n, key), 0.0) + 0.55 * max(dot(n, to_eye), 0.0);
  float highlight = u_specular * pow(max(dot(n, normalize(key + to_eye)), 0.0), 48.0);
  vec3 c = v_color.rgb * (u_ambient + (1.0 - u_ambient) * diffuse) + vec3(highlight);
  o_color = vec4(min(c, vec3(1.0)), u_alpha);
}
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error(ErrorKind::Internal, std::string("shader does not compile: ") + log);
  }
  return s;
}

GLuint make_program() {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw Error(ErrorKind::Internal, "shader program does not link");
  return p;
}

struct Vertex {
  float position[3];
  float normal[3];
  std::uint8_t color[4];
};

std::uint8_t to_byte(float c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

Vertex make_vertex(const Point& p, const Point& n, const std::array<std::uint8_t, 4>& c) {
  return {{static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])},
          {static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2])},
          {c[0], c[1], c[2], c[3]}};
}

std::array<std::uint8_t, 4> bytes(const Rgb& c) { return {to_byte(c[0]), to_byte(c[1]), to_byte(c[2]), 255}; }

// An id as a colour for best_view: 0 is the surface, i + 1 loop i.
std::array<std::uint8_t, 4> id_color(std::size_t id) {
  return {static_cast<std::uint8_t>(id & 0xff), static_cast<std::uint8_t>((id >> 8) & 0xff),
          static_cast<std::uint8_t>((id >> 16) & 0xff), 255};
}

// A vertex array with its buffers, drawn as triangles.
class Drawable {
 public:
  Drawable(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices)
      : count_(static_cast<GLsizei>(indices.size())) {
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(2, buffers_);
    glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                 indices.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, position)));
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, normal)));
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, color)));
    for (GLuint a = 0; a < 3; ++a) glEnableVertexAttribArray(a);
    glBindVertexArray(0);
  }
  ~Drawable() {
    glDeleteBuffers(2, buffers_);
    glDeleteVertexArrays(1, &vao_);
  }
  Drawable(const Drawable&) = delete;
  Drawable& operator=(const Drawable&) = delete;
  void draw() const {
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
  }

 private:
  GLuint vao_ = 0, buffers_[2] = {0, 0};
  GLsizei count_ = 0;
};

// A framebuffer of colour and depth renderbuffers, multisampled when samples > 1.
class Framebuffer {
 public:
  Framebuffer(int width, int height, int samples) {
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenRenderbuffers(2, rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb_[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      no_render("cannot make a " + std::to_string(width) + "x" + std::to_string(height) + " framebuffer");
  }
  ~Framebuffer() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteRenderbuffers(2, rb_);
    glDeleteFramebuffers(1, &fbo_);
  }
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  GLuint id() const { return fbo_; }

 private:
  GLuint fbo_ = 0, rb_[2] = {0, 0};
};

// Tube centres: the loop's vertices lifted by half a radius along the surface normal, so
// the tubes sit on the surface rather than in it.
std::vector<Point> lifted(const Surface& s, const std::vector<Point>& normals,
                          const std::vector<Index>& walk, double lift) {
  std::vector<Point> c;
  c.reserve(walk.size());
  for (Index v : walk) {
    const Point& p = s.mesh.vertices[v];
    const Point& n = normals[v];
    c.push_back({p[0] + lift * n[0], p[1] + lift * n[1], p[2] + lift * n[2]});
  }
  return c;
}

struct Scene {
  std::vector<Vertex> surface_vertices;
  std::vector<std::uint32_t> surface_indices;
  std::vector<Point> vertex_normal;
};

// The surface with one vertex per corner: per-corner normals (sharp creases) and
// per-face colours. `ids` colours every face with id 0 instead.
void build_surface(const Surface& s, const Picture& picture, bool ids, Scene& scene) {
  const std::size_t nt = s.mesh.triangles.size();
  std::vector<std::array<std::uint8_t, 4>> face_color(nt, ids ? id_color(0) : bytes(surface_color()));
  if (!ids)
    for (const PictureFeature& f : picture.features)
      for (Index t : f.faces) face_color[t] = bytes(f.color);
  const std::vector<Point> corner = corner_normals(s.mesh);
  scene.surface_vertices.reserve(3 * nt);
  scene.surface_indices.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      scene.surface_indices.push_back(static_cast<std::uint32_t>(scene.surface_vertices.size()));
      scene.surface_vertices.push_back(
          make_vertex(s.mesh.vertices[s.mesh.triangles[t][k]], corner[3 * t + k], face_color[t]));
    }
  scene.vertex_normal = vertex_normals(s.mesh);
}

void build_tubes(const Surface& s, const Picture& picture, const std::vector<Point>& normals,
                 double radius, bool ids, std::vector<Vertex>& vertices,
                 std::vector<std::uint32_t>& indices) {
  for (std::size_t i = 0; i < picture.loops.size(); ++i) {
    TubeMesh tube;
    append_tube(lifted(s, normals, picture.loops[i].vertices, 0.5 * radius), radius, 10, tube);
    const auto color = ids ? id_color(i + 1) : bytes(picture.loops[i].color);
    const auto base = static_cast<std::uint32_t>(vertices.size());
    for (std::size_t k = 0; k < tube.positions.size(); ++k)
      vertices.push_back(make_vertex(tube.positions[k], tube.normals[k], color));
    for (std::uint32_t t : tube.triangles) indices.push_back(base + t);
  }
}

class Renderer {
 public:
  Renderer() : program_(make_program()) {}
  ~Renderer() { glDeleteProgram(program_); }
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void use(const Camera& cam) const {
    glUseProgram(program_);
    glUniformMatrix4fv(glGetUniformLocation(program_, "u_view"), 1, GL_FALSE, cam.view.data());
    glUniformMatrix4fv(glGetUniformLocation(program_, "u_projection"), 1, GL_FALSE, cam.projection.data());
  }
  void style(float alpha, float ambient, float specular, bool flat) const {
    glUniform1f(glGetUniformLocation(program_, "u_alpha"), alpha);
    glUniform1f(glGetUniformLocation(program_, "u_ambient"), ambient);
    glUniform1f(glGetUniformLocation(program_, "u_specular"), specular);
    glUniform1i(glGetUniformLocation(program_, "u_flat"), flat ? 1 : 0);
  }

 private:
  GLuint program_;
};

std::vector<std::uint8_t> read_pixels(GLuint fbo, int width, int height) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // OpenGL's first row is the bottom one.
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* a = &rgba[static_cast<std::size_t>(y) * row];
    std::uint8_t* b = &rgba[static_cast<std::size_t>(height - 1 - y) * row];
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  return rgba;
}

void check_size(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
    throw Error(ErrorKind::Usage, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                      ": each side must be 1.." + std::to_string(kMaxSize));
}

double tube_radius(const RenderOptions& o, const Camera& cam) {
  const double px = o.tube_pixels.value_or(std::max(3.0, std::min(o.width, o.height) / 170.0));
  return 0.5 * px * cam.world_per_pixel;
}

// The 8 directions of best_view, iso (+x+y+z) first: the corners of a cube, each showing
// three sides of the model, as figures of 3D models usually do.
std::vector<Point> candidate_views() {
  std::vector<Point> v;
  for (const double y : {1.0, -1.0})
    for (const double z : {1.0, -1.0})
      for (const double x : {1.0, -1.0}) v.push_back({x / std::sqrt(3.0), y / std::sqrt(3.0), z / std::sqrt(3.0)});
  return v;
}

std::vector<Point> referenced_points(const Surface& s) {
  std::vector<char> used(s.mesh.vertices.size(), 0);
  for (const Triangle& t : s.mesh.triangles)
    for (Index v : t) used[v] = 1;
  std::vector<Point> p;
  for (std::size_t v = 0; v < used.size(); ++v)
    if (used[v]) p.push_back(s.mesh.vertices[v]);
  return p;
}

}  // namespace

Point best_view(const Surface& s, const Picture& picture) {
  const std::vector<Point> views = candidate_views();
  if (picture.loops.empty()) return views.front();
  constexpr int w = 200, h = 150;
  GlContext gl;
  Renderer renderer;
  Scene scene;
  build_surface(s, picture, true, scene);
  const Drawable surface(scene.surface_vertices, scene.surface_indices);
  const std::vector<Point> points = referenced_points(s);
  Framebuffer fb(w, h, 0);
  Point best = views.front();
  std::pair<std::size_t, double> best_score{0, 0};
  for (const Point& dir : views) {
    const Camera cam = frame_points(points, dir, w, h);
    std::vector<Vertex> tv;
    std::vector<std::uint32_t> ti;
    RenderOptions o;
    o.width = w, o.height = h;
    build_tubes(s, picture, scene.vertex_normal, tube_radius(o, cam), true, tv, ti);
    const Drawable tubes(tv, ti);
    glBindFramebuffer(GL_FRAMEBUFFER, fb.id());
    glViewport(0, 0, w, h);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    renderer.use(cam);
    renderer.style(1, 0, 0, true);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    surface.draw();
    glDisable(GL_POLYGON_OFFSET_FILL);
    tubes.draw();
    const std::vector<std::uint8_t> px = read_pixels(fb.id(), w, h);
    std::vector<std::size_t> seen(picture.loops.size() + 1, 0);
    for (std::size_t p = 0; p < px.size(); p += 4) {
      if (px[p] == 255 && px[p + 1] == 255 && px[p + 2] == 255) continue;  // background
      const std::size_t id = px[p] | (px[p + 1] << 8) | (px[p + 2] << 16);
      if (id >= 1 && id < seen.size()) ++seen[id];
    }
    // Loops seen at all first, then sqrt-weighted pixels: a view that shows every loop
    // a bit beats one that shows a few loops face-on.
    std::pair<std::size_t, double> score{0, 0};
    for (std::size_t i = 1; i < seen.size(); ++i) {
      score.first += seen[i] >= 4;
      score.second += std::sqrt(static_cast<double>(seen[i]));
    }
    if (score > best_score) best_score = score, best = dir;
  }
  return best;
}

Image render_picture(const Surface& s, const Picture& picture, const RenderOptions& o) {
  check_size(o.width, o.height);
  const bool automatic = o.view_direction == Point{0, 0, 0};
  const Point dir = automatic ? best_view(s, picture) : o.view_direction;
  GlContext gl;
  GLint max_size = 0, max_samples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (o.width > max_size || o.height > max_size)
    throw Error(ErrorKind::Usage, "image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                      ": this OpenGL renders at most " + std::to_string(max_size));
  Renderer renderer;
  Scene scene;
  build_surface(s, picture, false, scene);
  const Camera cam = frame_points(referenced_points(s), dir, o.width, o.height);
  std::vector<Vertex> tv, hv;
  std::vector<std::uint32_t> ti, hi;
  const double radius = tube_radius(o, cam);
  build_tubes(s, picture, scene.vertex_normal, radius, false, tv, ti);
  // Hidden parts are drawn thinner (on the same centre line), so the loops in front stand
  // out and the ones behind stay apart where many overlap.
  if (o.show_hidden) build_tubes(s, picture, scene.vertex_normal, 0.6 * radius, false, hv, hi);
  const Drawable surface(scene.surface_vertices, scene.surface_indices);
  const Drawable tubes(tv, ti);
  const Drawable hidden_tubes(hv, hi);

  Framebuffer ms(o.width, o.height, std::min(4, std::max(1, static_cast<int>(max_samples))));
  glViewport(0, 0, o.width, o.height);
  glClearColor(o.background[0], o.background[1], o.background[2], o.background[3]);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  renderer.use(cam);

  // 1. The surface, pushed back a little so tubes win where they touch it.
  glDepthFunc(GL_LESS);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1, 1);
  renderer.style(1, 0.3f, 0.12f, false);
  surface.draw();
  glDisable(GL_POLYGON_OFFSET_FILL);

  // 2. Hidden parts of the tubes (behind the surface), thinner, blended over it, front
  //    faces only.
  if (o.show_hidden && !picture.loops.empty()) {
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    renderer.style(0.45f, 0.7f, 0, false);
    hidden_tubes.draw();
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
  }

  // 3. Visible parts of the tubes.
  glDepthFunc(GL_LEQUAL);
  renderer.style(1, 0.3f, 0.35f, false);
  tubes.draw();

  Framebuffer resolved(o.width, o.height, 0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, ms.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved.id());
  glBlitFramebuffer(0, 0, o.width, o.height, 0, 0, o.width, o.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  Image image;
  image.width = o.width;
  image.height = o.height;
  image.rgba = read_pixels(resolved.id(), o.width, o.height);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) no_render("OpenGL error " + std::to_string(e));
  return image;
}

Rgba parse_color(const std::string& spec) {
  static const std::map<std::string, Rgba> named = {{"white", {1, 1, 1, 1}},
                                                    {"black", {0, 0, 0, 1}},
                                                    {"grey", {0.5f, 0.5f, 0.5f, 1}},
                                                    {"gray", {0.5f, 0.5f, 0.5f, 1}},
                                                    {"transparent", {1, 1, 1, 0}}};
  if (const auto it = named.find(spec); it != named.end()) return it->second;
  const bool hex = (spec.size() == 7 || spec.size() == 9) && spec[0] == '#' &&
                   spec.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
  if (!hex)
    throw Error(ErrorKind::Usage, "colour " + spec + ": expected white, black, grey, transparent, "
                                                     "#rrggbb or #rrggbbaa");
  Rgba c{0, 0, 0, 1};
  for (std::size_t k = 0; 1 + 2 * k < spec.size(); ++k)
    c[k] = static_cast<float>(std::stoi(spec.substr(1 + 2 * k, 2), nullptr, 16)) / 255.0f;
  return c;
}

std::array<int, 2> parse_size(const std::string& spec) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(spec.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    throw Error(ErrorKind::Usage, "size " + spec + ": expected WIDTHxHEIGHT, e.g. 1200x900");
  check_size(w, h);
  return {w, h};
}

}  // namespace htloops
