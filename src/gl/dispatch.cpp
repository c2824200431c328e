// The exported C entry points, generated from entry_points.def, and the table behind
// OSMesaGetProcAddress. Every GL call first finds the thread's current context (a
// call without one does nothing, GL 2.1 section 2.1), then enforces the
// glBegin/glEnd rule of section 2.6.3, and never lets a C++ exception reach the C
// caller: running out of memory becomes GL_OUT_OF_MEMORY.
#include <cstring>
#include <new>
#include <string_view>

#include "gl/api.hpp"

namespace softlight::gl {

namespace {
thread_local Context* t_current = nullptr;

// The value a failed call returns: 0, GL_FALSE or a null pointer.
template <class T>
T nothing() {
  return T{};
}
template <>
void nothing<void>() {}
}  // namespace

Context* current_context() { return t_current; }
void set_current_context(Context* c) { t_current = c; }

}  // namespace softlight::gl

using softlight::gl::Context;
using softlight::gl::nothing;

// Entry points are the only symbols with default visibility (the rest is hidden).
#define SL_EXPORT __attribute__((visibility("default")))
#define SL_CALL_WITH_CONTEXT(...) (*c __VA_OPT__(, ) __VA_ARGS__)

#define SL_GL(ret, name, params, args)                                       \
  extern "C" SL_EXPORT ret GLAPIENTRY name params {                              \
    Context* c = softlight::gl::t_current;                                   \
    if (!c) return nothing<ret>();                                           \
    if (c->in_begin_end) {                                                   \
      c->set_error(GL_INVALID_OPERATION);                                    \
      return nothing<ret>();                                                 \
    }                                                                        \
    try {                                                                    \
      return softlight::gl::api::name SL_CALL_WITH_CONTEXT args;             \
    } catch (...) {                                                          \
      c->set_error(GL_OUT_OF_MEMORY);                                        \
      return nothing<ret>();                                                 \
    }                                                                        \
  }
#define SL_GL_BE(ret, name, params, args)                                    \
  extern "C" SL_EXPORT ret GLAPIENTRY name params {                              \
    Context* c = softlight::gl::t_current;                                   \
    if (!c) return nothing<ret>();                                           \
    try {                                                                    \
      return softlight::gl::api::name SL_CALL_WITH_CONTEXT args;             \
    } catch (...) {                                                          \
      c->set_error(GL_OUT_OF_MEMORY);                                        \
      return nothing<ret>();                                                 \
    }                                                                        \
  }
#define SL_FREE(ret, name, params, args)                                     \
  extern "C" SL_EXPORT ret GLAPIENTRY name params {                              \
    try {                                                                    \
      return softlight::gl::api::name args;                                  \
    } catch (...) {                                                          \
      if (Context* c = softlight::gl::t_current) c->set_error(GL_OUT_OF_MEMORY); \
      return nothing<ret>();                                                 \
    }                                                                        \
  }
#include "gl/entry_points.def"
#undef SL_GL
#undef SL_GL_BE
#undef SL_FREE

namespace softlight::gl::api {

namespace {
struct ProcEntry {
  const char* name;
  OSMESAproc proc;
};

#define SL_ENTRY(ret, name, params, args) {#name, reinterpret_cast<OSMESAproc>(&::name)},
#define SL_GL SL_ENTRY
#define SL_GL_BE SL_ENTRY
#define SL_FREE SL_ENTRY
const ProcEntry kProcs[] = {
#include "gl/entry_points.def"
};
#undef SL_GL
#undef SL_GL_BE
#undef SL_FREE
#undef SL_ENTRY
}  // namespace

OSMESAproc OSMesaGetProcAddress(const char* name) {
  if (!name) return nullptr;
  const std::string_view wanted(name);
  for (const ProcEntry& e : kProcs)
    if (wanted == e.name) return e.proc;
  return nullptr;
}

}  // namespace softlight::gl::api
