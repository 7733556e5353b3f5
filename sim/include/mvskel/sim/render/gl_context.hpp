#pragma once
// The OpenGL context the renderer draws with, behind a small interface so that a hardware (EGL)
// context can be added later without touching the renderer: the renderer only ever asks for the
// context to be made current on the calling thread and for GL entry points by name.
#include <memory>
#include <string>

namespace mvskel::sim::render {

using GlProc = void (*)();

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Binds the context to the calling thread (cheap when it is already current there).
  virtual void make_current() = 0;
  // The GL entry point `name` ("glDrawElements"), or nullptr if the implementation lacks it.
  virtual GlProc get_proc_address(const char* name) const = 0;
  // What it runs on, e.g. "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile)".
  virtual std::string description() const = 0;
};

// An OpenGL 3.3+ core-profile context through OSMesa (Mesa's llvmpipe on a CPU-only machine).
// It draws only into framebuffer objects, so its own window buffer is a token 8x8 pixels.
// Throws std::runtime_error if OSMesa cannot create a core 3.3 context.
std::unique_ptr<GlContext> create_osmesa_context();

}  // namespace mvskel::sim::render
