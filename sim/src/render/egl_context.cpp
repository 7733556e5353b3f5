// EGL implementation of GlContext: a headless OpenGL 3.3 core context on the EGL device platform
// (EGL_EXT_platform_device: a GPU without a display server, e.g. NVIDIA's driver) or on Mesa's
// surfaceless platform (EGL_MESA_platform_surfaceless: llvmpipe on a machine without a GPU). Like
// the OSMesa context it draws only into framebuffer objects, so it needs no surface at all
// (EGL_KHR_surfaceless_context). This is the only file that includes EGL's headers.
#define EGL_NO_X11 1  // no X11 types in eglplatform.h: the context never touches a window system
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "mvskel/sim/render/gl_context.hpp"

namespace mvskel::sim::render {
namespace {

constexpr EGLenum kGlRenderer = 0x1F01, kGlVersion = 0x1F02;  // GL_RENDERER, GL_VERSION (gl.h)

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

template <class F>
F egl_proc(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

std::string egl_error(const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string("EGL: ") + what + " failed (error " + code + ")";
}

// The devices EGL_EXT_device_enumeration lists that are hardware: Mesa also lists a software
// device (EGL_MESA_device_software), which the surfaceless platform already covers.
std::vector<EGLDeviceEXT> hardware_devices() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_device_enumeration") && !has_extension(client, "EGL_EXT_device_base")) return {};
  auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto query_string = egl_proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  if (query_devices == nullptr || query_string == nullptr) return {};
  EGLint count = 0;
  if (!query_devices(0, nullptr, &count) || count <= 0) return {};
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  if (!query_devices(count, devices.data(), &count)) return {};
  devices.resize(static_cast<std::size_t>(count));
  std::vector<EGLDeviceEXT> hardware;
  for (EGLDeviceEXT d : devices)
    if (!has_extension(query_string(d, EGL_EXTENSIONS), "EGL_MESA_device_software")) hardware.push_back(d);
  return hardware;
}

class EglContext final : public GlContext {
 public:
  explicit EglContext(EglPlatform platform) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (get_display == nullptr) throw std::runtime_error("EGL: no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
    std::string platform_name;
    if (platform == EglPlatform::Device) {
      if (!has_extension(client, "EGL_EXT_platform_device"))
        throw std::runtime_error("EGL: the device platform (EGL_EXT_platform_device) is not available");
      const std::vector<EGLDeviceEXT> devices = hardware_devices();
      if (devices.empty()) throw std::runtime_error("EGL: no hardware EGL device (GPU) found");
      display_ = get_display(EGL_PLATFORM_DEVICE_EXT, devices.front(), nullptr);
      platform_name = "EGL device";
    } else {
      if (!has_extension(client, "EGL_MESA_platform_surfaceless"))
        throw std::runtime_error("EGL: Mesa's surfaceless platform (EGL_MESA_platform_surfaceless) is not available");
      display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      platform_name = "EGL surfaceless";
    }
    if (display_ == EGL_NO_DISPLAY) throw std::runtime_error(egl_error("eglGetPlatformDisplayEXT"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) throw std::runtime_error(egl_error("eglInitialize"));
    if (!has_extension(eglQueryString(display_, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
      throw std::runtime_error("EGL: the display lacks EGL_KHR_surfaceless_context");
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(egl_error("eglBindAPI(EGL_OPENGL_API)"));

    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display_, config_attributes, &config, 1, &configs) || configs < 1)
      throw std::runtime_error(egl_error("eglChooseConfig (OpenGL, no surface)"));
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
    if (context_ == EGL_NO_CONTEXT) throw std::runtime_error(egl_error("eglCreateContext (OpenGL 3.3 core)"));
    make_current();
    using GetString = const unsigned char* (*)(EGLenum);
    auto get_string = reinterpret_cast<GetString>(eglGetProcAddress("glGetString"));
    if (get_string == nullptr) throw std::runtime_error("EGL: no glGetString");
    auto text = [&](EGLenum what) {
      const unsigned char* s = get_string(what);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    description_ = platform_name + ": " + text(kGlRenderer) + ", OpenGL " + text(kGlVersion);
  }

  // The display is left initialised: EGL displays are per process and not reference-counted, so
  // eglTerminate here would pull it from under the other renderers' contexts on other threads.
  ~EglContext() override {
    if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
  }

  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current() override {
    if (eglGetCurrentContext() == context_) return;
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw std::runtime_error(egl_error("eglMakeCurrent"));
  }

  // EGL 1.5 returns core GL functions too (EGL_KHR_get_all_proc_addresses).
  GlProc get_proc_address(const char* name) const override { return eglGetProcAddress(name); }

  std::string description() const override { return description_; }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string description_;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context(EglPlatform platform) { return std::make_unique<EglContext>(platform); }

bool egl_device_available() {
  try {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    return has_extension(client, "EGL_EXT_platform_device") && !hardware_devices().empty();
  } catch (...) {
    return false;
  }
}

}  // namespace mvskel::sim::render
