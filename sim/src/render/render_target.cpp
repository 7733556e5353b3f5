#include "render/render_target.hpp"

#include <stdexcept>
#include <string>

namespace mvskel::sim::render {

RenderTarget::RenderTarget(const GlFunctions& gl, int width_px, int height_px,
                           std::vector<AttachmentFormat> attachments)
    : gl_(gl), width_(width_px), height_(height_px), formats_(std::move(attachments)) {
  gl_.GenFramebuffers(1, &framebuffer_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  colour_buffers_.resize(formats_.size());
  gl_.GenRenderbuffers(static_cast<GLsizei>(colour_buffers_.size()), colour_buffers_.data());
  for (std::size_t i = 0; i < formats_.size(); ++i) {
    gl_.BindRenderbuffer(GL_RENDERBUFFER, colour_buffers_[i]);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, formats_[i].internal_format, width_, height_);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), GL_RENDERBUFFER,
                                colour_buffers_[i]);
  }
  gl_.GenRenderbuffers(1, &depth_buffer_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, depth_buffer_);
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width_, height_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer_);
  const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL framebuffer " + std::to_string(width_) + "x" + std::to_string(height_) +
                             " is incomplete (status " + std::to_string(status) + ")");
  gl_.check("creating a framebuffer");
}

RenderTarget::~RenderTarget() {
  gl_.DeleteFramebuffers(1, &framebuffer_);
  gl_.DeleteRenderbuffers(static_cast<GLsizei>(colour_buffers_.size()), colour_buffers_.data());
  gl_.DeleteRenderbuffers(1, &depth_buffer_);
}

void RenderTarget::bind_and_clear() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  GLenum draw_buffers[8];
  for (std::size_t i = 0; i < formats_.size(); ++i) draw_buffers[i] = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
  gl_.DrawBuffers(static_cast<GLsizei>(formats_.size()), draw_buffers);
  gl_.Viewport(0, 0, width_, height_);
  const GLuint zero_u[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < formats_.size(); ++i) {
    if (formats_[i].integer)
      gl_.ClearBufferuiv(GL_COLOR, static_cast<GLint>(i), zero_u);
    else
      gl_.ClearBufferfv(GL_COLOR, static_cast<GLint>(i), formats_[i].clear_value.data());
  }
  const GLfloat far_depth = 1.0f;
  gl_.ClearBufferfv(GL_DEPTH, 0, &far_depth);
}

void RenderTarget::read(int index, void* pixels) const {
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(index));
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  const auto& f = formats_[static_cast<std::size_t>(index)];
  gl_.ReadPixels(0, 0, width_, height_, f.read_format, f.read_type, pixels);
}

}  // namespace mvskel::sim::render
