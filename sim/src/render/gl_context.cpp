// Choosing a GlContext implementation by name (gl_context.hpp).
#include "mvskel/sim/render/gl_context.hpp"

#include "mvskel/core/error.hpp"

namespace mvskel::sim::render {

GlApi parse_gl_api(const std::string& name, const std::string& what) {
  if (name == "auto") return GlApi::Auto;
  if (name == "osmesa") return GlApi::OsMesa;
  if (name == "egl") return GlApi::Egl;
  throw core::InputError(what + " = '" + name + "': must be one of auto, osmesa, egl");
}

const char* gl_api_name(GlApi api) {
  switch (api) {
    case GlApi::Auto: return "auto";
    case GlApi::OsMesa: return "osmesa";
    case GlApi::Egl: return "egl";
  }
  return "?";
}

std::unique_ptr<GlContext> create_gl_context(GlApi api) {
  switch (api) {
    case GlApi::Auto: return egl_device_available() ? create_egl_context(EglPlatform::Device) : create_osmesa_context();
    case GlApi::OsMesa: return create_osmesa_context();
    case GlApi::Egl:
      return create_egl_context(egl_device_available() ? EglPlatform::Device : EglPlatform::Surfaceless);
  }
  throw std::logic_error("create_gl_context: unknown GlApi");
}

}  // namespace mvskel::sim::render
