// Offscreen OpenGL rendering through EGL on Mesa's surfaceless platform: no display, no window,
// a GPU where there is one and llvmpipe in software where there is not (docs/robot.md). One
// Renderer owns one EGL context and framebuffer; use it from one thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "evogait/render/scene.h"

namespace evogait::render {

class Renderer {
 public:
  // Creates the EGL display, an OpenGL 3.3 core context and the shaders. Throws
  // Error(kUnavailable) when EGL or OpenGL 3.3 is not available.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The scene through the camera: width * height * 3 bytes of rgb8, rows top first (as
  // sensor_msgs/Image expects), with depth testing.
  std::vector<std::uint8_t> Render(const Scene& scene, const Camera& camera);
  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& device() const { return device_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string device_;
};

// PNG bytes of an rgb8 image (rows top first). Throws Error(kInvalidArgument) for a size mismatch.
std::vector<std::uint8_t> EncodePng(const std::vector<std::uint8_t>& rgb, int width, int height);

}  // namespace evogait::render
