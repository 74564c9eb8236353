#define GL_GLEXT_PROTOTYPES 1
#define EGL_EGLEXT_PROTOTYPES 1
#include "evogait/render/renderer.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <png.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "evogait/common/error.h"

namespace evogait::render {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
uniform mat3 normal_to_world;
out vec3 world_normal;
void main() {
  world_normal = normal_to_world * normal;
  gl_Position = mvp * vec4(position, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 world_normal;
uniform vec3 rgb;
out vec4 colour;
void main() {
  vec3 light = normalize(vec3(0.35, 0.25, 1.0));
  float diffuse = max(dot(normalize(world_normal), light), 0.0);
  colour = vec4(rgb * (0.5 + 0.5 * diffuse), 1.0);
}
)";

[[noreturn]] void Unavailable(const std::string& what) {
  throw Error(ErrorCode::kUnavailable, "render: " + what);
}

GLuint Compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = "";
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error(ErrorCode::kInternal, std::string("render: shader does not compile: ") + log);
  }
  return s;
}

// Interleaved position and normal.
struct Mesh {
  GLuint vao = 0, vbo = 0;
  GLsizei vertices = 0;
};

Mesh Upload(const std::vector<float>& data) {
  Mesh m;
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(1);
  m.vertices = static_cast<GLsizei>(data.size() / 6);
  return m;
}

// The unit cube [-0.5, 0.5]^3, two triangles per face.
std::vector<float> CubeVertices() {
  std::vector<float> v;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      auto corner = [&](float a, float b) {
        Eigen::Vector3f p = 0.5f * n;
        p[u] = a;
        p[w] = b;
        v.insert(v.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
      };
      // Counter-clockwise seen from outside.
      const float s = 0.5f * static_cast<float>(sign);
      corner(-0.5f, -0.5f);
      corner(s, -s);
      corner(0.5f, 0.5f);
      corner(-0.5f, -0.5f);
      corner(0.5f, 0.5f);
      corner(-s, s);
    }
  }
  return v;
}

// The unit sphere, 24 slices and 16 stacks.
std::vector<float> SphereVertices() {
  std::vector<float> v;
  const int slices = 24, stacks = 16;
  auto point = [&](int i, int j) {
    const double theta = std::numbers::pi * j / stacks, phi = 2 * std::numbers::pi * i / slices;
    const Eigen::Vector3f p(static_cast<float>(std::sin(theta) * std::cos(phi)),
                            static_cast<float>(std::sin(theta) * std::sin(phi)),
                            static_cast<float>(std::cos(theta)));
    v.insert(v.end(), {p.x(), p.y(), p.z(), p.x(), p.y(), p.z()});
  };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      point(i, j);
      point(i, j + 1);
      point(i + 1, j + 1);
      point(i, j);
      point(i + 1, j + 1);
      point(i + 1, j);
    }
  }
  return v;
}

// OpenGL's projection for a pinhole camera with these intrinsics, in eye coordinates
// (x right, y up, looking down -z).
Eigen::Matrix4f Projection(const Camera& c) {
  const Intrinsics k = IntrinsicsOf(c);
  const double n = c.near_m, f = c.far_m;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2 * k.fx / c.width;
  p(0, 2) = 1 - 2 * k.cx / c.width;
  p(1, 1) = 2 * k.fy / c.height;
  p(1, 2) = 2 * k.cy / c.height - 1;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2 * f * n / (f - n);
  p(3, 2) = -1;
  return p.cast<float>();
}

}  // namespace

