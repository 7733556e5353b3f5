// The renderer: one depth pass and one colour pass per view, each a single draw of every mesh
// into several render targets at once, read back into preallocated buffers and resampled through
// the lens (render/lens_resampler.hpp).
#include "mvskel/sim/render/renderer.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include "mvskel/core/error.hpp"
#include "render/gl_functions.hpp"
#include "render/gl_projection.hpp"
#include "render/gpu_mesh.hpp"
#include "render/lens_resampler.hpp"
#include "render/render_target.hpp"
#include "render/shaders.hpp"
#include "render/rig_camera_views.hpp"

namespace mvskel::sim::render {

namespace {

constexpr int kMaxPersonId = 65534;  // instance label id + 1 must fit CV_16U

// Directions towards the colour pass's two lights in the world (z up): a key light high above
// one side of the room and a weaker fill from the opposite side (shaders.cpp weighs them).
const Eigen::Vector3d kKeyLightWorld = Eigen::Vector3d(0.35, 0.55, 0.87).normalized();
const Eigen::Vector3d kFillLightWorld = Eigen::Vector3d(-2.0, -1.0, 2.0).normalized();

std::vector<AttachmentFormat> depth_pass_attachments() {
  return {{GL_RGBA32F, GL_RGBA, GL_FLOAT, false, {}},
          {GL_RGBA16UI, GL_RGBA_INTEGER, GL_UNSIGNED_SHORT, true, {}}};
}

std::vector<AttachmentFormat> colour_pass_attachments(const Rgb8& background) {
  return {{GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, false,
           {background.b / 255.0f, background.g / 255.0f, background.r / 255.0f, 1.0f}},
          {GL_RGBA32F, GL_RGBA, GL_FLOAT, false, {}},
          {GL_RG16UI, GL_RG_INTEGER, GL_UNSIGNED_SHORT, true, {}}};
}

// Everything one view needs besides the meshes: the lens maps, the ideal-image render target and
// the readback buffers, allocated when a camera with these intrinsics is first seen.
struct ViewResources {
  LensResampler lens;
  std::unique_ptr<RenderTarget> target;
  std::vector<float> plane;           // 4 floats per ideal pixel
  std::vector<std::uint16_t> labels;  // 4 (depth pass) or 2 (colour pass) per ideal pixel
  cv::Mat bgra;                       // colour pass only
  cv::Mat scratch;
};

}  // namespace

struct Renderer::Impl {
  RendererOptions options;
  std::unique_ptr<GlContext> context;
  render::GlFunctions gl;
  ShaderProgram depth_program;
  ShaderProgram colour_program;
  std::vector<std::unique_ptr<GpuMesh>> scene_meshes;
  std::map<int, std::unique_ptr<GpuMesh>> person_meshes;
  std::vector<std::unique_ptr<ViewResources>> depth_views, colour_views;

  Impl(RendererOptions o, std::unique_ptr<GlContext> c)
      : options(o), context(std::move(c)), gl((context->make_current(), *context)),
        depth_program(gl, Pass::Depth), colour_program(gl, Pass::Colour) {}

  ~Impl() {
    // GL objects must be deleted with their context current.
    context->make_current();
    scene_meshes.clear();
    person_meshes.clear();
    depth_views.clear();
    colour_views.clear();
  }

  ViewResources& resources(const core::PinholeCamera& camera, const core::Isometry3& T_world_camera, Pass pass,
                           const std::string& what) {
    if (!T_world_camera.matrix().allFinite()) throw core::InputError(what + ": pose T_world_camera is not finite");
    auto& cache = pass == Pass::Depth ? depth_views : colour_views;
    for (auto& r : cache)
      if (render::same_intrinsics(r->lens.output, camera)) return *r;
    auto r = std::make_unique<ViewResources>();
    r->lens = render::make_lens_resampler(camera, what);
    const int w = r->lens.ideal.width_px, h = r->lens.ideal.height_px;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    r->target = std::make_unique<RenderTarget>(
        gl, w, h, pass == Pass::Depth ? depth_pass_attachments() : colour_pass_attachments(options.background));
    r->plane.resize(4 * n);
    r->labels.resize((pass == Pass::Depth ? 4 : 2) * n);
    if (pass == Pass::Colour) r->bgra.create(h, w, CV_8UC4);
    cache.push_back(std::move(r));
    return *cache.back();
  }

