/* config.c - defaults, setting keys from text, cross-key checks (see config.h). */
#include "config.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config_internal.h"

/* ---- access to a key's storage ----------------------------------------------------------- */

static void *slot(epi_config *cfg, const epi_config_key *k) { return (char *)cfg + k->offset; }
static const void *cslot(const epi_config *cfg, const epi_config_key *k)
{
  return (const char *)cfg + k->offset;
}

double epi_config_key_number(const epi_config *cfg, const epi_config_key *k)
{
  const void *p = cslot(cfg, k);
  switch (k->type) {
  case EPI_CFG_DOUBLE: return *(const double *)p;
  case EPI_CFG_LONG: return (double)*(const long *)p;
  case EPI_CFG_INT:
  case EPI_CFG_BOOL:
  case EPI_CFG_TRIBOOL:
  case EPI_CFG_ENUM: return (double)*(const int *)p;
  case EPI_CFG_STRING: break;
  }
  return NAN;
}

int epi_config_get_number(const epi_config *cfg, const char *key, double *v)
{
  const epi_config_key *k = epi_config_key_find(key);
  if (!k || !epi_config_key_is_numeric(k)) return EPI_EINVAL;
  *v = epi_config_key_number(cfg, k);
  return EPI_OK;
}

/* Shortest "%.*g" that reads back to the same double, so that YAML output round-trips. */
void epi_config_format_double(double v, char *buf, size_t len)
{
  for (int prec = 6; prec <= 17; prec++) {
    snprintf(buf, len, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) break;
  }
  /* "1" stays "1": keys are parsed by their schema type, not by YAML's guess. */
}

void epi_config_key_text(const epi_config *cfg, const epi_config_key *k, char *buf, size_t len)
{
  const void *p = cslot(cfg, k);
  switch (k->type) {
  case EPI_CFG_DOUBLE: epi_config_format_double(*(const double *)p, buf, len); break;
  case EPI_CFG_LONG: snprintf(buf, len, "%ld", *(const long *)p); break;
  case EPI_CFG_INT: snprintf(buf, len, "%d", *(const int *)p); break;
  case EPI_CFG_BOOL: snprintf(buf, len, "%s", *(const int *)p ? "true" : "false"); break;
  case EPI_CFG_TRIBOOL: {
    int b = *(const int *)p;
    snprintf(buf, len, "%s", b < 0 ? "auto" : b ? "true" : "false");
    break;
  }
  case EPI_CFG_ENUM: {
    int e = *(const int *)p;
    snprintf(buf, len, "%s", e >= 0 && e < k->nchoices ? k->choice_name(e) : "?");
    break;
  }
  case EPI_CFG_STRING: snprintf(buf, len, "%s", (const char *)p); break;
  }
}

int epi_config_get_text(const epi_config *cfg, const char *key, char *buf, size_t len)
{
  const epi_config_key *k = epi_config_key_find(key);
  if (!k) return EPI_EINVAL;
  epi_config_key_text(cfg, k, buf, len);
  return EPI_OK;
}

/* ---- defaults ------------------------------------------------------------------------- */

void epi_config_init(epi_config *cfg)
{
  memset(cfg, 0, sizeof *cfg);
  epi_scene_set_defaults(&cfg->scene);
  epi_params_set_defaults(&cfg->params);
  /* The rest from the table's default texts; they are valid by construction (tested). */
  for (size_t i = 0; i < epi_config_nkeys(); i++) {
    const epi_config_key *k = epi_config_key_at(i);
    char err[256];
    if (k->def && epi_config_set_scalar(cfg, k, k->def, err, sizeof err) != EPI_OK) {
      fprintf(stderr, "epi_config_init: bad default in the schema: %s\n", err);
      abort();
    }
  }
  memset(cfg->src, 0, sizeof cfg->src);
  memset(cfg->order, 0, sizeof cfg->order);
  cfg->nset = 0;
}

/* ---- parsing scalars ------------------------------------------------------------------ */

void epi_config_errf(char *err, size_t errlen, const char *fmt, ...)
{
  if (!err || !errlen) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err, errlen, fmt, ap);
  va_end(ap);
}

/* A finite number, the whole text (surrounding blanks allowed): 0; -1 not a number; -2 a
 * number too large (overflow) or too small (underflow) for a double. */
