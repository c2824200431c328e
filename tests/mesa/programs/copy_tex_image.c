/* glCopyTexImage2D of a rendered image: a lit sphere on a coloured background is
 * drawn, copied (without a glFinish first) into a 128x128 texture, the buffer
 * cleared, and the texture drawn onto a tilted quad, GL_NEAREST so the texels show as
 * they were copied; glCopyTexSubImage2D then replaces a corner of it with a patch of
 * the new frame before a second, smaller quad shows it. */
#include "harness.h"

static void textured_quad(float size, float angle) {
  glPushMatrix();
  glRotatef(angle, 0.0f, 1.0f, 0.0f);
  glBegin(GL_TRIANGLE_STRIP);
  glTexCoord2f(0.0f, 0.0f);
  glVertex3f(-size, -size, 0.0f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex3f(size, -size, 0.0f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex3f(-size, size, 0.0f);
  glTexCoord2f(1.0f, 1.0f);
  glVertex3f(size, size, 0.0f);
  glEnd();
  glPopMatrix();
}

int main(int argc, char **argv) {
  GLuint texture = 0;
  const GLfloat light_position[4] = {1.0f, 1.0f, 1.0f, 0.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  harness_camera(6.0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(0.9f, 0.6f, 0.2f);
  quadric = harness_quadric();
  gluSphere(quadric, 1.2, 32, 16);
  gluDeleteQuadric(quadric);
  glDisable(GL_LIGHTING);
  harness_check("scene");

  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 128, 128, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  harness_check("copy");

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  textured_quad(1.6f, 25.0f);
  harness_check("first quad");

  /* The bottom left 32x32 of the new frame (black background, the quad's corner)
   * into the texture's top right corner. */
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 96, 96, 40, 40, 32, 32);
  harness_check("copy sub image");
  glPushMatrix();
  glTranslatef(1.4f, 1.1f, 0.5f);
  textured_quad(0.5f, -20.0f);
  glPopMatrix();
  harness_check("second quad");
  glDeleteTextures(1, &texture);
  return harness_end();
}
