// The exported C entry points, generated from entry_points.def, and the table behind
// OSMesaGetProcAddress. Every GL call first finds the thread's current context (a
// call without one does nothing, GL 2.1 section 2.1), then enforces the
// glBegin/glEnd rule of section 2.6.3, and never lets a C++ exception reach the C
// caller: running out of memory becomes GL_OUT_OF_MEMORY; any other exception is a
// bug of softlight's and is reported as one (report_exception).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <string_view>

#include "gl/api.hpp"
#include "softlight/error.hpp"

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

// Debug builds always stop at an internal error; release builds only when asked to
// (the test suite asks), since a program that merely uses GL should keep running.
bool abort_on_internal_error() {
#ifdef NDEBUG
  const char* v = std::getenv("SOFTLIGHT_ABORT_ON_INTERNAL_ERROR");
  return v != nullptr && std::strcmp(v, "1") == 0;
#else
  return true;
#endif
}

[[gnu::cold]] void internal_error(const char* entry_point, const char* what) noexcept {
  std::fprintf(stderr, "softlight-gl: internal error in %s: %s\n", entry_point, what);
  if (abort_on_internal_error()) std::abort();
}

// What the exception being handled means to the GL program that called `entry_point`.
// Only allocation failure, and the engine refusing a request beyond its limits
// (LimitError: sizes and memory), is GL_OUT_OF_MEMORY. Anything else (an index out of
// range, a broken precondition) is softlight's bug: GL has no error that says so and
// GL_OUT_OF_MEMORY would send the program looking for a leak, so the GL error stays
// as it is and the message on stderr is the report.
[[gnu::cold]] void report_exception(Context* c, const char* entry_point) noexcept {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    if (c) c->set_error(GL_OUT_OF_MEMORY);
  } catch (const LimitError&) {
    if (c) c->set_error(GL_OUT_OF_MEMORY);
  } catch (const std::exception& e) {
    internal_error(entry_point, e.what());
  } catch (...) {
    internal_error(entry_point, "an exception of unknown type");
  }
}
}  // namespace

Context* current_context() { return t_current; }
void set_current_context(Context* c) { t_current = c; }

}  // namespace softlight::gl

using softlight::gl::Context;
using softlight::gl::nothing;

// Entry points are the only symbols with default visibility (the rest is hidden).
#define SL_EXPORT __attribute__((visibility("default")))
#define SL_CALL_WITH_CONTEXT(...) (*c __VA_OPT__(, ) __VA_ARGS__)

// An entry point that needs a current context; `outside_begin_end`: one that section
// 2.6.3 does not allow between glBegin and glEnd (GL_INVALID_OPERATION there).
#define SL_CONTEXT_ENTRY(ret, name, params, args, outside_begin_end)        \
  extern "C" SL_EXPORT ret GLAPIENTRY name params {                          \
    Context* c = softlight::gl::t_current;                                   \
    if (!c) return nothing<ret>();                                           \
    if (outside_begin_end && c->in_begin_end) {                              \
      c->set_error(GL_INVALID_OPERATION);                                    \
      return nothing<ret>();                                                 \
    }                                                                        \
    try {                                                                    \
      return softlight::gl::api::name SL_CALL_WITH_CONTEXT args;             \
    } catch (...) {                                                          \
      softlight::gl::report_exception(c, #name);                             \
      return nothing<ret>();                                                 \
    }                                                                        \
  }
#define SL_GL(ret, name, params, args) SL_CONTEXT_ENTRY(ret, name, params, args, true)
#define SL_GL_BE(ret, name, params, args) SL_CONTEXT_ENTRY(ret, name, params, args, false)
#define SL_FREE(ret, name, params, args)                                     \
  extern "C" SL_EXPORT ret GLAPIENTRY name params {                              \
    try {                                                                    \
      return softlight::gl::api::name args;                                  \
    } catch (...) {                                                          \
      softlight::gl::report_exception(softlight::gl::t_current, #name);      \
      return nothing<ret>();                                                 \
    }                                                                        \
  }
#include "gl/entry_points.def"
#undef SL_GL
#undef SL_CONTEXT_ENTRY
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
