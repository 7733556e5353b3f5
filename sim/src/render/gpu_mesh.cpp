#include "render/gpu_mesh.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include "mvskel/core/error.hpp"
#include "render/shaders.hpp"

namespace mvskel::sim::render {
namespace {

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void check_lengths(const TriangleMesh& m, const std::string& what) {
  const std::size_t n = m.positions_m.size();
  auto mismatch = [&](const char* field, std::size_t size) {
    return core::InputError(what + " mesh: " + field + " has " + std::to_string(size) +
                            " entries but positions_m has " + std::to_string(n));
  };
  if (m.normals.size() != n) throw mismatch("normals", m.normals.size());
  if (m.colours.size() != n) throw mismatch("colours", m.colours.size());
  if (m.parts.size() != n) throw mismatch("parts", m.parts.size());
}

}  // namespace

void validate_mesh(const TriangleMesh& m, const std::string& what) {
  check_lengths(m, what);
  if (m.indices.size() % 3 != 0)
    throw core::InputError(what + " mesh: indices has " + std::to_string(m.indices.size()) +
                           " entries, not a multiple of 3");
  if (m.indices.size() > static_cast<std::size_t>(std::numeric_limits<GLsizei>::max()) ||
      m.positions_m.size() > static_cast<std::size_t>(std::numeric_limits<std::uint32_t>::max()))
    throw core::InputError(what + " mesh: too large for the renderer");
  const std::size_t n = m.positions_m.size();
  for (std::size_t i = 0; i < m.indices.size(); ++i)
    if (m.indices[i] >= n)
      throw core::InputError(what + " mesh: indices[" + std::to_string(i) + "] = " + std::to_string(m.indices[i]) +
                       " is out of range (" + std::to_string(n) + " vertices)");
  for (std::size_t i = 0; i < m.parts.size(); ++i)
    if (static_cast<unsigned>(m.parts[i]) >= static_cast<unsigned>(core::BodyPart::Count))
      throw core::InputError(what + " mesh: parts[" + std::to_string(i) + "] = " +
                       std::to_string(static_cast<unsigned>(m.parts[i])) + " is not a core::BodyPart");
}

GpuMesh::GpuMesh(const GlFunctions& gl) : gl_(gl) {
  gl_.GenVertexArrays(1, &vao_);
  GLuint buffers[5];
  gl_.GenBuffers(5, buffers);
  position_buffer_ = buffers[0];
  normal_buffer_ = buffers[1];
  colour_buffer_ = buffers[2];
  part_buffer_ = buffers[3];
  index_buffer_ = buffers[4];
  gl_.BindVertexArray(vao_);
  // Eigen::Vector3f is three packed floats, Rgb8 three bytes, BodyPart one byte: the std::vectors
  // are uploaded as they are.
  static_assert(sizeof(Eigen::Vector3f) == 12 && sizeof(Rgb8) == 3 && sizeof(core::BodyPart) == 1);
  gl_.BindBuffer(GL_ARRAY_BUFFER, position_buffer_);
  gl_.VertexAttribPointer(kAttributePosition, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
  gl_.EnableVertexAttribArray(kAttributePosition);
  gl_.BindBuffer(GL_ARRAY_BUFFER, normal_buffer_);
  gl_.VertexAttribPointer(kAttributeNormal, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
  gl_.EnableVertexAttribArray(kAttributeNormal);
  gl_.BindBuffer(GL_ARRAY_BUFFER, colour_buffer_);
  gl_.VertexAttribPointer(kAttributeColour, 3, GL_UNSIGNED_BYTE, GL_TRUE, 3, nullptr);
  gl_.EnableVertexAttribArray(kAttributeColour);
  gl_.BindBuffer(GL_ARRAY_BUFFER, part_buffer_);
  gl_.VertexAttribIPointer(kAttributePart, 1, GL_UNSIGNED_BYTE, 1, nullptr);
  gl_.EnableVertexAttribArray(kAttributePart);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
  gl_.BindVertexArray(0);
  gl_.check("creating a mesh's vertex arrays");
}

GpuMesh::~GpuMesh() {
  const GLuint buffers[5] = {position_buffer_, normal_buffer_, colour_buffer_, part_buffer_, index_buffer_};
  gl_.DeleteBuffers(5, buffers);
  gl_.DeleteVertexArrays(1, &vao_);
}

void GpuMesh::upload_static(const TriangleMesh& m) {
  const std::size_t n = m.positions_m.size();
  vertex_count_ = n;
  index_count_ = static_cast<GLsizei>(m.indices.size());
  // Dynamic buffers are (re)allocated here, at their final size, so that per-frame updates are
  // glBufferSubData into existing storage.
  gl_.BindBuffer(GL_ARRAY_BUFFER, position_buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(n * 12), nullptr, GL_STREAM_DRAW);
  gl_.BindBuffer(GL_ARRAY_BUFFER, normal_buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(n * 12), nullptr, GL_STREAM_DRAW);
  gl_.BindBuffer(GL_ARRAY_BUFFER, colour_buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(n * 3), m.colours.data(), GL_STATIC_DRAW);
  gl_.BindBuffer(GL_ARRAY_BUFFER, part_buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(n), m.parts.data(), GL_STATIC_DRAW);
  gl_.BindVertexArray(vao_);
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * 4), m.indices.data(),
                 GL_STATIC_DRAW);
  gl_.BindVertexArray(0);
  colours_ = m.colours;
  parts_ = m.parts;
  indices_ = m.indices;
  has_static_ = true;
}

void GpuMesh::update(const TriangleMesh& m, const std::string& what) {
  check_lengths(m, what);
  if (!has_static_ || !same_bytes(colours_, m.colours) || !same_bytes(parts_, m.parts) ||
      !same_bytes(indices_, m.indices)) {
    validate_mesh(m, what);
    upload_static(m);
  }
  const auto bytes = static_cast<GLsizeiptr>(vertex_count_ * 12);
  if (bytes == 0) return;
  gl_.BindBuffer(GL_ARRAY_BUFFER, position_buffer_);
  gl_.BufferSubData(GL_ARRAY_BUFFER, 0, bytes, m.positions_m.data());
  gl_.BindBuffer(GL_ARRAY_BUFFER, normal_buffer_);
  gl_.BufferSubData(GL_ARRAY_BUFFER, 0, bytes, m.normals.data());
}

void GpuMesh::draw() const {
  if (index_count_ == 0) return;
  gl_.BindVertexArray(vao_);
  gl_.DrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace mvskel::sim::render