  // Uploads the people's current poses (their static attributes only when new or changed).
  void upload_people(std::span<const PersonMeshRef> people) {
    for (std::size_t i = 0; i < people.size(); ++i) {
      const PersonMeshRef& p = people[i];
      if (p.person_id < 0 || p.person_id > kMaxPersonId)
        throw core::InputError("person id " + std::to_string(p.person_id) + " is outside 0.." + std::to_string(kMaxPersonId));
      if (p.mesh == nullptr) throw core::InputError("person " + std::to_string(p.person_id) + " has no mesh");
      for (std::size_t j = 0; j < i; ++j)
        if (people[j].person_id == p.person_id)
          throw core::InputError("person id " + std::to_string(p.person_id) + " appears twice in one render");
      auto& slot = person_meshes[p.person_id];
      if (!slot) slot = std::make_unique<GpuMesh>(gl);
      slot->update(*p.mesh, "person " + std::to_string(p.person_id));
    }
  }

  void draw(const ShaderProgram& program, const ViewResources& view, const core::Isometry3& T_world_camera,
            std::span<const PersonMeshRef> people) {
    view.target->bind_and_clear();
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    if (options.cull_back_faces) {
      gl.Enable(GL_CULL_FACE);
      gl.CullFace(GL_BACK);
      gl.FrontFace(GL_CW);  // the projection mirrors y (gl_projection.hpp)
    } else {
      gl.Disable(GL_CULL_FACE);
    }
    program.use();
    const Eigen::Matrix3d R_camera_world = T_world_camera.linear().transpose();
    program.set_camera_from_world(render::camera_from_world(T_world_camera));
    program.set_clip_from_camera(render::clip_from_camera(view.lens.ideal, options.near_m, options.far_m));
    program.set_lights_camera(render::to_glm(R_camera_world * kKeyLightWorld),
                              render::to_glm(R_camera_world * kFillLightWorld));
    // People first: they are usually in front of the room, whose fragments behind them then
    // fail the early depth test before shading.
    for (const PersonMeshRef& p : people) {
      program.set_instance_label(static_cast<unsigned>(p.person_id) + 1);
      person_meshes.at(p.person_id)->draw();
    }
    program.set_instance_label(0);
    for (const auto& mesh : scene_meshes) mesh->draw();
    gl.check("drawing a view");
  }
};

Renderer::Renderer(RendererOptions options, std::unique_ptr<GlContext> context) {
  if (!(options.near_m > 0) || !(options.far_m > options.near_m) || !std::isfinite(options.far_m))
    throw core::InputError("renderer: clipping planes near_m = " + std::to_string(options.near_m) + ", far_m = " +
                     std::to_string(options.far_m) + " need 0 < near_m < far_m < infinity");
  if (!context) context = create_osmesa_context();
  impl_ = std::make_unique<Impl>(options, std::move(context));
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::set_scene_meshes(std::span<const TriangleMesh> meshes) {
  impl_->context->make_current();
  std::vector<std::unique_ptr<GpuMesh>> uploaded;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    auto mesh = std::make_unique<GpuMesh>(impl_->gl);
    mesh->update(meshes[i], "scene mesh " + std::to_string(i));
    uploaded.push_back(std::move(mesh));
  }
  impl_->scene_meshes = std::move(uploaded);
}

void Renderer::render_depth(const core::PinholeCamera& camera, const core::Isometry3& T_world_camera,
                            std::span<const PersonMeshRef> people, DepthView& out) {
  Impl& r = *impl_;
  r.context->make_current();
  ViewResources& view = r.resources(camera, T_world_camera, Pass::Depth, "depth camera");
  r.upload_people(people);
  r.draw(r.depth_program, view, T_world_camera, people);
  view.target->read(0, view.plane.data());
  view.target->read(1, view.labels.data());
  r.gl.check("reading the depth pass");
  render::resample_depth_view(view.lens, view.plane.data(), view.labels.data(), out);
}

void Renderer::render_colour(const core::PinholeCamera& camera, const core::Isometry3& T_world_camera,
                             std::span<const PersonMeshRef> people, ColourView& out) {
  Impl& r = *impl_;
  r.context->make_current();
  ViewResources& view = r.resources(camera, T_world_camera, Pass::Colour, "colour camera");
  r.upload_people(people);
  r.draw(r.colour_program, view, T_world_camera, people);
  view.target->read(0, view.bgra.data);
  view.target->read(1, view.plane.data());
  view.target->read(2, view.labels.data());
  r.gl.check("reading the colour pass");
  render::resample_colour_view(view.lens, view.bgra, view.plane.data(), view.labels.data(), view.scratch, out);
}

DepthView Renderer::render_depth(const core::RigCamera& camera, std::span<const PersonMeshRef> people) {
  return rig_depth_view(*this, camera, people);
}

ColourView Renderer::render_colour(const core::RigCamera& camera, std::span<const PersonMeshRef> people) {
  return rig_colour_view(*this, camera, people);
}

std::string Renderer::context_description() const { return impl_->context->description(); }

}  // namespace mvskel::sim::render
