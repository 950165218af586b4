/* safe_file.c - files written whole or not at all (see safe_file.h). */
#include "safe_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <string.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

int epi_safe_name_check(const char *name, char *err, size_t errlen)
{
  size_t n = strnlen(name, EPI_SAFE_NAME_MAX + 1);
  const char *why = NULL;
  if (n == 0) why = "it is empty";
  else if (n > EPI_SAFE_NAME_MAX) why = "it is longer than 128 bytes";
  else if (name[0] == '.') why = "it starts with '.'";
  for (size_t i = 0; !why && i < n; i++) {
    unsigned char ch = (unsigned char)name[i];
    if (ch == '/') why = "it contains '/' (a path, not a file name)";
    else if (!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
               ch == '.' || ch == '_' || ch == '-' || ch == '+'))
      why = "it contains a character other than letters, digits and . _ - +";
  }
  if (!why) return 0;
  snprintf(err, errlen, "'%.*s%s' is not a file name: %s (allowed: 1 to %d letters, digits "
           "and . _ - +, not starting with '.')", 64, name, n > 64 ? "..." : "", why,
           EPI_SAFE_NAME_MAX);
  return -1;
}

/* 64 unpredictable bits for the temporary name (the clock if getrandom fails). */
static uint64_t random_bits(void)
{
  uint64_t v;
  if (getrandom(&v, sizeof v, GRND_NONBLOCK) == (ssize_t)sizeof v) return v;
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return ((uint64_t)ts.tv_nsec << 20) ^ (uint64_t)ts.tv_sec ^ ((uint64_t)getpid() << 40);
}

int epi_safe_file_open(epi_safe_file *f, int dirfd, const char *dir, const char *name, char *err,
                       size_t errlen)
{
  memset(f, 0, sizeof *f);
  f->dirfd = dirfd;
  snprintf(f->dir, sizeof f->dir, "%s", dir && *dir ? dir : ".");
  if (strlen(name) >= sizeof f->name) {
    snprintf(err, errlen, "%s/%.64s...: file name too long", f->dir, name);
    return -1;
  }
  snprintf(f->name, sizeof f->name, "%s", name);
  int fd = -1;
  /* O_EXCL: a name that exists (also a dangling symlink) is never opened; retry anew */
  for (int attempt = 0; attempt < 16 && fd < 0; attempt++) {
    snprintf(f->tmp, sizeof f->tmp, ".%.200s.%016llx.tmp", name, (unsigned long long)random_bits());
    fd = openat(dirfd, f->tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    snprintf(err, errlen, "%s/%s: cannot create a temporary file: %s", f->dir, name,
             strerror(errno));
    return -1;
  }
  f->fp = fdopen(fd, "wb");
  if (!f->fp) {
    int e = errno;
    close(fd);
    unlinkat(dirfd, f->tmp, 0);
    snprintf(err, errlen, "%s/%s: %s", f->dir, f->tmp, strerror(e));
    return -1;
  }
  return 0;
}

static void release_dir(epi_safe_file *f)
{
  if (f->own_dirfd && f->dirfd >= 0) close(f->dirfd);
  f->own_dirfd = 0;
  f->dirfd = -1;
}

void epi_safe_file_abort(epi_safe_file *f)
{
  if (f->fp) fclose(f->fp);
  f->fp = NULL;
  if (f->tmp[0] && f->dirfd != -1) unlinkat(f->dirfd, f->tmp, 0);
  f->tmp[0] = 0;
  release_dir(f);
}

int epi_safe_file_commit(epi_safe_file *f, int flags, char *err, size_t errlen)
{
  /* fflush, then ferror (a sticky earlier failure), fsync, fclose: each can be the one that
   * reports a full disk */
  int e = 0;
  const char *step = NULL;
  if (fflush(f->fp) != 0) e = errno, step = "write";
  else if (ferror(f->fp)) e = EIO, step = "write";
  else if (fsync(fileno(f->fp)) != 0) e = errno, step = "fsync";
  int close_rc = fclose(f->fp);
  f->fp = NULL;
  if (!step && close_rc != 0) e = errno, step = "close";
  if (step) {
    snprintf(err, errlen, "%s/%s: %s failed: %s (nothing written to %s/%s)", f->dir, f->tmp, step,
             strerror(e), f->dir, f->name);
    epi_safe_file_abort(f);
    return -1;
  }
  int rc;
  if (flags & EPI_SAFE_REPLACE) {
    rc = renameat(f->dirfd, f->tmp, f->dirfd, f->name);
  } else {
    /* link fails with EEXIST when the name is taken (by anything, a symlink included) */
    rc = linkat(f->dirfd, f->tmp, f->dirfd, f->name, 0);
    if (rc == 0) unlinkat(f->dirfd, f->tmp, 0);
  }
  if (rc != 0) {
    e = errno;
    if (e == EEXIST)
      snprintf(err, errlen, "%s/%s exists and is not overwritten", f->dir, f->name);
    else
      snprintf(err, errlen, "%s/%s: cannot give it its name: %s", f->dir, f->name, strerror(e));
    epi_safe_file_abort(f);
    return -1;
  }
  f->tmp[0] = 0;
  release_dir(f);
  return 0;
}

static int write_all(epi_safe_file *f, const void *data, size_t n, int flags, char *err,
                     size_t errlen)
{
  if (n && fwrite(data, 1, n, f->fp) != n) {
    snprintf(err, errlen, "%s/%s: write failed: %s (nothing written to %s/%s)", f->dir, f->tmp,
             strerror(errno), f->dir, f->name);
    epi_safe_file_abort(f);
    return -1;
  }
  return epi_safe_file_commit(f, flags, err, errlen);
}

int epi_safe_file_write_at(int dirfd, const char *dir, const char *name, const void *data,
                           size_t n, int flags, char *err, size_t errlen)
{
  epi_safe_file f;
  if (epi_safe_file_open(&f, dirfd, dir, name, err, errlen)) return -1;
  return write_all(&f, data, n, flags, err, errlen);
}

int epi_safe_file_open_path(epi_safe_file *f, const char *path, char *err, size_t errlen)
{
  const char *slash = strrchr(path, '/');
  char dir[1024];
  if (!slash) snprintf(dir, sizeof dir, ".");
  else if (slash == path) snprintf(dir, sizeof dir, "/");
  else if ((size_t)(slash - path) >= sizeof dir) {
    snprintf(err, errlen, "%.200s...: path too long", path);
    return -1;
  } else
    snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
  const char *name = slash ? slash + 1 : path;
  if (!*name) {
    snprintf(err, errlen, "%s: names a directory, not a file", path);
    return -1;
  }
  int dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) {
    snprintf(err, errlen, "%s: cannot open the directory %s: %s", path, dir, strerror(errno));
    return -1;
  }
  if (epi_safe_file_open(f, dfd, dir, name, err, errlen)) {
    close(dfd);
    return -1;
  }
  f->own_dirfd = 1;
  return 0;
}

int epi_safe_file_write_path(const char *path, const void *data, size_t n, int flags, char *err,
                             size_t errlen)
{
  epi_safe_file f;
  if (epi_safe_file_open_path(&f, path, err, errlen)) return -1;
  return write_all(&f, data, n, flags, err, errlen);
}
