/* cli.c - see cli.h. */
#include "cli.h"

#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *epi_cli_lcm_url(const char *flag)
{
  if (flag && *flag) return flag;
  const char *env = getenv("LCM_DEFAULT_URL");
  if (env && *env) return env;
  return NULL;
}

int epi_cli_option(int argc, char **argv, int *i, const char *name, const char **value,
                   char *err, size_t errlen)
{
  const char *a = argv[*i];
  size_t n = strlen(name);
  if (strncmp(a, name, n) != 0) return 0;
  if (a[n] == '=') {
    *value = a + n + 1;
    return 1;
  }
  if (a[n] != 0) return 0;
  if (*i + 1 >= argc) {
    snprintf(err, errlen, "%s: missing value", name);
    return -1;
  }
  *value = argv[++*i];
  return 1;
}

void epi_cli_getopt_error(int c, const struct option *opts, char **argv, char *err,
                          size_t errlen)
{
  if (c == ':') {
    for (const struct option *o = opts; o->name; o++)
      if (o->val == optopt && o->has_arg != no_argument) {
        snprintf(err, errlen, "--%s: missing value", o->name);
        return;
      }
    snprintf(err, errlen, "-%c: missing value", optopt);
    return;
  }
  /* a long option leaves itself at argv[optind - 1]; a short one is optopt */
  const char *a = argv[optind - 1];
  if (optopt && !(a[0] == '-' && a[1] == '-'))
    snprintf(err, errlen, "unknown option '-%c'", optopt);
  else
    snprintf(err, errlen, "unknown option '%s'", a);
}

void epi_cli_getopt_report(const char *program, int c, const struct option *opts, char **argv)
{
  char e[300];
  epi_cli_getopt_error(c, opts, argv, e, sizeof e);
  fprintf(stderr, "%s: %s\n", program, e);
}

int epi_cli_parse_long(const char *opt, const char *text, long lo, long hi, long *v, char *err,
                       size_t errlen)
{
  char *end;
  errno = 0;
  long x = strtol(text, &end, 10);
  if (end == text || *end || errno == ERANGE) {
    snprintf(err, errlen, "%s %s: not an integer", opt, text);
    return -1;
  }
  if (x < lo || x > hi) {
    snprintf(err, errlen, "%s %s: out of range, allowed [%ld, %ld]", opt, text, lo, hi);
    return -1;
  }
  *v = x;
  return 0;
}

void epi_cli_sets_init(epi_cli_sets *s) { memset(s, 0, sizeof *s); }

int epi_cli_sets_add(epi_cli_sets *s, const char *arg)
{
  if (s->n == s->cap) {
    int cap = s->cap ? 2 * s->cap : 8;
    const char **na = realloc(s->arg, (size_t)cap * sizeof *na);
    if (!na) return EPI_ENOMEM;
    s->arg = na;
    s->cap = cap;
  }
  s->arg[s->n++] = arg;
  return EPI_OK;
}

void epi_cli_sets_free(epi_cli_sets *s)
{
  free(s->arg);
  memset(s, 0, sizeof *s);
}

int epi_cli_sets_apply(const epi_cli_sets *s, epi_config *cfg, char *err, size_t errlen)
{
  for (int i = 0; i < s->n; i++) {
    int rc = epi_config_set_arg(cfg, s->arg[i], err, errlen);
    if (rc) return rc;
  }
  return EPI_OK;
}
