// The quadric object of <GL/glu.h>, declared there in the global namespace.
#pragma once

#include <GL/glu.h>

class GLUquadric {
 public:
  GLenum normals = GLU_SMOOTH;
  GLenum orientation = GLU_OUTSIDE;
  GLenum draw_style = GLU_FILL;
  bool texture = false;
  void(GLAPIENTRY* error_callback)(GLenum) = nullptr;
  // Reports a GLU error through the GLU_ERROR callback (GLU 1.3 section 6.2).
  void error(GLenum code) const {
    if (error_callback) error_callback(code);
  }
};