struct Renderer::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint program = 0, fbo = 0, colour = 0, depth = 0;
  GLint mvp = -1, normal_to_world = -1, rgb = -1;
  Mesh cube, sphere;
  int width = 0, height = 0;

  void MakeCurrent() {
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
      Unavailable("eglMakeCurrent failed");
  }

  void Resize(int w, int h) {
    if (w == width && h == height) return;
    if (fbo) {
      glDeleteFramebuffers(1, &fbo);
      glDeleteRenderbuffers(1, &colour);
      glDeleteRenderbuffers(1, &depth);
    }
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &colour);
    glBindRenderbuffer(GL_RENDERBUFFER, colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error(ErrorCode::kInternal, "render: the framebuffer is incomplete");
    width = w;
    height = h;
  }

  void Draw(const Mesh& mesh, const Eigen::Matrix4f& view_projection, const Eigen::Affine3d& model,
            const Eigen::Matrix3d& normal, const Eigen::Vector3f& colour_rgb) {
    const Eigen::Matrix4f m = view_projection * model.matrix().cast<float>();
    const Eigen::Matrix3f nm = normal.cast<float>();
    glUniformMatrix4fv(mvp, 1, GL_FALSE, m.data());
    glUniformMatrix3fv(normal_to_world, 1, GL_FALSE, nm.data());
    glUniform3fv(rgb, 1, colour_rgb.data());
    glBindVertexArray(mesh.vao);
    glDrawArrays(GL_TRIANGLES, 0, mesh.vertices);
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
  auto& im = *impl_;
  im.display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (im.display == EGL_NO_DISPLAY)
    Unavailable("no EGL surfaceless display (is Mesa's libegl-mesa0 installed?)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(im.display, &major, &minor)) Unavailable("eglInitialize failed");
  if (!eglBindAPI(EGL_OPENGL_API)) Unavailable("eglBindAPI(EGL_OPENGL_API) failed");
  // No surface is ever drawn to (the framebuffer is ours), so no config is needed where the
  // driver allows it (EGL_KHR_no_config_context, as Mesa's surfaceless platform does).
  EGLConfig config = EGL_NO_CONFIG_KHR;
  const char* extensions = eglQueryString(im.display, EGL_EXTENSIONS);
  if (!extensions || !std::strstr(extensions, "EGL_KHR_no_config_context")) {
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint configs = 0;
    if (!eglChooseConfig(im.display, config_attributes, &config, 1, &configs) || configs < 1)
      Unavailable("no EGL config for desktop OpenGL");
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       3,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  im.context = eglCreateContext(im.display, config, EGL_NO_CONTEXT, context_attributes);
  if (im.context == EGL_NO_CONTEXT) Unavailable("cannot create an OpenGL 3.3 core context");
  im.MakeCurrent();
  if (const auto* r = glGetString(GL_RENDERER)) device_ = reinterpret_cast<const char*>(r);
  const GLuint vs = Compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, kFragmentShader);
  im.program = glCreateProgram();
  glAttachShader(im.program, vs);
  glAttachShader(im.program, fs);
  glLinkProgram(im.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(im.program, GL_LINK_STATUS, &linked);
  if (!linked) throw Error(ErrorCode::kInternal, "render: the shader program does not link");
  im.mvp = glGetUniformLocation(im.program, "mvp");
  im.normal_to_world = glGetUniformLocation(im.program, "normal_to_world");
  im.rgb = glGetUniformLocation(im.program, "rgb");
  im.cube = Upload(CubeVertices());
  im.sphere = Upload(SphereVertices());
}

Renderer::~Renderer() {
  auto& im = *impl_;
  if (im.display == EGL_NO_DISPLAY) return;
  if (im.context != EGL_NO_CONTEXT) {
    eglMakeCurrent(im.display, EGL_NO_SURFACE, EGL_NO_SURFACE, im.context);
    for (Mesh* m : {&im.cube, &im.sphere}) {
      glDeleteBuffers(1, &m->vbo);
      glDeleteVertexArrays(1, &m->vao);
    }
    if (im.fbo) {
      glDeleteFramebuffers(1, &im.fbo);
      glDeleteRenderbuffers(1, &im.colour);
      glDeleteRenderbuffers(1, &im.depth);
    }
    glDeleteProgram(im.program);
    eglMakeCurrent(im.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(im.display, im.context);
  }
  eglTerminate(im.display);
}

std::vector<std::uint8_t> Renderer::Render(const Scene& scene, const Camera& camera) {
  if (camera.width <= 0 || camera.height <= 0 || camera.width > 8192 || camera.height > 8192)
    ThrowInvalid("render: image size must be 1..8192 pixels each way");
  if (!(camera.horizontal_fov_rad > 0 && camera.horizontal_fov_rad < std::numbers::pi))
    ThrowInvalid("render: horizontal field of view must be in (0, pi)");
  auto& im = *impl_;
  im.MakeCurrent();
  im.Resize(camera.width, camera.height);
  glBindFramebuffer(GL_FRAMEBUFFER, im.fbo);
  glViewport(0, 0, camera.width, camera.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glClearColor(scene.sky_rgb.x(), scene.sky_rgb.y(), scene.sky_rgb.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(im.program);

  // Eye coordinates are the optical frame with y and z flipped.
  Eigen::Matrix4d eye_from_optical = Eigen::Matrix4d::Identity();
  eye_from_optical(1, 1) = -1;
  eye_from_optical(2, 2) = -1;
  const Eigen::Matrix4d view = eye_from_optical * camera.optical_in_world.inverse().matrix();
  const Eigen::Matrix4f view_projection = Projection(camera) * view.cast<float>();
  for (const Box& b : scene.boxes) {
    Eigen::Affine3d model = Eigen::Affine3d::Identity();
    model.matrix() = b.pose.matrix();
    model.scale(b.size_m);
    const Eigen::Matrix3d normal = b.pose.linear() * b.size_m.cwiseInverse().asDiagonal();
    im.Draw(im.cube, view_projection, model, normal, b.rgb);
  }
  for (const Sphere& s : scene.spheres) {
    Eigen::Affine3d model = Eigen::Affine3d::Identity();
    model.translate(s.centre_m);
    model.scale(s.radius_m);
    im.Draw(im.sphere, view_projection, model, Eigen::Matrix3d::Identity(), s.rgb);
  }
  glFinish();

  const auto w = static_cast<std::size_t>(camera.width),
             h = static_cast<std::size_t>(camera.height);
  std::vector<std::uint8_t> bottom_first(w * h * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, camera.width, camera.height, GL_RGB, GL_UNSIGNED_BYTE, bottom_first.data());
  if (glGetError() != GL_NO_ERROR) throw Error(ErrorCode::kInternal, "render: glReadPixels failed");
  std::vector<std::uint8_t> top_first(w * h * 3);
  for (std::size_t row = 0; row < h; ++row)
    std::memcpy(&top_first[row * w * 3], &bottom_first[(h - 1 - row) * w * 3], w * 3);
  return top_first;
}

std::vector<std::uint8_t> EncodePng(const std::vector<std::uint8_t>& rgb, int width, int height) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3)
    ThrowInvalid("png: " + std::to_string(rgb.size()) + " bytes are not a " +
                 std::to_string(width) + " x " + std::to_string(height) + " rgb8 image");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) throw Error(ErrorCode::kInternal, "png: cannot create the encoder");
  png_infop info = png_create_info_struct(png);
  std::vector<std::uint8_t> out;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error(ErrorCode::kInternal, "png: encoding failed");
  }
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep data, png_size_t n) {
        auto* o = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(p));
        o->insert(o->end(), data, data + n);
      },
      nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = 0; row < height; ++row)
    png_write_row(png,
                  const_cast<png_bytep>(
                      &rgb[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) * 3]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace evogait::render
