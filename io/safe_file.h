/* safe_file.h - files written whole or not at all, with every write error reported.
 *
 * A result file (checkpoint, profile.csv, summary.yaml, a picture) is written to a fresh
 * temporary file in its directory, created with O_CREAT | O_EXCL | O_NOFOLLOW under an
 * unpredictable name, so that nothing planted there beforehand (a symlink, a file of
 * another user) is followed or truncated.  Once every byte is written, flushed, fsync'ed and
 * the file closed - each step checked, a full disk is an error - the temporary is renamed
 * to its name (EPI_SAFE_REPLACE), or linked there only if the name is free (the default:
 * an existing file is never overwritten), and removed on any failure.  Errors name the
 * file and carry strerror(errno).
 *
 * Names that come from outside (a checkpoint requested over the bus) are checked with
 * epi_safe_name_check first: a file name, never a path.
 *
 *   epi_safe_file f;
 *   if (epi_safe_file_open(&f, dirfd, "DIR", "name", err, len)) ...;
 *   fprintf(f.fp, ...);                        (or fwrite; errors are sticky in f.fp)
 *   if (epi_safe_file_commit(&f, EPI_SAFE_REPLACE, err, len)) ...;  (aborts on failure)
 */
#ifndef EPI_SAFE_FILE_H
#define EPI_SAFE_FILE_H

#include <stddef.h>
#include <stdio.h>

#define EPI_SAFE_NAME_MAX 128 /* bytes of a name accepted by epi_safe_name_check */
#define EPI_SAFE_REPLACE 1    /* commit: an existing file of that name is replaced */
/* Error code of a failed write, next to model/mesh.h's EPI_ENOMEM, EPI_EINVAL, ... */
#define EPI_EIO 16

typedef struct {
  FILE *fp;        /* write here */
  int dirfd;       /* borrowed, or owned (closed by commit/abort) when own_dirfd */
  int own_dirfd;
  char dir[1024];  /* the directory's name, for messages */
  char name[256];  /* final name in dir */
  char tmp[300];   /* temporary name in dir */
} epi_safe_file;

/* 0 when `name` may name a file in a directory: 1 to EPI_SAFE_NAME_MAX bytes of letters,
 * digits and . _ - + , not starting with '.' (so never "." or "..", nor a hidden or
 * temporary file), hence no '/'.  Else -1 with the reason in err. */
int epi_safe_name_check(const char *name, char *err, size_t errlen);

/* Create the temporary file for `name` in the directory open as dirfd (AT_FDCWD: the
 * current one); `dir` is that directory's name for messages.  0, or -1 with a message. */
int epi_safe_file_open(epi_safe_file *f, int dirfd, const char *dir, const char *name, char *err,
                       size_t errlen);

/* The same for a whole path (its directory part, else ".", is opened here and closed by
 * commit/abort): for files the operator named. */
int epi_safe_file_open_path(epi_safe_file *f, const char *path, char *err, size_t errlen);

/* Flush, fsync and close, then give the file its name (flags: EPI_SAFE_REPLACE or 0).
 * 0, or -1 with a message (the temporary is removed, nothing is left under `name`). */
int epi_safe_file_commit(epi_safe_file *f, int flags, char *err, size_t errlen);

/* Close and remove the temporary file (after an error of the caller's). */
void epi_safe_file_abort(epi_safe_file *f);

/* A buffer written whole as path (epi_safe_file_open_path, then commit with flags).
 * 0, or -1 with a message. */
int epi_safe_file_write_path(const char *path, const void *data, size_t n, int flags, char *err,
                             size_t errlen);

/* The same for a buffer into dirfd/name. */
int epi_safe_file_write_at(int dirfd, const char *dir, const char *name, const void *data,
                           size_t n, int flags, char *err, size_t errlen);

#endif
