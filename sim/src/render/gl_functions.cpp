#include "render/gl_functions.hpp"

#include <cstdio>
#include <stdexcept>

namespace mvskel::sim::render {

GlFunctions::GlFunctions(const GlContext& context) {
#define MVSKEL_GL_LOAD(type, name)                                                 \
  name = reinterpret_cast<type>(context.get_proc_address("gl" #name));             \
  if (name == nullptr) throw std::runtime_error("OpenGL entry point gl" #name " is missing");
  MVSKEL_GL_FUNCTIONS(MVSKEL_GL_LOAD)
#undef MVSKEL_GL_LOAD
}

void GlFunctions::check(const char* what) const {
  const GLenum error = GetError();
  if (error == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", error);
  throw std::runtime_error(std::string("OpenGL error ") + code + " after " + what);
}

}  // namespace mvskel::sim::render
