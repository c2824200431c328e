// The GL 1.x, GL 2.0 shader and OSMesa entry points the comparison calls, resolved at
// run time from one library opened with dlopen.
//
// softlight's libsoftlight-gl and Mesa's libOSMesa both export glClear, glBegin, ...
// Loading each with RTLD_LOCAL | RTLD_DEEPBIND keeps the two sets apart: neither
// library's symbols enter the global scope, and each library's own internal calls bind
// to its own definitions first. The program never calls a gl* function by name (it is
// not linked against either library); every call goes through a GlApi table.
#pragma once

#include <GL/osmesa.h>

#include <string>

// GL 2.0 names (softlight's headers stop at GL 1.1 plus its extensions).
using GLchar = char;
inline constexpr GLenum kGlFragmentShader = 0x8B30;
inline constexpr GLenum kGlVertexShader = 0x8B31;
inline constexpr GLenum kGlCompileStatus = 0x8B81;
inline constexpr GLenum kGlLinkStatus = 0x8B82;
inline constexpr GLenum kGlInfoLogLength = 0x8B84;

namespace compare {

// X(return type, name without the gl prefix, parameter list)
#define COMPARE_GL_1X_ENTRY_POINTS(X)                                                         \
  X(void, Clear, (GLbitfield mask))                                                           \
  X(void, ClearColor, (GLclampf r, GLclampf g, GLclampf b, GLclampf a))                       \
  X(void, ClearDepth, (GLclampd depth))                                                       \
  X(void, Enable, (GLenum cap))                                                               \
  X(void, Disable, (GLenum cap))                                                              \
  X(void, DepthFunc, (GLenum func))                                                           \
  X(void, ShadeModel, (GLenum mode))                                                          \
  X(void, MatrixMode, (GLenum mode))                                                          \
  X(void, LoadIdentity, (void))                                                               \
  X(void, LoadMatrixf, (const GLfloat* m))                                                    \
  X(void, MultMatrixf, (const GLfloat* m))                                                    \
  X(void, PushMatrix, (void))                                                                 \
  X(void, PopMatrix, (void))                                                                  \
  X(void, Viewport, (GLint x, GLint y, GLsizei w, GLsizei h))                                 \
  X(void, Lightfv, (GLenum light, GLenum pname, const GLfloat* params))                       \
  X(void, Lightf, (GLenum light, GLenum pname, GLfloat param))                                \
  X(void, LightModelfv, (GLenum pname, const GLfloat* params))                                \
  X(void, LightModeli, (GLenum pname, GLint param))                                           \
  X(void, Materialfv, (GLenum face, GLenum pname, const GLfloat* params))                     \
  X(void, Materialf, (GLenum face, GLenum pname, GLfloat param))                              \
  X(void, EnableClientState, (GLenum array))                                                  \
  X(void, DisableClientState, (GLenum array))                                                 \
  X(void, VertexPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid* ptr))        \
  X(void, NormalPointer, (GLenum type, GLsizei stride, const GLvoid* ptr))                    \
  X(void, DrawElements, (GLenum mode, GLsizei count, GLenum type, const GLvoid* indices))     \
  X(GLuint, GenLists, (GLsizei range))                                                        \
  X(void, NewList, (GLuint list, GLenum mode))                                                \
  X(void, EndList, (void))                                                                    \
  X(void, CallList, (GLuint list))                                                            \
  X(void, DeleteLists, (GLuint list, GLsizei range))                                          \
  X(void, Finish, (void))                                                                     \
  X(void, PixelStorei, (GLenum pname, GLint param))                                           \
  X(void, ReadPixels,                                                                         \
    (GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, GLvoid* pixels))     \
  X(GLenum, GetError, (void))                                                                 \
  X(const GLubyte*, GetString, (GLenum name))

#define COMPARE_GL_20_ENTRY_POINTS(X)                                                         \
  X(GLuint, CreateShader, (GLenum type))                                                      \
  X(void, ShaderSource, (GLuint shader, GLsizei count, const GLchar* const* src,              \
                         const GLint* length))                                                \
  X(void, CompileShader, (GLuint shader))                                                     \
  X(void, GetShaderiv, (GLuint shader, GLenum pname, GLint* params))                          \
  X(void, GetShaderInfoLog, (GLuint shader, GLsizei size, GLsizei* length, GLchar* log))      \
  X(void, DeleteShader, (GLuint shader))                                                      \
  X(GLuint, CreateProgram, (void))                                                            \
  X(void, AttachShader, (GLuint program, GLuint shader))                                      \
  X(void, LinkProgram, (GLuint program))                                                      \
  X(void, GetProgramiv, (GLuint program, GLenum pname, GLint* params))                        \
  X(void, GetProgramInfoLog, (GLuint program, GLsizei size, GLsizei* length, GLchar* log))    \
  X(void, UseProgram, (GLuint program))                                                       \
  X(void, DeleteProgram, (GLuint program))

#define COMPARE_OSMESA_ENTRY_POINTS(X)                                                        \
  X(OSMesaContext, CreateContextExt,                                                          \
    (GLenum format, GLint depth_bits, GLint stencil_bits, GLint accum_bits,                   \
     OSMesaContext share))                                                                    \
  X(GLboolean, MakeCurrent,                                                                   \
    (OSMesaContext ctx, void* buffer, GLenum type, GLsizei w, GLsizei h))                     \
  X(void, DestroyContext, (OSMesaContext ctx))                                                \
  X(OSMESAproc, GetProcAddress, (const char* name))

struct GlApi {
#define COMPARE_DECLARE(ret, name, params) ret(GLAPIENTRY* name) params = nullptr;
  COMPARE_GL_1X_ENTRY_POINTS(COMPARE_DECLARE)
  // Present only where the implementation has GLSL (Mesa); null for softlight.
  COMPARE_GL_20_ENTRY_POINTS(COMPARE_DECLARE)
#undef COMPARE_DECLARE

  struct OsMesa {
#define COMPARE_DECLARE(ret, name, params) ret(GLAPIENTRY* name) params = nullptr;
    COMPARE_OSMESA_ENTRY_POINTS(COMPARE_DECLARE)
#undef COMPARE_DECLARE
  } osmesa;

  void* handle = nullptr;
  std::string path;
  bool has_glsl() const { return CreateShader != nullptr; }
};

// Opens `path` (a file path, or a soname searched the usual way) and resolves every
// entry point above. GL 1.x and OSMesa names come from dlsym; the GL 2.0 names from
// OSMesaGetProcAddress, which is how an OSMesa program reaches them (Mesa returns a
// no-op stub for any name it does not implement, so `want_glsl` says whether to look).
// Throws std::runtime_error naming the library and the missing symbol. The library
// stays loaded until the process exits: unloading LLVM-based Mesa mid-run is not safe.
GlApi load_gl(const std::string& path, bool want_glsl);

}  // namespace compare
