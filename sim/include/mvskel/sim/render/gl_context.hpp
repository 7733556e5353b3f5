#pragma once
// The OpenGL context the renderer draws with, behind a small interface: the renderer only ever
// asks for the context to be made current on the calling thread and for GL entry points by name.
// Two implementations: OSMesa (Mesa's llvmpipe in the process, no driver at all) and EGL, on the
// device platform (a GPU, headless) or Mesa's surfaceless platform (llvmpipe through libEGL).
// docs/renderer.md compares them.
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

// Which implementation a renderer's context comes from.
//   OsMesa  OSMesa.
//   Egl     EGL on the device platform when a hardware EGL device (GPU) is there, else on Mesa's
//           surfaceless platform.
//   Auto    EGL on the device platform when a hardware EGL device is there, else OSMesa.
enum class GlApi { Auto, OsMesa, Egl };

// "auto", "osmesa", "egl" -> GlApi; InputError naming `what` (an option or field) otherwise.
GlApi parse_gl_api(const std::string& name, const std::string& what);
const char* gl_api_name(GlApi api);

// A context of the given kind; std::runtime_error when it cannot be created.
std::unique_ptr<GlContext> create_gl_context(GlApi api);

enum class EglPlatform { Device, Surfaceless };
// An OpenGL 3.3 core context through EGL on that platform, without any surface. Throws
// std::runtime_error when the platform, a hardware device (Device) or such a context is missing.
std::unique_ptr<GlContext> create_egl_context(EglPlatform platform);
// Whether EGL lists a hardware device (Mesa's software device does not count).
bool egl_device_available();

// An OpenGL 3.3+ core-profile context through OSMesa (Mesa's llvmpipe on a CPU-only machine).
// It draws only into framebuffer objects, so its own window buffer is a token 8x8 pixels.
// Throws std::runtime_error if OSMesa cannot create a core 3.3 context.
std::unique_ptr<GlContext> create_osmesa_context();

}  // namespace mvskel::sim::render
