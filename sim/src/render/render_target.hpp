#pragma once
// An off-screen framebuffer with several colour attachments (float and integer) and a float depth
// buffer, read back with glReadPixels into caller-owned buffers.
#include <array>
#include <vector>

#include "render/gl_functions.hpp"

namespace mvskel::sim::render {

struct AttachmentFormat {
  GLenum internal_format;  // GL_RGBA32F, GL_RGBA16UI, GL_RGBA8...
  GLenum read_format;      // GL_RGBA, GL_RGBA_INTEGER, GL_RG_INTEGER...
  GLenum read_type;        // GL_FLOAT, GL_UNSIGNED_SHORT, GL_UNSIGNED_BYTE
  bool integer;            // cleared with glClearBufferuiv (to zero)
  std::array<GLfloat, 4> clear_value{};  // float and normalised targets
};

class RenderTarget {
 public:
  RenderTarget(const GlFunctions& gl, int width_px, int height_px, std::vector<AttachmentFormat> attachments);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  int width_px() const { return width_; }
  int height_px() const { return height_; }

  // Binds it for drawing into all attachments and clears them (integer ones to zero, depth to the far plane).
  void bind_and_clear() const;
  // Copies attachment `index` into `pixels` (rows bottom-up in GL terms, which with the renderer's
  // projection are OpenCV rows top-down), tightly packed.
  void read(int index, void* pixels) const;

 private:
  const GlFunctions& gl_;
  int width_ = 0, height_ = 0;
  std::vector<AttachmentFormat> formats_;
  GLuint framebuffer_ = 0;
  std::vector<GLuint> colour_buffers_;
  GLuint depth_buffer_ = 0;
};

}  // namespace mvskel::sim::render
