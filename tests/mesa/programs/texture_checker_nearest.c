/* A checkerboard texture (8x8 squares of 4x4 texels in a 32x32 RGB image,
 * tightly packed with GL_UNPACK_ALIGNMENT 1) on a quad tilted away from the
 * viewer, sampled with GL_NEAREST in both directions and drawn with GL_REPLACE,
 * so the picture is the texels as the perspective-correct coordinates select them.
 * Texture coordinates run to 2 along s, so GL_REPEAT tiles it twice. */
#include "harness.h"

int main(int argc, char **argv) {
  static GLubyte texels[32 * 32 * 3];
  GLuint texture = 0;
  int status = harness_begin(argc, argv), x, y;
  if (status) return status;

  for (y = 0; y < 32; ++y) {
    for (x = 0; x < 32; ++x) {
      GLubyte *p = texels + 3 * (32 * y + x);
      int odd = ((x / 4) + (y / 4)) & 1;
      p[0] = odd ? 230 : 20;
      p[1] = odd ? 200 : 40;
      p[2] = odd ? 60 : 160;
    }
  }
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  harness_camera(6.0);

  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  harness_check("texture");

  glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
  glColor3f(1.0f, 0.0f, 0.0f); /* replaced by the texture */
  glBegin(GL_TRIANGLE_STRIP);
  glTexCoord2f(0.0f, 0.0f);
  glVertex3f(-1.8f, -1.8f, 0.0f);
  glTexCoord2f(2.0f, 0.0f);
  glVertex3f(1.8f, -1.8f, 0.0f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex3f(-1.8f, 1.8f, 0.0f);
  glTexCoord2f(2.0f, 1.0f);
  glVertex3f(1.8f, 1.8f, 0.0f);
  glEnd();
  harness_check("quad");
  glDeleteTextures(1, &texture);
  return harness_end();
}
