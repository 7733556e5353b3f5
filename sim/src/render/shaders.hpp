#pragma once
// The renderer's GLSL programs: one vertex shader shared by a depth pass (plane of the surface, cos
// of incidence, albedo, labels) and a colour pass (lit colour, plane, labels).
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render/gl_functions.hpp"

namespace mvskel::sim::render {

// Vertex attribute locations (the mesh uploader binds its buffers to these).
inline constexpr GLuint kAttributePosition = 0;
inline constexpr GLuint kAttributeNormal = 1;
inline constexpr GLuint kAttributeColour = 2;
inline constexpr GLuint kAttributePart = 3;

enum class Pass { Depth, Colour };

class ShaderProgram {
 public:
  ShaderProgram(const GlFunctions& gl, Pass pass);  // throws std::runtime_error with the GLSL log
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { gl_.UseProgram(id_); }
  // The view's matrices (gl_projection.hpp); GLM stores them column-major, as GL takes them.
  void set_camera_from_world(const glm::mat4& m) const {
    gl_.UniformMatrix4fv(camera_from_world_, 1, GL_FALSE, glm::value_ptr(m));
  }
  void set_clip_from_camera(const glm::mat4& m) const {
    gl_.UniformMatrix4fv(clip_from_camera_, 1, GL_FALSE, glm::value_ptr(m));
  }
  void set_instance_label(unsigned label) const { gl_.Uniform1ui(instance_label_, label); }
  // Unit directions towards the colour pass's key and fill lights, in the camera frame.
  void set_lights_camera(const glm::vec3& key, const glm::vec3& fill) const {
    if (key_light_ >= 0) gl_.Uniform3fv(key_light_, 1, glm::value_ptr(key));
    if (fill_light_ >= 0) gl_.Uniform3fv(fill_light_, 1, glm::value_ptr(fill));
  }

 private:
  const GlFunctions& gl_;
  GLuint id_ = 0;
  GLint camera_from_world_ = -1, clip_from_camera_ = -1, instance_label_ = -1, key_light_ = -1, fill_light_ = -1;
};

}  // namespace mvskel::sim::render