static int parse_double(const char *text, double *v)
{
  char *end;
  while (isspace((unsigned char)*text)) text++;
  if (!*text) return -1;
  /* strtod accepts "nan", "inf" and hex floats; none of them is a sensible setting. */
  if (strpbrk(text, "nNiIxX")) return -1;
  errno = 0;
  *v = strtod(text, &end);
  if (end == text) return -1;
  int range = errno == ERANGE;
  while (isspace((unsigned char)*end)) end++;
  if (*end) return -1;
  if (range || !isfinite(*v)) return -2;
  return 0;
}

int epi_config_parse_bool(const char *t, int *b)
{
  static const char *yes[] = {"true", "yes", "on", "1", "True", "TRUE", "Yes", "On"};
  static const char *no[] = {"false", "no", "off", "0", "False", "FALSE", "No", "Off"};
  for (size_t i = 0; i < sizeof yes / sizeof *yes; i++) {
    if (!strcmp(t, yes[i])) return *b = 1, 0;
    if (!strcmp(t, no[i])) return *b = 0, 0;
  }
  return -1;
}

static int out_of_range(const epi_config_key *k, double v)
{
  if (k->min_open ? !(v > k->min) : !(v >= k->min)) return 1;
  if (k->max_open ? !(v < k->max) : !(v <= k->max)) return 1;
  return 0;
}

int epi_config_check_number(const char *path, const epi_config_key *range, const char *text,
                            int integer, double *v, char *err, size_t errlen)
{
  char allowed[128];
  epi_config_key_allowed(range, allowed, sizeof allowed);
  int prc = parse_double(text, v);
  if (prc == -2) {
    epi_config_errf(err, errlen, "key '%s': value '%s' %s, allowed %s", path, text,
                    fabs(*v) > 1.0 ? "overflows a double (larger than 1.8e308)"
                                   : "underflows a double (smaller in magnitude than 2.2e-308; "
                                     "write 0 for zero)",
                    allowed);
    return EPI_EINVAL;
  }
  if (prc != 0) {
    epi_config_errf(err, errlen, "key '%s': value '%s' is not a number, allowed %s", path, text,
                    allowed);
    return EPI_EINVAL;
  }
  if (integer && *v != floor(*v)) {
    epi_config_errf(err, errlen, "key '%s': value '%s' is not an integer, allowed %s", path,
                    text, allowed);
    return EPI_EINVAL;
  }
  if (out_of_range(range, *v)) {
    epi_config_errf(err, errlen, "key '%s': value '%s' out of range, allowed %s", path, text,
                    allowed);
    return EPI_EINVAL;
  }
  return EPI_OK;
}

int epi_config_set_scalar(epi_config *cfg, const epi_config_key *k, const char *text, char *err,
                          size_t errlen)
{
  void *p = slot(cfg, k);
  char allowed[160];
  double v;
  int b;
  switch (k->type) {
  case EPI_CFG_DOUBLE:
  case EPI_CFG_INT:
  case EPI_CFG_LONG:
    if (epi_config_check_number(k->path, k, text, k->type != EPI_CFG_DOUBLE, &v, err, errlen))
      return EPI_EINVAL;
    if (k->type == EPI_CFG_DOUBLE) *(double *)p = v;
    else if (k->type == EPI_CFG_INT) *(int *)p = (int)v;
    else *(long *)p = (long)v;
    return EPI_OK;
  case EPI_CFG_BOOL:
  case EPI_CFG_TRIBOOL:
    if (epi_config_parse_bool(text, &b) == 0) {
      *(int *)p = b;
      return EPI_OK;
    }
    if (k->type == EPI_CFG_TRIBOOL && !strcmp(text, "auto")) {
      *(int *)p = -1;
      return EPI_OK;
    }
    epi_config_key_allowed(k, allowed, sizeof allowed);
    epi_config_errf(err, errlen, "key '%s': value '%s' is not a boolean, allowed %s", k->path,
                    text, allowed);
    return EPI_EINVAL;
  case EPI_CFG_ENUM:
    for (int c = 0; c < k->nchoices; c++)
      if (!strcmp(text, k->choice_name(c))) {
        *(int *)p = c;
        return EPI_OK;
      }
    epi_config_key_allowed(k, allowed, sizeof allowed);
    epi_config_errf(err, errlen, "key '%s': value '%s' is not one of %s", k->path, text,
                    allowed);
    return EPI_EINVAL;
  case EPI_CFG_STRING: {
    size_t n = strlen(text);
    if (n >= k->size) {
      epi_config_errf(err, errlen, "key '%s': value '%.40s...' too long (%zu characters), "
                      "allowed at most %zu", k->path, text, n, k->size - 1);
      return EPI_EINVAL;
    }
    for (size_t i = 0; i < n; i++) {
      unsigned char ch = (unsigned char)text[i];
      if (k->chars ? !strchr(k->chars, ch) : (ch < 0x20 || ch == 0x7f)) {
        epi_config_errf(err, errlen, "key '%s': value '%s' has the character '%c' at %zu; "
                        "allowed %s", k->path, text, isprint(ch) ? ch : '?', i + 1,
                        k->chars ? "letters, digits and" : "printable characters");
        if (k->chars) {
          size_t l = strlen(err);
          /* list the punctuation that is allowed, after the letters and digits */
          for (const char *c = k->chars; *c && l + 3 < errlen; c++)
            if (!isalnum((unsigned char)*c)) err[l++] = ' ', err[l++] = *c;
          err[l] = 0;
        }
        return EPI_EINVAL;
      }
    }
    memcpy(p, text, n + 1);
    return EPI_OK;
  }
  }
  return EPI_EINVAL;
}

