/* Vertex arrays: an interleaved struct array (float positions and normals,
 * unsigned byte colours, with padding, so every pointer has a stride), drawn
 * with glDrawArrays from a nonzero first vertex and with glDrawElements for
 * each index type; glArrayElement inside glBegin/glEnd; and a tightly packed
 * double-precision array with stride 0. Colours feed GL_COLOR_MATERIAL. */
#include "harness.h"

typedef struct {
  GLfloat position[3];
  GLubyte colour[4];
  GLfloat normal[3];
  GLfloat unused;
} Vertex;

#define COLUMNS 17
#define ROWS 9

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {0.5f, 1.0f, 1.5f, 0.0f};
  static const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  static Vertex grid[ROWS * COLUMNS];
  static GLushort strip_indices[2 * COLUMNS];
  static GLuint triangle_indices[6 * (COLUMNS - 1)];
  static const GLubyte fan_indices[6] = {0, 1, 2, 3, 4, 1};
  static const GLdouble fan[5 * 3] = {0.0,  0.0, 0.3, 0.5, -0.4, 0.0, 0.6, 0.4, 0.0,
                                      -0.4, 0.6, 0.0, -0.6, -0.4, 0.0};
  int status = harness_begin(argc, argv), i, j;
  if (status) return status;

  /* A wavy sheet: height sin(x) cos(z), normal from its gradient. */
  for (j = 0; j < ROWS; ++j) {
    for (i = 0; i < COLUMNS; ++i) {
      Vertex *v = &grid[j * COLUMNS + i];
      float x = -2.0f + 4.0f * (float)i / (COLUMNS - 1);
      float z = -1.0f + 2.0f * (float)j / (ROWS - 1);
      float h = 0.3f * sinf(2.0f * x) * cosf(2.0f * z);
      float dx = 0.6f * cosf(2.0f * x) * cosf(2.0f * z), dz = -0.6f * sinf(2.0f * x) * sinf(2.0f * z);
      float length = sqrtf(dx * dx + 1.0f + dz * dz);
      v->position[0] = x, v->position[1] = h, v->position[2] = z;
      v->normal[0] = -dx / length, v->normal[1] = 1.0f / length, v->normal[2] = -dz / length;
      v->colour[0] = (GLubyte)(40 + 200 * i / (COLUMNS - 1));
      v->colour[1] = (GLubyte)(60 + 20 * j);
      v->colour[2] = (GLubyte)(230 - 180 * i / (COLUMNS - 1));
      v->colour[3] = 255;
      v->unused = 0.0f;
    }
  }

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  harness_camera(7.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glTranslatef(0.0f, 0.7f, 0.0f);
  glRotatef(50.0f, 1.0f, 0.0f, 0.0f);

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(Vertex), grid[0].position);
  glNormalPointer(GL_FLOAT, sizeof(Vertex), grid[0].normal);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), grid[0].colour);
  harness_check("array pointers");

  /* Rows 0-1 and 1-2: unsigned short strips. */
  for (j = 0; j < 2; ++j) {
    for (i = 0; i < COLUMNS; ++i) {
      strip_indices[2 * i] = (GLushort)((j + 1) * COLUMNS + i);
      strip_indices[2 * i + 1] = (GLushort)(j * COLUMNS + i);
    }
    glDrawElements(GL_TRIANGLE_STRIP, 2 * COLUMNS, GL_UNSIGNED_SHORT, strip_indices);
  }
  /* Rows 2-3 and 3-4: unsigned int separate triangles. */
  for (j = 2; j < 4; ++j) {
    for (i = 0; i < COLUMNS - 1; ++i) {
      GLuint a = (GLuint)(j * COLUMNS + i), b = a + 1, c = a + COLUMNS, d = c + 1;
      GLuint *t = &triangle_indices[6 * i];
      t[0] = a, t[1] = c, t[2] = b, t[3] = b, t[4] = c, t[5] = d;
    }
    glDrawElements(GL_TRIANGLES, 6 * (COLUMNS - 1), GL_UNSIGNED_INT, triangle_indices);
  }
  harness_check("glDrawElements");

  /* Rows 4-8: strips whose vertices come from the arrays through glArrayElement
   * between glBegin and glEnd. */
  for (j = 4; j < ROWS - 1; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < COLUMNS; ++i) {
      glArrayElement((j + 1) * COLUMNS + i);
      glArrayElement(j * COLUMNS + i);
    }
    glEnd();
  }
  harness_check("glArrayElement");
  {
    /* glDrawArrays from the second element of pointers whose stride skips every
     * other vertex of row 7: unlit points just above the sheet. */
    glDisable(GL_LIGHTING);
    glPointSize(3.0f);
    glVertexPointer(3, GL_FLOAT, 2 * sizeof(Vertex), grid[7 * COLUMNS].position);
    glColorPointer(4, GL_UNSIGNED_BYTE, 2 * sizeof(Vertex), grid[7 * COLUMNS].colour);
    glNormalPointer(GL_FLOAT, 2 * sizeof(Vertex), grid[7 * COLUMNS].normal);
    glPushMatrix();
    glTranslatef(0.0f, 0.25f, 0.0f);
    glDrawArrays(GL_POINTS, 1, (COLUMNS - 1) / 2);
    glPopMatrix();
    glEnable(GL_LIGHTING);
  }
  harness_check("glDrawArrays");

  /* A double-precision fan, tightly packed, indexed by unsigned bytes; no
   * normal or colour arrays, so the current normal and colour apply. */
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_DOUBLE, 0, fan);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glColor3f(0.9f, 0.5f, 0.1f);
  glPushMatrix();
  glTranslatef(-0.8f, -0.5f, 2.4f);
  glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
  glDrawElements(GL_TRIANGLE_FAN, 6, GL_UNSIGNED_BYTE, fan_indices);
  glTranslatef(1.5f, 0.0f, 0.0f);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 5);
  glPopMatrix();
  glDisableClientState(GL_VERTEX_ARRAY);
  harness_check("double array");
  return harness_end();
}
