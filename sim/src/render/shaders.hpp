#pragma once
// The renderer's GLSL programs: one vertex shader shared by a depth pass (plane of the surface, cos
// of incidence, albedo, labels) and a colour pass (lit colour, plane, labels).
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
  // Column-major 4x4 matrices, as GL takes them.
  void set_camera_from_world(const float* m) const { gl_.UniformMatrix4fv(camera_from_world_, 1, GL_FALSE, m); }
  void set_clip_from_camera(const float* m) const { gl_.UniformMatrix4fv(clip_from_camera_, 1, GL_FALSE, m); }
  void set_instance_label(unsigned label) const { gl_.Uniform1ui(instance_label_, label); }
  // Unit directions towards the colour pass's key and fill lights, in the camera frame.
  void set_lights_camera(const float* key_xyz, const float* fill_xyz) const {
    if (key_light_ >= 0) gl_.Uniform3fv(key_light_, 1, key_xyz);
    if (fill_light_ >= 0) gl_.Uniform3fv(fill_light_, 1, fill_xyz);
  }

 private:
  const GlFunctions& gl_;
  GLuint id_ = 0;
  GLint camera_from_world_ = -1, clip_from_camera_ = -1, instance_label_ = -1, key_light_ = -1, fill_light_ = -1;
};

}  // namespace mvskel::sim::render