/* ---- unknown keys ------------------------------------------------------------------- */

static const char *const sections[EPI_CONFIG_NSECTIONS] = {"scene", "params", "substrate", "run",
                                                           "lcm"};

int epi_config_section_index(const char *name)
{
  for (int i = 0; i < EPI_CONFIG_NSECTIONS; i++)
    if (!strcmp(name, sections[i])) return i;
  return -1;
}

void epi_config_section_list(char *buf, size_t len)
{
  size_t l = 0;
  if (len) buf[0] = 0;
  for (int i = 0; i < EPI_CONFIG_NSECTIONS && l < len; i++)
    l += (size_t)snprintf(buf + l, len - l, "%s%s", i ? ", " : "", sections[i]);
}

void epi_config_unknown_key(const char *path, char *err, size_t errlen)
{
  const char *dot = strchr(path, '.');
  size_t slen = dot ? (size_t)(dot - path) : strlen(path);
  char sec[64];
  snprintf(sec, sizeof sec, "%.*s", (int)(slen < sizeof sec ? slen : sizeof sec - 1), path);
  size_t l;
  if (epi_config_section_index(sec) < 0) {
    char list[128];
    epi_config_section_list(list, sizeof list);
    epi_config_errf(err, errlen, "unknown %s '%s', known sections: %s", dot ? "key" : "section",
                    path, list);
    return;
  }
  epi_config_errf(err, errlen, "unknown key '%s', known in %s:", path, sec);
  l = strlen(err);
  int first = 1;
  for (size_t i = 0; i < epi_config_nkeys() && l < errlen; i++) {
    const char *p = epi_config_key_at(i)->path;
    if (!strncmp(p, sec, slen) && p[slen] == '.') {
      l += (size_t)snprintf(err + l, errlen - l, "%s %s", first ? "" : ",", p + slen + 1);
      first = 0;
    }
  }
  if (!strcmp(sec, "scene") && l < errlen) snprintf(err + l, errlen - l, ", overrides");
}

/* ---- setting keys ------------------------------------------------------------------- */

void epi_config_note_src(epi_config *cfg, const epi_config_key *k, const char *src)
{
  size_t i = epi_config_key_index(k);
  snprintf(cfg->src[i], sizeof cfg->src[i], "%s", src ? src : "");
  cfg->order[i] = ++cfg->nset;
}

