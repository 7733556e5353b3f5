#pragma once
// A TriangleMesh on the GPU. Colours, parts and indices are static per mesh and uploaded only
// when they change; positions and normals (posed every frame by skinning) are re-uploaded with
// glBufferSubData into buffers allocated once.
#include <string>
#include <vector>

#include "mvskel/sim/mesh.hpp"
#include "render/gl_functions.hpp"

namespace mvskel::sim::render {

// Throws InputError naming `what` ("person 3", "scene mesh 2") if the attribute arrays differ in
// length, the index count is not a multiple of 3, an index is out of range, a part is not a
// BodyPart, or the mesh is too large for 32-bit GL sizes.
void validate_mesh(const TriangleMesh& mesh, const std::string& what);

class GpuMesh {
 public:
  explicit GpuMesh(const GlFunctions& gl);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  // Makes the GPU copy equal to `mesh`: re-uploads static attributes only if they differ from the
  // last upload (compared byte for byte, so no identity assumption is needed), positions and
  // normals always. Validates the mesh when its static part changes, and its array lengths always.
  void update(const TriangleMesh& mesh, const std::string& what);
  void draw() const;
  std::size_t vertex_count() const { return vertex_count_; }

 private:
  void upload_static(const TriangleMesh& mesh);

  const GlFunctions& gl_;
  GLuint vao_ = 0;
  GLuint position_buffer_ = 0, normal_buffer_ = 0, colour_buffer_ = 0, part_buffer_ = 0, index_buffer_ = 0;
  std::size_t vertex_count_ = 0;
  GLsizei index_count_ = 0;
  bool has_static_ = false;
  std::vector<Rgb8> colours_;
  std::vector<core::BodyPart> parts_;
  std::vector<std::uint32_t> indices_;
};

}  // namespace mvskel::sim::render
