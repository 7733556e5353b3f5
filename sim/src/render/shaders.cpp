#include "render/shaders.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace mvskel::sim::render {
namespace {

// Positions and normals arrive posed in the world frame; the vertex shaders move them into the
// camera frame (OpenCV axes) and project with the pinhole K (render/gl_projection.hpp). Each pass
// passes on only the varyings its fragment shader reads: on llvmpipe triangle setup cost grows
// with their number and dominates the cost of a person.
#define MVSKEL_VERTEX_INPUTS_GLSL                       \
  "#version 330 core\n"                                 \
  "layout(location = 0) in vec3 position_world;\n"      \
  "layout(location = 1) in vec3 normal_world;\n"        \
  "layout(location = 2) in vec3 albedo_rgb;\n"          \
  "layout(location = 3) in uint body_part;\n"           \
  "uniform mat4 camera_from_world;\n"                   \
  "uniform mat4 clip_from_camera;\n"                    \
  "out vec3 p_camera;\n"                                \
  "out vec3 n_camera;\n"                                \
  "flat out uint part;\n"

// Albedo for the depth pass is the Rec. 709 luma of the vertex colour: the sensor model uses it
// as the surface's IR reflectance (dark surfaces drop out, shared/notes/kinect-v2.md).
constexpr const char* kDepthVertexShader = MVSKEL_VERTEX_INPUTS_GLSL R"(
out float reflectance;
void main() {
  p_camera = (camera_from_world * vec4(position_world, 1.0)).xyz;
  n_camera = mat3(camera_from_world) * normal_world;
  reflectance = dot(albedo_rgb, vec3(0.2126, 0.7152, 0.0722));
  part = body_part;
  gl_Position = clip_from_camera * vec4(p_camera, 1.0);
}
)";

constexpr const char* kColourVertexShader = MVSKEL_VERTEX_INPUTS_GLSL R"(
out vec3 albedo;
void main() {
  p_camera = (camera_from_world * vec4(position_world, 1.0)).xyz;
  n_camera = mat3(camera_from_world) * normal_world;
  albedo = albedo_rgb;
  part = body_part;
  gl_Position = clip_from_camera * vec4(p_camera, 1.0);
}
)";

// Shared by both fragment shaders: the triangle's plane as 1/z = a x + b y + c over normalised
// image coordinates (x, y) = (X/Z, Y/Z). The lens resampler evaluates it at the exact ray of each
// distorted pixel, so depth stays the true z of the hit point although the lens remap picks its
// source pixel nearest-neighbour. dFdx/dFdy of p_camera are differences of points on the same
// triangle's plane (helper pixels extrapolate it), so their cross product is the face normal.
// Seen edge-on (the plane through the eye) the plane degenerates; then z is kept constant.
#define MVSKEL_PLANE_GLSL                                                                       \
  "vec4 inverse_depth_plane(vec3 p, out vec3 face) {\n"                                          \
  "  face = cross(dFdx(p), dFdy(p));\n"                                                          \
  "  float d = dot(face, p);\n"                                                                  \
  "  if (abs(d) > 1e-4 * length(face) * length(p)) return vec4(face / d, p.z);\n"                \
  "  return vec4(0.0, 0.0, 1.0 / p.z, p.z);\n"                                                   \
  "}\n"

// Depth pass. Target 0: the plane (a, b, c) and z at the pixel centre. Target 1 (16-bit integers):
// instance (person id + 1, 0 = room), body part, cos(incidence) and albedo in 1/65535 steps.
constexpr const char* kDepthFragmentShader = "#version 330 core\n"
    "in vec3 p_camera;\nin vec3 n_camera;\nin float reflectance;\nflat in uint part;\n"
    "uniform uint instance_label;\n"
    "layout(location = 0) out vec4 plane_out;\n"
    "layout(location = 1) out uvec4 label_out;\n"
    MVSKEL_PLANE_GLSL R"(
