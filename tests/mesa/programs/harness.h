/* Shared scaffolding of the Mesa comparison programs.
 *
 * Every program is plain C99 that uses only <GL/gl.h>, <GL/glu.h>, <GL/osmesa.h>
 * and the C library, so the same source builds against Mesa's libOSMesa and
 * against libsoftlight-gl unchanged. A program renders one 256x256 image into an
 * OSMesa RGBA / GL_UNSIGNED_BYTE buffer and writes it as a PAM file (P7,
 * TUPLTYPE RGB_ALPHA, rows top to bottom, GL_VENDOR and GL_RENDERER in header
 * comments) to the path given as argv[1].
 *
 * Exit status: 0 when the image was written and GL reported no error; 1 when
 * GL raised an error (the first one and the step it was noticed at are
 * printed); 2 on usage or I/O errors; 3 when the context could not be made.
 * A GL error means the implementation does not support something the program
 * uses, which the comparison must report as a failure, not as a picture. */
#ifndef SOFTLIGHT_MESA_HARNESS_H
#define SOFTLIGHT_MESA_HARNESS_H

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HARNESS_WIDTH 256
#define HARNESS_HEIGHT 256

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static OSMesaContext harness_context;
static unsigned char *harness_pixels;
static const char *harness_output;
static GLenum harness_first_error = GL_NO_ERROR;
static const char *harness_first_error_step;

/* Records the first GL error with the step it was noticed after. Programs call
 * it after each block of state so a failure names the feature that failed. */
static inline void harness_check(const char *step) {
  GLenum error = glGetError();
  if (error != GL_NO_ERROR && harness_first_error == GL_NO_ERROR) {
    harness_first_error = error;
    harness_first_error_step = step;
  }
}

/* Creates a context with a 24-bit depth buffer bound to a 256x256 RGBA buffer
 * and clears the buffer's bytes so unrendered memory reads the same on both
 * implementations. Returns 0 on success, else the exit status to return. */
static inline int harness_begin(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s OUTPUT.pam\n", argc > 0 ? argv[0] : "program");
    return 2;
  }
  harness_output = argv[1];
  harness_context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!harness_context) {
    fprintf(stderr, "%s: OSMesaCreateContextExt failed\n", argv[0]);
    return 3;
  }
  harness_pixels = (unsigned char *)calloc((size_t)HARNESS_WIDTH * HARNESS_HEIGHT, 4);
  if (!harness_pixels) {
    fprintf(stderr, "%s: out of memory\n", argv[0]);
    return 3;
  }
  if (!OSMesaMakeCurrent(harness_context, harness_pixels, GL_UNSIGNED_BYTE, HARNESS_WIDTH,
                         HARNESS_HEIGHT)) {
    fprintf(stderr, "%s: OSMesaMakeCurrent failed\n", argv[0]);
    return 3;
  }
  harness_check("context creation");
  return 0;
}

static inline const char *harness_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

static inline const char *harness_string(GLenum name) {
  const GLubyte *value = glGetString(name);
  return value ? (const char *)value : "(null)";
}

/* Finishes rendering, writes the image and destroys the context. The OSMesa
 * buffer is bottom-up (OSMESA_Y_UP defaults to 1), the PAM top-down. */
static inline int harness_end(void) {
  FILE *file;
  int y, status = 0;
  glFinish();
  harness_check("glFinish");
  if (harness_first_error != GL_NO_ERROR) {
    fprintf(stderr, "GL error %s (0x%04x) after: %s\n", harness_error_name(harness_first_error),
            (unsigned)harness_first_error, harness_first_error_step);
    status = 1;
  }
  file = fopen(harness_output, "wb");
  if (!file) {
    fprintf(stderr, "cannot open %s for writing\n", harness_output);
    return 2;
  }
  /* The header names the implementation that rendered, so the comparison can check
   * that each side ran the library it was meant to. */
  fprintf(file, "P7\n# vendor: %s\n# renderer: %s\n", harness_string(GL_VENDOR),
          harness_string(GL_RENDERER));
  fprintf(file, "WIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
          HARNESS_WIDTH, HARNESS_HEIGHT);
  for (y = HARNESS_HEIGHT - 1; y >= 0; --y) {
    if (fwrite(harness_pixels + (size_t)y * HARNESS_WIDTH * 4, 4, HARNESS_WIDTH, file) !=
        HARNESS_WIDTH) {
      status = 2;
    }
  }
  if (fclose(file) != 0) status = 2;
  if (status == 2) fprintf(stderr, "cannot write %s\n", harness_output);
  OSMesaDestroyContext(harness_context);
  free(harness_pixels);
  return status;
}

/* Window coordinates one to one: x and y in [0, 256] map to the pixels, z in [-1, 1].
 * Leaves GL_MODELVIEW current, with the identity. */
static inline void harness_pixel_ortho(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, HARNESS_WIDTH, 0.0, HARNESS_HEIGHT, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

/* The perspective camera most programs share: 40 degree vertical field of view,
 * eye on +z looking at the origin. Leaves GL_MODELVIEW current. */
static inline void harness_camera(double eye_distance) {
  glViewport(0, 0, HARNESS_WIDTH, HARNESS_HEIGHT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)HARNESS_WIDTH / HARNESS_HEIGHT, 1.0, 50.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 0.0, eye_distance, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static inline void harness_material(GLenum face, const GLfloat ambient[4],
                                    const GLfloat diffuse[4], const GLfloat specular[4],
                                    GLfloat shininess) {
  glMaterialfv(face, GL_AMBIENT, ambient);
  glMaterialfv(face, GL_DIFFUSE, diffuse);
  glMaterialfv(face, GL_SPECULAR, specular);
  glMaterialf(face, GL_SHININESS, shininess);
}

/* A y = 0 plane from -half to +half in x and z, cells x cells, as one triangle
 * strip per row with +y normals: triangles, so no quad-splitting choice enters
 * the comparison where a program is not about quads. */
static inline void harness_floor(float half, int cells) {
  int i, j;
  float step = 2.0f * half / (float)cells;
  glNormal3f(0.0f, 1.0f, 0.0f);
  for (j = 0; j < cells; ++j) {
    float z0 = -half + step * (float)j, z1 = z0 + step;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= cells; ++i) {
      float x = -half + step * (float)i;
      glVertex3f(x, 0.0f, z1);
      glVertex3f(x, 0.0f, z0);
    }
    glEnd();
  }
}

static inline GLUquadric *harness_quadric(void) {
  GLUquadric *quadric = gluNewQuadric();
  gluQuadricNormals(quadric, GLU_SMOOTH);
  gluQuadricDrawStyle(quadric, GLU_FILL);
  return quadric;
}

#endif
