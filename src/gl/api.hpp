// Declarations of the implementations of every entry point in entry_points.def. The
// exported C functions (dispatch.cpp) check for a current context and for
// glBegin/glEnd, then call these; GL ones take the current context first.
#pragma once

#include <GL/glu.h>
#include <GL/osmesa.h>

#include "gl/context.hpp"

namespace softlight::gl::api {

#define SL_WITH_CONTEXT(...) (Context & __VA_OPT__(, ) __VA_ARGS__)
#define SL_GL(ret, name, params, args) ret name SL_WITH_CONTEXT params;
#define SL_GL_BE(ret, name, params, args) ret name SL_WITH_CONTEXT params;
#define SL_FREE(ret, name, params, args) ret name params;
#include "gl/entry_points.def"
#undef SL_GL
#undef SL_GL_BE
#undef SL_FREE
#undef SL_WITH_CONTEXT

}  // namespace softlight::gl::api
