/* nftw (testlib_scratch_done) is an X/Open interface */
#define _XOPEN_SOURCE 700
/* testlib.c - see testlib.h. */
#include "testlib.h"

#include <ftw.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int n_checks, n_failed, summarized, registered;

static const char *prog_name(void)
{
  /* glibc's program_invocation_short_name needs _GNU_SOURCE; /proc/self/cmdline (argv[0],
   * NUL-terminated) is enough here and, unlike /proc/self/comm, not cut at 15 characters. */
  static char name[256];
  if (!name[0]) {
    FILE *f = fopen("/proc/self/cmdline", "r");
    size_t n = f ? fread(name, 1, sizeof name - 1, f) : 0;
    if (f) fclose(f);
    name[n] = 0;
    const char *slash = strrchr(name, '/');
    if (slash) memmove(name, slash + 1, strlen(slash + 1) + 1);
    if (!name[0]) strcpy(name, "test");
  }
  return name;
}

static void at_exit_summary(void)
{
  if (!summarized) {
    int rc = testlib_summary();
    if (rc) _Exit(1); /* make a test that returned 0 despite failures still fail */
  }
}

static void count(int ok)
{
  if (!registered) {
    registered = 1;
    atexit(at_exit_summary);
  }
  n_checks++;
  if (!ok) n_failed++;
}

static void fail_msg(const char *file, int line, const char *fmt, va_list ap)
{
  fprintf(stderr, "%s:%d: FAIL: ", file, line);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
}

int testlib_check(int ok, const char *file, int line, const char *fmt, ...)
{
  count(ok);
  if (!ok) {
    va_list ap;
    va_start(ap, fmt);
    fail_msg(file, line, fmt, ap);
    va_end(ap);
  }
  return ok;
}

int testlib_check_close(double a, double b, double tol, int relative, const char *file,
                        int line, const char *fmt, ...)
{
  double d = fabs(a - b);
  double lim = relative ? tol * fmax(fabs(a), fabs(b)) : tol;
  int ok = d <= lim || (a == b); /* a == b also covers equal infinities */
  count(ok);
  if (!ok) {
    va_list ap;
    va_start(ap, fmt);
    fail_msg(file, line, fmt, ap);
    va_end(ap);
    fprintf(stderr, "    got %.17g, want %.17g, |diff| %.3g > %s tol %.3g\n", a, b, d,
            relative ? "relative" : "absolute", tol);
  }
  return ok;
}

int testlib_check_str(const char *got, const char *want, const char *file, int line,
                      const char *fmt, ...)
{
  int ok = got && want && strstr(got, want) != NULL;
  count(ok);
  if (!ok) {
    va_list ap;
    va_start(ap, fmt);
    fail_msg(file, line, fmt, ap);
    va_end(ap);
    fprintf(stderr, "    got \"%s\"\n    want it to contain \"%s\"\n", got ? got : "(null)",
            want ? want : "(null)");
  }
  return ok;
}

int testlib_check_eq_int(long long a, long long b, const char *file, int line, const char *fmt,
                         ...)
{
  int ok = a == b;
  count(ok);
  if (!ok) {
    va_list ap;
    va_start(ap, fmt);
    fail_msg(file, line, fmt, ap);
    va_end(ap);
    fprintf(stderr, "    got %lld, want %lld\n", a, b);
  }
  return ok;
}

int testlib_failures(void) { return n_failed; }

int testlib_summary(void)
{
  summarized = 1;
  fprintf(stderr, "%s: %d checks, %d failed\n", prog_name(), n_checks, n_failed);
  /* A test that checked nothing proves nothing. */
  if (n_checks == 0) {
    fprintf(stderr, "%s: FAIL: no checks were run\n", prog_name());
    return 1;
  }
  return n_failed ? 1 : 0;
}

void testlib_note(const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "%s: ", prog_name());
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
}

static int remove_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
  (void)sb;
  (void)flag;
  (void)ftw;
  return remove(path);
}

void testlib_scratch_done(const char *dir)
{
  if (testlib_failures()) {
    testlib_note("files kept in %s", dir);
    return;
  }
  if (nftw(dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS) != 0)
    testlib_note("could not remove all of %s", dir);
}
