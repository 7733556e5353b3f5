// OSMesa implementation of GlContext. This is the only file that includes OSMesa's headers (they
// pull in <GL/gl.h>, which cannot be mixed with the <GL/glcorearb.h> the rest of the renderer uses).
#include <GL/osmesa.h>

#include <array>
#include <stdexcept>
#include <string>

#include "mvskel/sim/render/gl_context.hpp"

namespace mvskel::sim::render {
namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    // Colour, depth and stencil of the context's own buffer are unused: everything renders into
    // framebuffer objects with their own attachments.
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                              OSMESA_DEPTH_BITS, 0,
                              OSMESA_STENCIL_BITS, 0,
                              OSMESA_ACCUM_BITS, 0,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr)
      throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core-profile context");
    make_current();
    using GetString = const GLubyte* (*)(GLenum);
    auto get_string = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
    if (get_string == nullptr) throw std::runtime_error("OSMesa: no glGetString");
    auto text = [&](GLenum what) {
      const GLubyte* s = get_string(what);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    description_ = "OSMesa: " + text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
  }

  ~OsMesaContext() override {
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context_);
  }

  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void make_current() override {
    if (OSMesaGetCurrentContext() == context_) return;
    if (!OSMesaMakeCurrent(context_, window_.data(), GL_UNSIGNED_BYTE, kWindowSize, kWindowSize))
      throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
  }

  GlProc get_proc_address(const char* name) const override {
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
  }

  std::string description() const override { return description_; }

 private:
  static constexpr int kWindowSize = 8;
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, kWindowSize * kWindowSize * 4> window_{};
  std::string description_;
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace mvskel::sim::render
