/* gluBuild2DMipmaps of a 180x90 RGB image (not a power of two: shrunk to 128x64,
 * then halved to 1x1), every level shown as it was built: window-aligned quads of
 * 128x64, 64x32, ... 1x1 pixels under an orthographic projection, so quad k is
 * minified exactly 2^k times, selects level k with GL_NEAREST_MIPMAP_NEAREST, and
 * each pixel centre falls on a texel centre. A magnified copy of the whole image
 * (GL_LINEAR) above them shows level 0 between texels. (Perspective minification is
 * left out: the choice of level per pixel differs between the implementations,
 * docs/gl-support.md, and would hide what this compares; so is an image that
 * gluScaleImage would magnify, where the two filter differently, docs/gl-support.md.) */
#include "harness.h"

int main(int argc, char **argv) {
  static GLubyte image[90][180][3];
  GLuint texture = 0;
  int status = harness_begin(argc, argv), x, y;
  GLint error;
  if (status) return status;

  for (y = 0; y < 90; ++y) {
    for (x = 0; x < 180; ++x) {
      image[y][x][0] = (GLubyte)(128.0 + 100.0 * sin(x * 2.0 * M_PI / 25.0));
      image[y][x][1] = (GLubyte)(128.0 + 100.0 * sin(y * 2.0 * M_PI / 15.0));
      image[y][x][2] = (GLubyte)(128.0 + 60.0 * sin((x + y) * 2.0 * M_PI / 50.0));
    }
  }
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  harness_camera(6.0);

  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  error = gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 180, 90, GL_RGB, GL_UNSIGNED_BYTE, image);
  if (error != 0) {
    fprintf(stderr, "gluBuild2DMipmaps: %s\n", (const char *)gluErrorString((GLenum)error));
    return 1;
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  harness_check("texture");

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, HARNESS_WIDTH, 0.0, HARNESS_HEIGHT, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  {
    int level, x0 = 0;
    for (level = 0; level < 8; ++level) {
      int w = 128 >> level, h = 64 >> level;
      if (h < 1) h = 1;
      glBegin(GL_TRIANGLE_STRIP);
      glTexCoord2f(0.0f, 0.0f);
      glVertex2i(x0, 8);
      glTexCoord2f(1.0f, 0.0f);
      glVertex2i(x0 + w, 8);
      glTexCoord2f(0.0f, 1.0f);
      glVertex2i(x0, 8 + h);
      glTexCoord2f(1.0f, 1.0f);
      glVertex2i(x0 + w, 8 + h);
      glEnd();
      x0 += w + 1;
    }
  }
  /* Level 0 magnified 1.5 times, filtered linearly. */
  glBegin(GL_TRIANGLE_STRIP);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2i(32, 96);
  glTexCoord2f(1.0f, 0.0f);
  glVertex2i(224, 96);
  glTexCoord2f(0.0f, 1.0f);
  glVertex2i(32, 192);
  glTexCoord2f(1.0f, 1.0f);
  glVertex2i(224, 192);
  glEnd();
  harness_check("levels");
  glDeleteTextures(1, &texture);
  return harness_end();
}
