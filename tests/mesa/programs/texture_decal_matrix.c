/* GL_DECAL with an RGBA texture: where the texel's alpha is high the texel's
 * colour shows, where it is low the Gouraud colour of the quad shows through. The
 * texture matrix scales the coordinates by 3 along s and 2 along t and offsets
 * them, so the 16x16 texture (a soft round spot, linear filtering, GL_REPEAT)
 * tiles across the quad; a second quad uses GL_CLAMP_TO_EDGE, and the texture
 * stack is pushed and popped around it. */
#include "harness.h"

#define SIDE 16

static void quad(float x0, float y0, float x1, float y1) {
  glBegin(GL_TRIANGLE_STRIP);
  glColor3f(0.9f, 0.1f, 0.1f);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2f(x0, y0);
  glColor3f(0.1f, 0.8f, 0.1f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex2f(x1, y0);
  glColor3f(0.1f, 0.2f, 0.9f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex2f(x0, y1);
  glColor3f(0.9f, 0.9f, 0.2f);
  glTexCoord2f(1.0f, 1.0f);
  glVertex2f(x1, y1);
  glEnd();
}

int main(int argc, char **argv) {
  static GLubyte texels[SIDE * SIDE * 4];
  GLuint texture = 0;
  int status = harness_begin(argc, argv), x, y;
  if (status) return status;

  for (y = 0; y < SIDE; ++y) {
    for (x = 0; x < SIDE; ++x) {
      GLubyte *p = texels + 4 * (SIDE * y + x);
      double dx = (x + 0.5) / SIDE - 0.5, dy = (y + 0.5) / SIDE - 0.5;
      double r = sqrt(dx * dx + dy * dy) / 0.5;
      double a = r < 1.0 ? 1.0 - r * r : 0.0;
      p[0] = (GLubyte)(255.0 * (0.3 + 0.7 * (x + 0.5) / SIDE));
      p[1] = 240;
      p[2] = (GLubyte)(255.0 * (y + 0.5) / SIDE);
      p[3] = (GLubyte)(255.0 * a + 0.5);
    }
  }
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glViewport(0, 0, HARNESS_WIDTH, HARNESS_HEIGHT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIDE, SIDE, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glEnable(GL_TEXTURE_2D);
  harness_check("texture");

  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.25f, 0.0f, 0.0f);
  glScalef(3.0f, 2.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  quad(0.05f, 0.35f, 0.95f, 0.95f);
  harness_check("repeat");

  glMatrixMode(GL_TEXTURE);
  glPushMatrix();
  glLoadIdentity();
  glTranslatef(-0.25f, -0.25f, 0.0f);
  glScalef(1.5f, 1.5f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  quad(0.05f, 0.05f, 0.45f, 0.3f);
  glMatrixMode(GL_TEXTURE);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  quad(0.55f, 0.05f, 0.95f, 0.3f);
  harness_check("clamp and pop");
  glDeleteTextures(1, &texture);
  return harness_end();
}
