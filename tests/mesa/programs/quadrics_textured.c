/* Every GLU quadric with gluQuadricTexture(GL_TRUE): a sphere, a cylinder, a disk and
 * a partial disk, each under a checkerboard texture (GL_NEAREST, GL_MODULATE with
 * lighting), so the picture shows where each puts s and t. */
#include "harness.h"

int main(int argc, char **argv) {
  static GLubyte texels[16][16][3];
  GLuint texture = 0;
  const GLfloat light_position[4] = {0.5f, 1.0f, 1.0f, 0.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv), x, y;
  if (status) return status;

  for (y = 0; y < 16; ++y) {
    for (x = 0; x < 16; ++x) {
      int odd = ((x / 2) + (y / 2)) & 1;
      /* Quadrants of different hues show the direction of s and t. */
      texels[y][x][0] = (GLubyte)(odd ? 255 : (x < 8 ? 200 : 40));
      texels[y][x][1] = (GLubyte)(odd ? 255 : (y < 8 ? 60 : 180));
      texels[y][x][2] = (GLubyte)(odd ? 255 : 90);
    }
  }
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  harness_camera(8.0);

  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  harness_check("texture");

  quadric = harness_quadric();
  gluQuadricTexture(quadric, GL_TRUE);
  glPushMatrix();
  glTranslatef(-1.3f, 1.2f, 0.0f);
  glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  gluSphere(quadric, 1.0, 24, 12);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.3f, 0.4f, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  gluCylinder(quadric, 0.8, 0.5, 1.6, 24, 3);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-1.3f, -1.4f, 0.0f);
  glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
  gluDisk(quadric, 0.3, 1.0, 24, 3);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.3f, -1.4f, 0.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  gluPartialDisk(quadric, 0.0, 1.0, 20, 2, 30.0, 250.0);
  glPopMatrix();
  gluDeleteQuadric(quadric);
  harness_check("quadrics");
  glDeleteTextures(1, &texture);
  return harness_end();
}
