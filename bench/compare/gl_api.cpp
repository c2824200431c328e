#include "gl_api.hpp"

#include <dlfcn.h>

#include <stdexcept>

namespace compare {

namespace {

template <typename Fn>
void resolve_dl(const GlApi& api, Fn& fn, const char* name) {
  fn = reinterpret_cast<Fn>(dlsym(api.handle, name));
  if (!fn) throw std::runtime_error(api.path + ": no symbol " + name);
}

template <typename Fn>
void resolve_proc(const GlApi& api, Fn& fn, const char* name) {
  fn = reinterpret_cast<Fn>(api.osmesa.GetProcAddress(name));
  if (!fn) throw std::runtime_error(api.path + ": OSMesaGetProcAddress(\"" + name + "\") is NULL");
}

}  // namespace

GlApi load_gl(const std::string& path, bool want_glsl) {
  GlApi api;
  api.path = path;
  api.handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
  if (!api.handle) {
    const char* why = dlerror();
    throw std::runtime_error("dlopen " + path + ": " + (why ? why : "failed"));
  }
#define COMPARE_RESOLVE(ret, name, params) resolve_dl(api, api.name, "gl" #name);
  COMPARE_GL_1X_ENTRY_POINTS(COMPARE_RESOLVE)
#undef COMPARE_RESOLVE
#define COMPARE_RESOLVE(ret, name, params) resolve_dl(api, api.osmesa.name, "OSMesa" #name);
  COMPARE_OSMESA_ENTRY_POINTS(COMPARE_RESOLVE)
#undef COMPARE_RESOLVE
  if (want_glsl) {
#define COMPARE_RESOLVE(ret, name, params) resolve_proc(api, api.name, "gl" #name);
    COMPARE_GL_20_ENTRY_POINTS(COMPARE_RESOLVE)
#undef COMPARE_RESOLVE
  }
  return api;
}

}  // namespace compare
