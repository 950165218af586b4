/* testlib.h - a tiny assertion helper for the C tests.
 *
 * Checks do not abort: each failure prints "FILE:LINE: FAIL: message" and is counted, so one
 * run shows every broken check.  testlib_summary() (registered with atexit on the first
 * check, also callable directly as the return value of main) prints
 * "<program>: N checks, F failed" and makes the process exit nonzero if anything failed.
 *
 *   CHECK(cond, fmt, ...)            cond must hold
 *   CHECK_CLOSE(a, b, tol, fmt, ...) |a - b| <= tol (absolute)
 *   CHECK_REL(a, b, rtol, fmt, ...)  |a - b| <= rtol * max(|a|, |b|) (relative; 0 == 0 passes)
 *   CHECK_STR(got, want_substr, fmt, ...)  got contains want_substr
 *   CHECK_EQ_INT(a, b, fmt, ...)     integers equal (prints both)
 * Each returns 1 when the check passed, 0 otherwise, so callers can skip dependent checks.
 * The message arguments are printf-style and optional after the format string.
 */
#ifndef EPI_TESTLIB_H
#define EPI_TESTLIB_H

#include <stddef.h>

int testlib_check(int ok, const char *file, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
int testlib_check_close(double a, double b, double tol, int relative, const char *file,
                        int line, const char *fmt, ...) __attribute__((format(printf, 7, 8)));
int testlib_check_str(const char *got, const char *want, const char *file, int line,
                      const char *fmt, ...) __attribute__((format(printf, 5, 6)));
int testlib_check_eq_int(long long a, long long b, const char *file, int line,
                         const char *fmt, ...) __attribute__((format(printf, 5, 6)));

/* Print the summary line; returns 0 if all checks passed, else 1 (use as `return
 * testlib_summary();` at the end of main).  Also runs at exit, only once. */
int testlib_summary(void);
/* Number of failed checks so far. */
int testlib_failures(void);
/* Print a note (not a check), prefixed with the program name. */
void testlib_note(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* At the end of a test: remove the scratch directory dir (and what is in it) if no check
 * failed so far, else keep it and note where it is. */
void testlib_scratch_done(const char *dir);

/* The sim_node (in $EPI_BUILD_DIR) that the tests which run one start: a test built again
 * against a worked example's model runs that build's (CMakeLists.txt, "worked examples"). */
#ifndef TESTLIB_SIM_NODE
#define TESTLIB_SIM_NODE "sim_node"
#endif

#define CHECK(cond, ...) testlib_check(!!(cond), __FILE__, __LINE__, __VA_ARGS__)
#define CHECK_CLOSE(a, b, tol, ...) \
  testlib_check_close((a), (b), (tol), 0, __FILE__, __LINE__, __VA_ARGS__)
#define CHECK_REL(a, b, rtol, ...) \
  testlib_check_close((a), (b), (rtol), 1, __FILE__, __LINE__, __VA_ARGS__)
#define CHECK_STR(got, want, ...) testlib_check_str((got), (want), __FILE__, __LINE__, __VA_ARGS__)
#define CHECK_EQ_INT(a, b, ...) \
  testlib_check_eq_int((long long)(a), (long long)(b), __FILE__, __LINE__, __VA_ARGS__)

#endif
