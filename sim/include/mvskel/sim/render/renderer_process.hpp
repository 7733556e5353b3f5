#pragma once
// A Renderer in a process of its own (`mvskel-render-worker`), driven from this one: the same
// calls and the same bytes as a Renderer here, with the meshes going to it and the views coming
// back through shared memory.
//
// Why a process: Mesa's llvmpipe (the rasteriser behind OSMesa and behind EGL without a GPU) has
// one rasteriser per screen and a process gets one screen, so every GL context of a process waits
// for the same rasteriser (docs/renderer.md "Threads"). Renderers in separate processes rasterise
// in parallel. The Simulator gives each of its workers one when it has 2+ workers on llvmpipe.
//
// The worker is found by render_worker_path(). It ends when this object is destroyed, and by
// itself when this process ends: either way it reads end-of-file on its socket. Not thread-safe:
// one thread at a time per RendererProcess.
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include <sys/types.h>

#include "mvskel/core/rig.hpp"
#include "mvskel/sim/mesh.hpp"
#include "mvskel/sim/render/gl_context.hpp"
#include "mvskel/sim/render/rendered_view.hpp"
#include "mvskel/sim/render/renderer.hpp"

namespace mvskel::sim::render {

// Where the worker program is: $MVSKEL_RENDER_WORKER when set, else `mvskel-render-worker` in the
// directory of the running program, else the build tree's `bin/mvskel-render-worker`. Throws
// InputError when $MVSKEL_RENDER_WORKER names no file, std::runtime_error naming every place it
// looked when none of the others exists.
std::filesystem::path render_worker_path();

class RendererProcess {
 public:
  // Starts the worker, which creates a context of kind `api` (create_gl_context) and a Renderer
  // with `options`. Throws InputError for bad options, std::runtime_error when the worker cannot
  // be found or started or cannot create its context (with the worker's own message).
  explicit RendererProcess(RendererOptions options = {}, GlApi api = GlApi::OsMesa);
  // Ends the worker (closes its socket, then waits for it; SIGKILL after 5 s).
  ~RendererProcess();
  RendererProcess(RendererProcess&&) noexcept;
  RendererProcess& operator=(RendererProcess&&) noexcept;

  // As Renderer::set_scene_meshes.
  void set_scene_meshes(std::span<const TriangleMesh> meshes);

  // As the Renderer's calls of the same names, but every Mat of the view returned (or written to
  // `out`) points into memory shared with the worker: it stays valid until the next render of
  // the same pass (depth or colour) or until this object is destroyed. Clone what you keep.
  // InputError for what the Renderer rejects (its message, prefixed with the camera's name for
  // the RigCamera overloads); std::runtime_error when the worker died (naming its pid and exit).
  DepthView render_depth(const core::RigCamera& camera, std::span<const PersonMeshRef> people);
  ColourView render_colour(const core::RigCamera& camera, std::span<const PersonMeshRef> people);
  void render_depth(const core::PinholeCamera& camera, const core::Isometry3& T_world_camera,
                    std::span<const PersonMeshRef> people, DepthView& out);
  void render_colour(const core::PinholeCamera& camera, const core::Isometry3& T_world_camera,
                     std::span<const PersonMeshRef> people, ColourView& out);

  // The worker's Renderer::context_description().
  std::string context_description() const;
  pid_t pid() const;  // the worker's process id

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The worker's side: serves requests from `socket_fd` until end-of-file, with the shared memory
// of `request_fd` (meshes in) and `depth_fd` / `colour_fd` (views out). What mvskel-render-worker's
// main() runs; returns its exit status (0 after a clean end-of-file).
int serve_renderer_process(int socket_fd, int request_fd, int depth_fd, int colour_fd);

}  // namespace mvskel::sim::render