void main() {
  vec3 face;
  plane_out = inverse_depth_plane(p_camera, face);
  vec3 n = dot(n_camera, n_camera) > 1e-12 ? normalize(n_camera) : normalize(face);
  float cos_incidence = min(abs(dot(n, normalize(p_camera))), 1.0);
  label_out = uvec4(instance_label, part, uint(cos_incidence * 65535.0 + 0.5),
                    uint(clamp(reflectance, 0.0, 1.0) * 65535.0 + 0.5));
}
)";

// Colour pass: Lambert under a key and a fill light fixed in the world (z up; the renderer hands
// their directions over in the camera frame) plus ambient and a weak head light so that faces
// turned from both lights still show shape, and a mild Blinn-Phong highlight from the key light.
// No shadows. Written as B, G, R, A so the readback is a plain copy into an OpenCV BGRA image.
constexpr const char* kColourFragmentShader = "#version 330 core\n"
    "in vec3 p_camera;\nin vec3 n_camera;\nin vec3 albedo;\nflat in uint part;\n"
    "uniform uint instance_label;\n"
    "uniform vec3 key_light_camera;\n"
    "uniform vec3 fill_light_camera;\n"
    "layout(location = 0) out vec4 bgra_out;\n"
    "layout(location = 1) out vec4 plane_out;\n"
    "layout(location = 2) out uvec2 label_out;\n"
    MVSKEL_PLANE_GLSL R"(
void main() {
  vec3 face;
  plane_out = inverse_depth_plane(p_camera, face);
  vec3 n = dot(n_camera, n_camera) > 1e-12 ? normalize(n_camera) : normalize(face);
  if (!gl_FrontFacing) n = -n;
  vec3 v = -normalize(p_camera);
  float light = 0.30 + 0.55 * max(dot(n, key_light_camera), 0.0) + 0.25 * max(dot(n, fill_light_camera), 0.0)
              + 0.15 * max(dot(n, v), 0.0);
  float highlight = 0.08 * pow(max(dot(n, normalize(key_light_camera + v)), 0.0), 24.0);
  vec3 rgb = clamp(albedo * light + vec3(highlight), 0.0, 1.0);
  bgra_out = vec4(rgb.b, rgb.g, rgb.r, 1.0);
  label_out = uvec2(instance_label, part);
}
)";

GLuint compile(const GlFunctions& gl, GLenum type, const char* source, const char* name) {
  const GLuint shader = gl.CreateShader(type);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    gl.GetShaderInfoLog(shader, length, nullptr, log.data());
    gl.DeleteShader(shader);
    throw std::runtime_error(std::string("GLSL compile error in ") + name + ": " + log.data());
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const GlFunctions& gl, Pass pass) : gl_(gl) {
  const char* name = pass == Pass::Depth ? "depth pass" : "colour pass";
  const GLuint vs =
      compile(gl, GL_VERTEX_SHADER, pass == Pass::Depth ? kDepthVertexShader : kColourVertexShader, name);
  GLuint fs = 0;
  try {
    fs = compile(gl, GL_FRAGMENT_SHADER, pass == Pass::Depth ? kDepthFragmentShader : kColourFragmentShader, name);
  } catch (...) {
    gl.DeleteShader(vs);
    throw;
  }
  id_ = gl.CreateProgram();
  gl.AttachShader(id_, vs);
  gl.AttachShader(id_, fs);
  gl.LinkProgram(id_);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetProgramiv(id_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    gl.GetProgramInfoLog(id_, length, nullptr, log.data());
    gl.DeleteProgram(id_);
    throw std::runtime_error(std::string("GLSL link error in ") + name + ": " + log.data());
  }
  camera_from_world_ = gl.GetUniformLocation(id_, "camera_from_world");
  clip_from_camera_ = gl.GetUniformLocation(id_, "clip_from_camera");
  instance_label_ = gl.GetUniformLocation(id_, "instance_label");
  key_light_ = gl.GetUniformLocation(id_, "key_light_camera");
  fill_light_ = gl.GetUniformLocation(id_, "fill_light_camera");
  gl.check(name);
}

ShaderProgram::~ShaderProgram() { gl_.DeleteProgram(id_); }

}  // namespace mvskel::sim::render