int epi_config_set_text(epi_config *cfg, const char *key, const char *value, int live_only,
                        const char *src, char *err, size_t errlen)
{
  if (!strncmp(key, "scene.overrides", 15) && (key[15] == 0 || key[15] == '.')) {
    if (live_only) {
      epi_config_errf(err, errlen, "key '%s' cannot be changed while the simulation runs "
                      "(set cells.ID.J / cells.ID.K instead)", key);
      return EPI_EINVAL;
    }
    return epi_config_set_override_path(cfg, key, value, src, err, errlen);
  }
  const epi_config_key *k = epi_config_key_find(key);
  if (!k) {
    epi_config_unknown_key(key, err, errlen);
    return EPI_EINVAL;
  }
  if (live_only && !k->live) {
    epi_config_errf(err, errlen, "key '%s' cannot be changed while the simulation runs "
                    "(read-only: it fixes the scene, the allocation or the run's identity)", key);
    return EPI_EINVAL;
  }
  int rc = epi_config_set_scalar(cfg, k, value, err, errlen);
  if (rc == EPI_OK) epi_config_note_src(cfg, k, src);
  return rc;
}

int epi_config_set_arg(epi_config *cfg, const char *arg, char *err, size_t errlen)
{
  char src[EPI_CONFIG_SRC_LEN], key[128], msg[768];
  snprintf(src, sizeof src, "--set %s", arg);
  const char *eq = strchr(arg, '=');
  if (!eq || eq == arg) {
    epi_config_errf(err, errlen, "--set %s: expected section.key=value (e.g. params.K=0.3)",
                    arg);
    return EPI_EINVAL;
  }
  size_t kl = (size_t)(eq - arg);
  if (kl >= sizeof key) {
    epi_config_errf(err, errlen, "--set %s: key too long", arg);
    return EPI_EINVAL;
  }
  memcpy(key, arg, kl);
  key[kl] = 0;
  int rc = epi_config_set_text(cfg, key, eq + 1, 0, src, msg, sizeof msg);
  if (rc) epi_config_errf(err, errlen, "--set %s: %s", arg, msg);
  return rc;
}

/* ---- cross-key checks --------------------------------------------------------------- */

/* "src: " of the key among paths[] that was set last, or "" if all are defaults. */
static const char *latest_src(const epi_config *cfg, const char *const *paths, int n,
                              const char **which)
{
  unsigned best = 0;
  const char *s = "";
  *which = paths[0];
  for (int i = 0; i < n; i++) {
    size_t ix = epi_config_key_index(epi_config_key_find(paths[i]));
    if (cfg->order[ix] > best) {
      best = cfg->order[ix];
      s = cfg->src[ix];
      *which = paths[i];
    }
  }
  return s;
}

static int euler_check(const epi_config *cfg, const char *rate_key, double rate, char *err,
                       size_t errlen)
{
  const char *paths[] = {"substrate.integrator", "params.dt", rate_key};
  double prod = rate * cfg->params.dt;
  if (prod < 2) return EPI_OK;
  const char *which, *src = latest_src(cfg, paths, 3, &which);
  char val[64];
  epi_config_get_text(cfg, which, val, sizeof val);
  epi_config_errf(err, errlen,
                  "%s%skey '%s': value '%s' makes the euler substrate update unstable: "
                  "%s * params.dt = %g * %g = %g, allowed < 2 (lower them or use "
                  "substrate.integrator: exact)",
                  src, *src ? ": " : "", which, val, rate_key, rate, cfg->params.dt, prod);
  return EPI_EINVAL;
}

int epi_config_finalize(epi_config *cfg, char *err, size_t errlen)
{
  if (cfg->substrate.enabled < 0) cfg->substrate.enabled = cfg->scene.kind != EPI_SCENE_CONFLUENT;

  for (int i = 0; i < cfg->scene.n_overrides; i++)
    if (epi_config_check_override(&cfg->scene.overrides[i], i, cfg->override_src[i], err,
                                  errlen))
      return EPI_EINVAL;

  if (cfg->substrate.enabled && cfg->substrate.integrator == EPI_INTEGRATOR_EULER) {
    if (euler_check(cfg, "params.gamma", cfg->params.gamma, err, errlen)) return EPI_EINVAL;
    if (euler_check(cfg, "params.s", cfg->params.s, err, errlen)) return EPI_EINVAL;
  }
  return EPI_OK;
}

void epi_config_run_id(const epi_config *cfg, char *buf, size_t len)
{
  if (cfg->run.id[0])
    snprintf(buf, len, "%s", cfg->run.id);
  else
    snprintf(buf, len, "%s-%ld-%ld", epi_scene_kind_name(cfg->scene.kind), cfg->run.seed,
             (long)getpid());
}
