/* Run with SOFTLIGHT_ISA naming no instruction set: every context fails, as a program
   expects of a context it cannot have, and softlight-gl says why on standard error.
   Exits 0 when no context was made. */
#include <GL/osmesa.h>
#include <stdio.h>

int main(void) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (c) {
    printf("a context was made although SOFTLIGHT_ISA names no set\n");
    OSMesaDestroyContext(c);
    return 1;
  }
  return 0;
}
