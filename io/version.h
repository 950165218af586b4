/* version.h - the program version: `git describe` of the source tree when it was built
 * (cmake/version.cmake writes epi_version() at every build). */
#ifndef EPI_VERSION_H
#define EPI_VERSION_H

#include <stdio.h>

const char *epi_version(void);

/* "PROGRAM (epi-cil) VERSION" and a newline on f: what every --version prints. */
void epi_version_print(FILE *f, const char *program);

#endif
