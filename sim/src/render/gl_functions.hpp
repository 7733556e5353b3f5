#pragma once
// The OpenGL entry points the renderer uses, loaded by name through GlContext::get_proc_address
// (no loader library: the list is short). Types and constants come from Khronos' glcorearb.h.
#include <GL/glcorearb.h>

#include <string>

#include "mvskel/sim/render/gl_context.hpp"

namespace mvskel::sim::render {

#define MVSKEL_GL_FUNCTIONS(X)                                      \
  X(PFNGLGETERRORPROC, GetError)                                    \
  X(PFNGLGETSTRINGPROC, GetString)                                  \
  X(PFNGLVIEWPORTPROC, Viewport)                                    \
  X(PFNGLENABLEPROC, Enable)                                        \
  X(PFNGLDISABLEPROC, Disable)                                      \
  X(PFNGLFRONTFACEPROC, FrontFace)                                  \
  X(PFNGLCULLFACEPROC, CullFace)                                    \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                  \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                  \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                              \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                              \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv)                          \
  X(PFNGLCLEARBUFFERUIVPROC, ClearBufferuiv)                        \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                      \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                      \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)      \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)        \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                    \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                    \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)              \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)              \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                \
  X(PFNGLBUFFERDATAPROC, BufferData)                                \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                          \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                          \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                      \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                      \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)              \
  X(PFNGLVERTEXATTRIBIPOINTERPROC, VertexAttribIPointer)            \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)      \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                            \
  X(PFNGLCREATESHADERPROC, CreateShader)                            \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                            \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                          \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                              \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                    \
  X(PFNGLDELETESHADERPROC, DeleteShader)                            \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                          \
  X(PFNGLATTACHSHADERPROC, AttachShader)                            \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                              \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                            \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                  \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                          \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                    \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                \
  X(PFNGLUNIFORM1UIPROC, Uniform1ui)

struct GlFunctions {
#define MVSKEL_GL_DECLARE(type, name) type name = nullptr;
  MVSKEL_GL_FUNCTIONS(MVSKEL_GL_DECLARE)
#undef MVSKEL_GL_DECLARE

  // Loads every entry point; throws std::runtime_error naming the first one missing.
  explicit GlFunctions(const GlContext& context);

  // Throws std::runtime_error("GL error 0x.. after <what>") if the GL error flag is set.
  void check(const char* what) const;
};

}  // namespace mvskel::sim::render
