/* Prints what gluErrorString gives for every GL and GLU error code (and codes
 * around them that name no error), and gluGetString(GLU_VERSION), one per line, so
 * the output of the build against Mesa's libGLU and of the one against softlight can
 * be compared as text. No context is needed. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>

int main(void) {
  static const unsigned ranges[][2] = {
      {0, 1}, {0x0500, 0x0510}, {0x8031, 0x8031}, {100150, 100160}, {100249, 100290}, {100899, 100906}};
  unsigned r, e;
  for (r = 0; r < sizeof ranges / sizeof ranges[0]; ++r) {
    for (e = ranges[r][0]; e <= ranges[r][1]; ++e) {
      const GLubyte *s = gluErrorString((GLenum)e);
      printf("%u %s\n", e, s ? (const char *)s : "(null)");
    }
  }
  printf("GLU_VERSION %s\n", (const char *)gluGetString(GLU_VERSION));
  return 0;
}
