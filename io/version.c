/* version.c - see version.h (epi_version() itself is generated into the build tree). */
#include "version.h"

void epi_version_print(FILE *f, const char *program)
{
  fprintf(f, "%s (epi-cil) %s\n", program, epi_version());
}
