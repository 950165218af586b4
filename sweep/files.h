/* files.h - small file helpers of the sweep tool. */
#ifndef EPI_SWEEP_FILES_H
#define EPI_SWEEP_FILES_H

#include <stddef.h>

/* The whole file as a NUL-terminated malloc'ed string, or NULL (errno set). */
char *epi_sweep_read_file(const char *path, size_t *len);
/* Write text to path through path.tmp and a rename, so that readers (and a marker test)
 * never see half a file.  0, or -1 with a message (err may be NULL). */
int epi_sweep_write_file(const char *path, const char *text, char *err, size_t errlen);
/* mkdir -p. */
int epi_sweep_mkdirs(const char *dir, char *err, size_t errlen);

#endif
