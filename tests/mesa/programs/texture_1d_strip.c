/* A 1D texture (a 16-texel rainbow, GL_LINEAR, GL_REPEAT) on a triangle strip that
 * bends away from the viewer, with s running twice along it and t set to values that
 * a 1D texture ignores; lit with GL_MODULATE so lighting and texturing combine. A
 * second, unlit strip samples the same texture through a texture matrix scaling s. */
#include "harness.h"

int main(int argc, char **argv) {
  static GLubyte texels[16 * 3];
  GLuint texture = 0;
  const GLfloat light_position[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  int status = harness_begin(argc, argv), i;
  if (status) return status;

  for (i = 0; i < 16; ++i) {
    double a = 2.0 * M_PI * i / 16.0;
    texels[3 * i + 0] = (GLubyte)(127.5 + 127.5 * cos(a));
    texels[3 * i + 1] = (GLubyte)(127.5 + 127.5 * cos(a - 2.0944));
    texels[3 * i + 2] = (GLubyte)(127.5 + 127.5 * cos(a + 2.0944));
  }
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  harness_camera(6.0);

  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_1D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_1D);
  harness_check("texture");

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glPushMatrix();
  glTranslatef(0.0f, 0.6f, 0.0f);
  glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i <= 24; ++i) {
    float u = (float)i / 24.0f, x = -2.0f + 4.0f * u, z = -1.2f * u * u;
    glNormal3f(2.4f * u * 0.5f, 0.0f, 1.0f);
    glTexCoord2f(2.0f * u, 5.0f);
    glVertex3f(x, -0.5f, z);
    glTexCoord2f(2.0f * u, -3.0f);
    glVertex3f(x, 0.5f, z);
  }
  glEnd();
  glPopMatrix();
  harness_check("lit strip");

  glDisable(GL_LIGHTING);
  glMatrixMode(GL_TEXTURE);
  glScalef(0.5f, 1.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_TRIANGLE_STRIP);
  glTexCoord1f(0.0f);
  glVertex3f(-2.0f, -1.6f, 0.0f);
  glTexCoord1f(0.0f);
  glVertex3f(-2.0f, -0.9f, 0.0f);
  glTexCoord1f(3.0f);
  glVertex3f(2.0f, -1.6f, 0.0f);
  glTexCoord1f(3.0f);
  glVertex3f(2.0f, -0.9f, 0.0f);
  glEnd();
  harness_check("unlit strip");
  glDeleteTextures(1, &texture);
  return harness_end();
}
