#pragma once
// The off-screen renderer: for one camera at one instant, the colour view at the colour camera's
// intrinsics and the depth view at the depth camera's own intrinsics and pose, each with metric z,
// instance and body-part labels (rendered_view.hpp), lens distortion applied. It draws with
// OpenGL 3.3 core through a GlContext (OSMesa by default). docs/renderer.md explains the passes.
//
// Not thread-safe: one Renderer per thread (each has its own context).
#include <memory>
#include <span>
#include <string>

#include "mvskel/core/rig.hpp"
#include "mvskel/sim/mesh.hpp"
#include "mvskel/sim/render/gl_context.hpp"
#include "mvskel/sim/render/rendered_view.hpp"

namespace mvskel::sim::render {

struct RendererOptions {
  double near_m = 0.1;   // clipping planes of every view; nothing nearer or farther is drawn
  double far_m = 20.0;
  // TriangleMesh's contract is counter-clockwise from outside, so back faces are culled; turn it
  // off for meshes that break the contract (single-sided quads seen from behind).
  bool cull_back_faces = true;
  Rgb8 background{205, 205, 200};  // colour where nothing was hit (depth 0 there): a pale ceiling
};

// A posed person for one render: its mesh in the world frame and its id (instance label id + 1).
// Static attributes (colours, parts, indices) are uploaded once per id and again only when they
// change; positions and normals every call. Pass the same person with the same id every frame.
// GPU buffers are kept for every id ever rendered (a few hundred kB per person) until the
// Renderer is destroyed.
struct PersonMeshRef {
  int person_id = 0;                  // 0 .. 65534
  const TriangleMesh* mesh = nullptr; // not null
};

class Renderer {
 public:
  // context: the GL context to draw with; null creates an OSMesa one. Throws std::runtime_error if
  // no OpenGL 3.3 core context is available, InputError for bad options (near_m <= 0, far <= near).
  explicit Renderer(RendererOptions options = {}, std::unique_ptr<GlContext> context = nullptr);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // The static scene (room, furniture: instance 0), uploaded once; replaces the previous one.
  // Throws InputError for a malformed mesh.
  void set_scene_meshes(std::span<const TriangleMesh> meshes);

  // The depth (IR) camera's view of a Kinect: calib.depth intrinsics at T_world_depth().
  DepthView render_depth(const core::RigCamera& camera, std::span<const PersonMeshRef> people);
  // The colour camera's view: calib.colour intrinsics at T_world_colour.
  ColourView render_colour(const core::RigCamera& camera, std::span<const PersonMeshRef> people);

  // The same for any pinhole camera at any pose. The overloads taking `out` write into its Mats,
  // reallocating only if the size or type differs: the fastest path for a stream, but the Mats'
  // previous contents are overwritten (clone what you keep). Throws InputError for an empty or
  // invalid camera, a non-finite pose, a bad person id or a malformed mesh.
  void render_depth(const core::PinholeCamera& camera, const core::Isometry3& T_world_camera,
                    std::span<const PersonMeshRef> people, DepthView& out);
  void render_colour(const core::PinholeCamera& camera, const core::Isometry3& T_world_camera,
                     std::span<const PersonMeshRef> people, ColourView& out);

  // "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6".
  std::string context_description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mvskel::sim::render
