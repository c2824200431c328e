/* A lit, textured gluSphere: gluQuadricTexture coordinates, GL_MODULATE with a
 * white diffuse material, GL_LINEAR_MIPMAP_LINEAR over a full mip chain the
 * program builds itself (2x2 box filter, 64x64 down to 1x1) and separate specular
 * colour, so the highlight is added after texturing and stays white. The texture
 * is smooth (bands of slowly varying colour), so levels of detail computed in
 * slightly different ways sample nearly the same colour. */
#include "harness.h"

#define SIDE 64

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {-1.0f, 1.0f, 1.5f, 0.0f};
  static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat ambient[4] = {0.25f, 0.25f, 0.25f, 1.0f};
  static GLubyte levels[2][SIDE * SIDE * 4];
  GLUquadric *quadric;
  GLuint texture = 0;
  int status = harness_begin(argc, argv), x, y, level, side;
  if (status) return status;

  for (y = 0; y < SIDE; ++y) {
    for (x = 0; x < SIDE; ++x) {
      GLubyte *p = levels[0] + 4 * (SIDE * y + x);
      double s = (x + 0.5) / SIDE, t = (y + 0.5) / SIDE;
      p[0] = (GLubyte)(127.5 + 120.0 * sin(2.0 * M_PI * s));
      p[1] = (GLubyte)(127.5 + 120.0 * cos(2.0 * M_PI * 2.0 * t));
      p[2] = (GLubyte)(127.5 + 120.0 * sin(2.0 * M_PI * (s + t)));
      p[3] = 255;
    }
  }
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  harness_camera(7.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  harness_material(GL_FRONT, ambient, white, white, 40.0f);
  harness_check("lights");

  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  /* Level i + 1 is the 2x2 mean of level i, each level written in turn. */
  for (level = 0, side = SIDE; side >= 1; ++level, side /= 2) {
    const GLubyte *src = levels[level & 1];
    GLubyte *dst = levels[(level + 1) & 1];
    int c;
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, side, side, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
    for (y = 0; y < side / 2; ++y)
      for (x = 0; x < side / 2; ++x)
        for (c = 0; c < 4; ++c) {
          int sum = src[4 * (side * 2 * y + 2 * x) + c] + src[4 * (side * 2 * y + 2 * x + 1) + c] +
                    src[4 * (side * (2 * y + 1) + 2 * x) + c] + src[4 * (side * (2 * y + 1) + 2 * x + 1) + c];
          dst[4 * (side / 2 * y + x) + c] = (GLubyte)((sum + 2) / 4);
        }
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  harness_check("texture");

  quadric = harness_quadric();
  gluQuadricTexture(quadric, GL_TRUE);
  /* A large sphere (magnified texture) and a small one (minified: mipmaps). */
  glPushMatrix();
  glTranslatef(-0.6f, 0.3f, 0.0f);
  glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
  gluSphere(quadric, 1.5, 40, 30);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.7f, -1.4f, 0.0f);
  glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
  gluSphere(quadric, 0.45, 24, 18);
  glPopMatrix();
  harness_check("spheres");
  gluDeleteQuadric(quadric);
  return harness_end();
}
