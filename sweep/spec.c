/* spec.c - read and validate a sweep spec (libyaml document API; format in spec.h).
 *
 * Strict like the configuration loader: unknown keys, repeated keys and values of the
 * wrong kind are refused with SPEC:LINE:COLUMN.  Grid values are checked by the
 * configuration's own schema (epi_config_set_text on the loaded base), so a spec accepts
 * exactly what --set accepts.
 */
#include "spec.h"

#include <errno.h>
#include <libgen.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

typedef struct {
  epi_sweep_spec *sp;
  yaml_document_t *doc;
  char *err;
  size_t errlen;
  epi_config base; /* the base configuration, for checking values */
} loader;

static const char *scalar(const yaml_node_t *n) { return (const char *)n->data.scalar.value; }

static const char *kind(const yaml_node_t *n)
{
  return n->type == YAML_SCALAR_NODE     ? "a single value"
         : n->type == YAML_SEQUENCE_NODE ? "a list"
         : n->type == YAML_MAPPING_NODE  ? "a mapping"
                                         : "nothing";
}

static void where(const loader *L, const yaml_node_t *n, char *buf, size_t len)
{
  snprintf(buf, len, "%s:%lu:%lu", L->sp->path, (unsigned long)n->start_mark.line + 1,
           (unsigned long)n->start_mark.column + 1);
}

static int fail_at(loader *L, const yaml_node_t *n, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static int fail_at(loader *L, const yaml_node_t *n, const char *fmt, ...)
{
  char w[EPI_SWEEP_SRC_LEN], msg[768];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  where(L, n, w, sizeof w);
  snprintf(L->err, L->errlen, "%s: %s", w, msg);
  return EPI_EINVAL;
}

static yaml_node_t *node(loader *L, int id) { return yaml_document_get_node(L->doc, id); }

/* A whole number in [lo, hi] from a plain scalar. */
static int get_long(loader *L, const yaml_node_t *n, const char *what, long lo, long hi, long *v)
{
  if (n->type != YAML_SCALAR_NODE || n->data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
    return fail_at(L, n, "%s: expected an integer, got %s; allowed [%ld, %ld]", what,
                   n->type == YAML_SCALAR_NODE ? "quoted text" : kind(n), lo, hi);
  char *end;
  errno = 0;
  long x = strtol(scalar(n), &end, 10);
  if (!*scalar(n) || *end || errno || x < lo || x > hi)
    return fail_at(L, n, "%s: value '%s' is not an integer in [%ld, %ld]", what, scalar(n), lo,
                   hi);
  *v = x;
  return EPI_OK;
}

static int get_double(loader *L, const yaml_node_t *n, const char *what, double *v)
{
  char *end;
  if (n->type != YAML_SCALAR_NODE || n->data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
    return fail_at(L, n, "%s: expected a number, got %s", what,
                   n->type == YAML_SCALAR_NODE ? "quoted text" : kind(n));
  *v = strtod(scalar(n), &end);
  if (!*scalar(n) || *end || !isfinite(*v))
    return fail_at(L, n, "%s: value '%s' is not a finite number", what, scalar(n));
  return EPI_OK;
}

static int get_text(loader *L, const yaml_node_t *n, const char *what, char *buf, size_t len)
{
  if (n->type != YAML_SCALAR_NODE) return fail_at(L, n, "%s: expected text, got %s", what, kind(n));
  if (strlen(scalar(n)) >= len)
    return fail_at(L, n, "%s: '%s' is longer than %zu characters", what, scalar(n), len - 1);
  snprintf(buf, len, "%s", scalar(n));
  return EPI_OK;
}

/* A path relative to the spec's directory (absolute paths as they are). */
static int resolve(loader *L, const yaml_node_t *at, const char *rel, char *buf, size_t len)
{
  char tmp[EPI_SWEEP_PATH_LEN];
  snprintf(tmp, sizeof tmp, "%s", L->sp->path);
  int n = rel[0] == '/' ? snprintf(buf, len, "%s", rel)
                        : snprintf(buf, len, "%s/%s", dirname(tmp), rel);
  if (n < 0 || (size_t)n >= len)
    return fail_at(L, at, "path '%s' is longer than %zu characters", rel, len - 1);
  return EPI_OK;
}

/* Check one value of key against the schema, on a copy of the base.  at_key (may be NULL)
 * is where an unknown key is reported. */
static int check_value(loader *L, const char *key, const yaml_node_t *vn, const yaml_node_t *at_key)
{
  char msg[768], src[EPI_SWEEP_SRC_LEN];
  if (vn->type != YAML_SCALAR_NODE)
    return fail_at(L, vn, "key '%s': expected a value, got %s", key, kind(vn));
  if (strlen(scalar(vn)) >= EPI_SWEEP_VALUE_LEN)
    return fail_at(L, vn, "key '%s': value '%.40s...' is longer than %d characters", key,
                   scalar(vn), EPI_SWEEP_VALUE_LEN - 1);
  static const char *const refused[] = {"run.seed", "run.cycles", "lcm.url", NULL};
  for (int i = 0; refused[i]; i++)
    if (!strcmp(key, refused[i]))
      return fail_at(L, vn, "key '%s' is set by the sweep (use 'seeds', 'cycles'; runs write "
                     "their own logs), not by 'set', 'grid' or 'zip'", key);
  epi_config *c = malloc(sizeof *c);
  if (!c) return fail_at(L, vn, "out of memory");
  *c = L->base;
  where(L, vn, src, sizeof src);
  int rc = epi_config_set_text(c, key, scalar(vn), 0, src, msg, sizeof msg);
  free(c);
  int unknown = !epi_config_key_find(key) && strncmp(key, "scene.overrides", 15);
  if (rc) return fail_at(L, unknown && at_key ? at_key : vn, "%s", msg);
  return EPI_OK;
}

static int axis_alloc(loader *L, const yaml_node_t *at, epi_sweep_axis *a, const char *key,
                      size_t n)
{
  memset(a, 0, sizeof *a);
  snprintf(a->key, sizeof a->key, "%s", key);
  a->value = calloc(n ? n : 1, sizeof *a->value);
  a->src = calloc(n ? n : 1, sizeof *a->src);
  if (!a->value || !a->src) return fail_at(L, at, "out of memory");
  a->n = n;
  return EPI_OK;
}

/* {from, to, step} or {from, to, count}: the values as text, %.10g so that 0.1 steps print
 * as 0.3 and not 0.30000000000000004. */
static int load_range(loader *L, const char *key, const yaml_node_t *kn, const yaml_node_t *vn,
                      epi_sweep_axis *a)
{
  double from = NAN, to = NAN, step = NAN;
  long count = 0;
  const yaml_node_t *fn = NULL;
  for (yaml_node_pair_t *p = vn->data.mapping.pairs.start; p < vn->data.mapping.pairs.top; p++) {
    yaml_node_t *fk = node(L, p->key), *x = node(L, p->value);
    const char *k = fk->type == YAML_SCALAR_NODE ? scalar(fk) : "";
    char what[256];
    snprintf(what, sizeof what, "key '%s' range '%s'", key, k);
    int rc;
    if (!strcmp(k, "from")) rc = get_double(L, x, what, &from), fn = x;
    else if (!strcmp(k, "to")) rc = get_double(L, x, what, &to);
    else if (!strcmp(k, "step")) rc = get_double(L, x, what, &step);
    else if (!strcmp(k, "count")) rc = get_long(L, x, what, 1, EPI_SWEEP_MAX_VALUES, &count);
    else
      return fail_at(L, fk, "key '%s': unknown range field '%s', allowed from, to, step | count",
                     key, k);
    if (rc) return rc;
  }
  if (isnan(from) || isnan(to) || (isnan(step) == (count == 0)))
    return fail_at(L, vn, "key '%s': a range needs from, to and one of step, count", key);
  if (to < from) return fail_at(L, vn, "key '%s': range to %g is below from %g", key, to, from);
  size_t n;
  if (count) {
    n = (size_t)count;
    if (n == 1 && to != from)
      return fail_at(L, vn, "key '%s': count 1 needs to = from", key);
    step = n > 1 ? (to - from) / (double)(n - 1) : 0;
  } else {
    if (!(step > 0)) return fail_at(L, vn, "key '%s': range step %g, allowed > 0", key, step);
    double k = floor((to - from) / step + 1e-9);
    if (k + 1 > EPI_SWEEP_MAX_VALUES)
      return fail_at(L, vn, "key '%s': the range has %.0f values, at most %d allowed", key, k + 1,
                     EPI_SWEEP_MAX_VALUES);
    n = (size_t)k + 1;
  }
  if (axis_alloc(L, vn, a, key, n)) return EPI_ENOMEM;
  for (size_t i = 0; i < n; i++) {
    double v = from + (double)i * step;
    snprintf(a->value[i], sizeof a->value[i], "%.10g", fabs(v) < 1e-12 * fabs(step) ? 0.0 : v);
    where(L, fn, a->src[i], sizeof a->src[i]);
    /* check the generated text as if it stood where 'from' stands */
    yaml_node_t fake = *fn;
    fake.data.scalar.value = (yaml_char_t *)a->value[i];
    if (check_value(L, key, &fake, kn)) return EPI_EINVAL;
  }
  return EPI_OK;
}

/* One key: a list, a range, or (allow_scalar: `set`) one value.  A grid key's values must
 * differ (a repeated value would run the same point twice); a zipped key's need not. */
static int load_axis(loader *L, const yaml_node_t *kn, const yaml_node_t *vn, int allow_scalar,
                     int zipped, epi_sweep_axis *a)
{
  if (kn->type != YAML_SCALAR_NODE) return fail_at(L, kn, "expected a configuration key");
  const char *key = scalar(kn);
  if (vn->type == YAML_SCALAR_NODE) {
    if (!allow_scalar)
      return fail_at(L, vn, "key '%s': expected a list [v1, v2, ...] or a range {from, to, "
                     "step|count}, got a single value (fixed values go under 'set')", key);
    if (check_value(L, key, vn, kn) || axis_alloc(L, vn, a, key, 1)) return EPI_EINVAL;
    snprintf(a->value[0], sizeof a->value[0], "%s", scalar(vn));
    where(L, vn, a->src[0], sizeof a->src[0]);
    return EPI_OK;
  }
  if (!allow_scalar && vn->type == YAML_MAPPING_NODE) return load_range(L, key, kn, vn, a);
  if (vn->type != YAML_SEQUENCE_NODE || allow_scalar)
    return fail_at(L, vn, "key '%s': expected %s, got %s", key,
                   allow_scalar ? "one value" : "a list or a range", kind(vn));
  size_t n = (size_t)(vn->data.sequence.items.top - vn->data.sequence.items.start);
  if (n == 0) return fail_at(L, vn, "key '%s': the list is empty", key);
  if (n > EPI_SWEEP_MAX_VALUES)
    return fail_at(L, vn, "key '%s': %zu values, at most %d allowed", key, n, EPI_SWEEP_MAX_VALUES);
  if (axis_alloc(L, vn, a, key, n)) return EPI_ENOMEM;
  for (size_t i = 0; i < n; i++) {
    yaml_node_t *x = node(L, vn->data.sequence.items.start[i]);
    if (check_value(L, key, x, kn)) return EPI_EINVAL;
    for (size_t j = 0; j < i && !zipped; j++)
      if (!strcmp(a->value[j], scalar(x)))
        return fail_at(L, x, "key '%s': value '%s' is listed twice", key, scalar(x));
    snprintf(a->value[i], sizeof a->value[i], "%s", scalar(x));
    where(L, x, a->src[i], sizeof a->src[i]);
  }
  return EPI_OK;
}

/* Refuse a key that another axis (or `set`) already varies. */
static int check_unique(loader *L, const yaml_node_t *kn)
{
  const epi_sweep_spec *sp = L->sp;
  for (size_t i = 0; i < sp->naxes; i++)
    if (!strcmp(sp->axis[i].key, scalar(kn)))
      return fail_at(L, kn, "key '%s' is varied twice (first at %s)", scalar(kn),
                     sp->axis[i].src[0]);
  for (size_t i = 0; i < sp->nset; i++)
    if (!strcmp(sp->set[i].key, scalar(kn)))
      return fail_at(L, kn, "key '%s' is both in 'set' (at %s) and varied", scalar(kn),
                     sp->set[i].src[0]);
  if (sp->naxes == EPI_SWEEP_MAX_AXES)
    return fail_at(L, kn, "more than %d keys varied", EPI_SWEEP_MAX_AXES);
  return EPI_OK;
}

static int load_map(loader *L, const yaml_node_t *vn, const char *what)
{
  if (vn->type != YAML_MAPPING_NODE)
    return fail_at(L, vn, "'%s': expected a mapping of configuration keys, got %s", what, kind(vn));
  return EPI_OK;
}

static int load_set(loader *L, const yaml_node_t *vn)
{
  if (load_map(L, vn, "set")) return EPI_EINVAL;
  for (yaml_node_pair_t *p = vn->data.mapping.pairs.start; p < vn->data.mapping.pairs.top; p++) {
    yaml_node_t *kn = node(L, p->key);
    if (L->sp->nset == EPI_SWEEP_MAX_AXES)
      return fail_at(L, kn, "more than %d keys in 'set'", EPI_SWEEP_MAX_AXES);
    for (size_t i = 0; kn->type == YAML_SCALAR_NODE && i < L->sp->nset; i++)
      if (!strcmp(L->sp->set[i].key, scalar(kn)))
        return fail_at(L, kn, "key '%s' given twice in 'set'", scalar(kn));
    epi_sweep_axis *a = &L->sp->set[L->sp->nset];
    if (load_axis(L, kn, node(L, p->value), 1, 0, a)) return EPI_EINVAL;
    L->sp->nset++;
    /* grid values after 'set' are checked on top of the fixed ones; every point is checked
     * whole at the end in any case (epi_sweep_spec_config) */
    epi_config_set_text(&L->base, a->key, a->value[0], 0, a->src[0], L->err, L->errlen);
  }
  return EPI_OK;
}

static int load_grid(loader *L, const yaml_node_t *vn)
{
  if (load_map(L, vn, "grid")) return EPI_EINVAL;
  epi_sweep_spec *sp = L->sp;
  for (yaml_node_pair_t *p = vn->data.mapping.pairs.start; p < vn->data.mapping.pairs.top; p++) {
    yaml_node_t *kn = node(L, p->key);
    if (kn->type == YAML_SCALAR_NODE && check_unique(L, kn)) return EPI_EINVAL;
    epi_sweep_axis *a = &sp->axis[sp->naxes];
    if (load_axis(L, kn, node(L, p->value), 0, 0, a)) return EPI_EINVAL;
    a->factor = (int)sp->nfactors;
    sp->factor_len[sp->nfactors++] = a->n;
    sp->naxes++;
  }
  return EPI_OK;
}

static int load_zip(loader *L, const yaml_node_t *vn)
{
  epi_sweep_spec *sp = L->sp;
  if (vn->type != YAML_SEQUENCE_NODE)
    return fail_at(L, vn, "'zip': expected a list of groups {key: [values], key: [values]}, "
                   "got %s", kind(vn));
  for (yaml_node_item_t *it = vn->data.sequence.items.start; it < vn->data.sequence.items.top;
       it++) {
    yaml_node_t *g = node(L, *it);
    if (load_map(L, g, "zip group")) return EPI_EINVAL;
    size_t first = sp->naxes;
    for (yaml_node_pair_t *p = g->data.mapping.pairs.start; p < g->data.mapping.pairs.top; p++) {
      yaml_node_t *kn = node(L, p->key);
      if (kn->type == YAML_SCALAR_NODE && check_unique(L, kn)) return EPI_EINVAL;
      epi_sweep_axis *a = &sp->axis[sp->naxes];
      if (load_axis(L, kn, node(L, p->value), 0, 1, a)) return EPI_EINVAL;
      if (sp->naxes > first && a->n != sp->axis[first].n)
        return fail_at(L, node(L, p->value), "zip group: key '%s' has %zu values but '%s' has "
                       "%zu; zipped keys need as many values each", a->key, a->n,
                       sp->axis[first].key, sp->axis[first].n);
      a->factor = (int)sp->nfactors;
      sp->naxes++;
    }
    if (sp->naxes == first) return fail_at(L, g, "zip group: no keys");
    sp->factor_len[sp->nfactors++] = sp->axis[first].n;
  }
  return EPI_OK;
}

static int load_seeds(loader *L, const yaml_node_t *vn)
{
  epi_sweep_spec *sp = L->sp;
  const long smax = 4294967295L;
  if (vn->type == YAML_MAPPING_NODE) {
    long from = -1, count = -1;
    for (yaml_node_pair_t *p = vn->data.mapping.pairs.start; p < vn->data.mapping.pairs.top; p++) {
      yaml_node_t *kn = node(L, p->key), *x = node(L, p->value);
      const char *k = kn->type == YAML_SCALAR_NODE ? scalar(kn) : "";
      if (!strcmp(k, "from")) {
        if (get_long(L, x, "seeds.from", 0, smax, &from)) return EPI_EINVAL;
      } else if (!strcmp(k, "count")) {
        if (get_long(L, x, "seeds.count", 1, EPI_SWEEP_MAX_SEEDS, &count)) return EPI_EINVAL;
      } else
        return fail_at(L, kn, "seeds: unknown field '%s', allowed from, count", k);
    }
    if (from < 0 || count < 0) return fail_at(L, vn, "seeds: a range needs from and count");
    if (from + count - 1 > smax)
      return fail_at(L, vn, "seeds: %ld + %ld - 1 is above %ld", from, count, smax);
    for (long i = 0; i < count; i++) sp->seed[i] = from + i;
    sp->nseeds = (size_t)count;
    return EPI_OK;
  }
  if (vn->type != YAML_SEQUENCE_NODE)
    return fail_at(L, vn, "seeds: expected a list of integers or {from, count}, got %s", kind(vn));
  for (yaml_node_item_t *it = vn->data.sequence.items.start; it < vn->data.sequence.items.top;
       it++) {
    yaml_node_t *x = node(L, *it);
    if (sp->nseeds == EPI_SWEEP_MAX_SEEDS)
      return fail_at(L, x, "seeds: more than %d", EPI_SWEEP_MAX_SEEDS);
    long s;
    if (get_long(L, x, "seeds", 0, smax, &s)) return EPI_EINVAL;
    for (size_t j = 0; j < sp->nseeds; j++)
      if (sp->seed[j] == s) return fail_at(L, x, "seeds: %ld is listed twice", s);
    sp->seed[sp->nseeds++] = s;
  }
  if (!sp->nseeds) return fail_at(L, vn, "seeds: the list is empty");
  return EPI_OK;
}

/* N, or {after_anneal: N} (counted from each run's run.anneal_cycles). */
static int load_cycle_count(loader *L, const yaml_node_t *vn, const char *what, long lo,
                            long *v, int *after_anneal)
{
  *after_anneal = 0;
  if (vn->type != YAML_MAPPING_NODE) return get_long(L, vn, what, lo, 1L << 40, v);
  for (yaml_node_pair_t *p = vn->data.mapping.pairs.start; p < vn->data.mapping.pairs.top; p++) {
    yaml_node_t *kn = node(L, p->key);
    const char *k = kn->type == YAML_SCALAR_NODE ? scalar(kn) : "";
    if (strcmp(k, "after_anneal"))
      return fail_at(L, kn, "%s: unknown field '%s', allowed a number or {after_anneal: N}", what, k);
    if (get_long(L, node(L, p->value), what, lo, 1L << 40, v)) return EPI_EINVAL;
    *after_anneal = 1;
  }
  if (!*after_anneal) return fail_at(L, vn, "%s: expected a number or {after_anneal: N}", what);
  return EPI_OK;
}

static int load_analysis(loader *L, const yaml_node_t *vn)
{
  if (vn->type != YAML_MAPPING_NODE)
    return fail_at(L, vn, "analysis: expected a mapping {from_cycle: N | {after_anneal: N}}, "
                   "got %s", kind(vn));
  for (yaml_node_pair_t *p = vn->data.mapping.pairs.start; p < vn->data.mapping.pairs.top; p++) {
    yaml_node_t *kn = node(L, p->key);
    const char *k = kn->type == YAML_SCALAR_NODE ? scalar(kn) : "";
    if (strcmp(k, "from_cycle"))
      return fail_at(L, kn, "analysis: unknown field '%s', allowed from_cycle", k);
    if (load_cycle_count(L, node(L, p->value), "analysis.from_cycle", 0, &L->sp->from_cycle,
                         &L->sp->from_after_anneal))
      return EPI_EINVAL;
  }
  return EPI_OK;
}

static int check_color(loader *L, const yaml_node_t *x, const char *color)
{
  static const char *const ok[] = {"row", "aspect", "sides", "tension", NULL};
  for (int i = 0; ok[i]; i++)
    if (!strcmp(color, ok[i])) return EPI_OK;
  return fail_at(L, x, "color '%s' is not one of row, aspect, sides, tension", color);
}

/* {point: N, seed: S, cycle: N, color: C} (movie: every in place of cycle). */
static int load_picture(loader *L, const yaml_node_t *vn, int movie, epi_sweep_picture *pic)
{
  const char *what = movie ? "movie" : "pictures";
  if (vn->type != YAML_MAPPING_NODE)
    return fail_at(L, vn, "%s: expected a mapping {point, seed, %s, color}, got %s", what,
                   movie ? "every" : "cycle", kind(vn));
  *pic = (epi_sweep_picture){0, -1, 0, movie ? 10 : -1, "row"};
  for (yaml_node_pair_t *p = vn->data.mapping.pairs.start; p < vn->data.mapping.pairs.top; p++) {
    yaml_node_t *kn = node(L, p->key), *x = node(L, p->value);
    const char *k = kn->type == YAML_SCALAR_NODE ? scalar(kn) : "";
    int rc;
    if (!strcmp(k, "point")) rc = get_long(L, x, "point", 0, EPI_SWEEP_MAX_RUNS - 1, &pic->point);
    else if (!strcmp(k, "seed")) rc = get_long(L, x, "seed", 0, 4294967295L, &pic->seed);
    else if (!movie && !strcmp(k, "cycle")) rc = get_long(L, x, "cycle", 0, 1L << 60, &pic->cycle);
    else if (movie && !strcmp(k, "every")) rc = get_long(L, x, "every", 1, 1L << 30, &pic->cycle);
    else if (!strcmp(k, "color"))
      rc = get_text(L, x, "color", pic->color, sizeof pic->color) || check_color(L, x, pic->color);
    else
      return fail_at(L, kn, "%s: unknown field '%s', allowed point, seed, %s, color", what, k,
                     movie ? "every" : "cycle");
    if (rc) return EPI_EINVAL;
  }
  return EPI_OK;
}

static int load_pictures(loader *L, const yaml_node_t *vn)
{
  if (vn->type != YAML_SEQUENCE_NODE)
    return fail_at(L, vn, "pictures: expected a list of {point, seed, cycle, color}, got %s",
                   kind(vn));
  for (yaml_node_item_t *it = vn->data.sequence.items.start; it < vn->data.sequence.items.top;
       it++) {
    if (L->sp->npictures == EPI_SWEEP_MAX_PICTURES)
      return fail_at(L, node(L, *it), "pictures: more than %d", EPI_SWEEP_MAX_PICTURES);
    if (load_picture(L, node(L, *it), 0, &L->sp->picture[L->sp->npictures++])) return EPI_EINVAL;
  }
  return EPI_OK;
}

static const char *const top_keys[] = {"name", "title", "base", "set", "grid", "zip",
                                       "seeds", "cycles", "analysis", "out", "plot",
                                       "pictures", "movie", NULL};

/* The base first: grid values are checked against it. */
static int load_base(loader *L, const yaml_node_t *root)
{
  for (yaml_node_pair_t *p = root->data.mapping.pairs.start; p < root->data.mapping.pairs.top; p++) {
    yaml_node_t *kn = node(L, p->key);
    if (kn->type != YAML_SCALAR_NODE || strcmp(scalar(kn), "base")) continue;
    char rel[EPI_SWEEP_PATH_LEN], msg[768];
    if (get_text(L, node(L, p->value), "base", rel, sizeof rel)) return EPI_EINVAL;
    if (resolve(L, node(L, p->value), rel, L->sp->base, sizeof L->sp->base)) return EPI_EINVAL;
    epi_config_init(&L->base);
    if (epi_config_load_file(&L->base, L->sp->base, msg, sizeof msg))
      return fail_at(L, node(L, p->value), "base: %s", msg);
    return EPI_OK;
  }
  return fail_at(L, root, "no 'base' (the configuration the sweep starts from)");
}

static int load_root(loader *L, const yaml_node_t *root)
{
  epi_sweep_spec *sp = L->sp;
  if (!root || root->type != YAML_MAPPING_NODE)
    return root ? fail_at(L, root, "expected a mapping (base, grid, seeds, ...), got %s", kind(root))
                : (snprintf(L->err, L->errlen, "%s: empty spec", sp->path), EPI_EINVAL);
  if (load_base(L, root)) return EPI_EINVAL;
  unsigned long seen[16] = {0};
  for (yaml_node_pair_t *p = root->data.mapping.pairs.start; p < root->data.mapping.pairs.top; p++) {
    yaml_node_t *kn = node(L, p->key), *vn = node(L, p->value);
    const char *k = kn->type == YAML_SCALAR_NODE ? scalar(kn) : "";
    int i = 0;
    while (top_keys[i] && strcmp(top_keys[i], k)) i++;
    if (!top_keys[i])
      return fail_at(L, kn, "unknown key '%s', allowed name, title, base, set, grid, zip, seeds, "
                     "cycles, analysis, out, plot, pictures, movie", k);
    if (seen[i]) return fail_at(L, kn, "key '%s' given twice (first at line %lu)", k, seen[i]);
    seen[i] = (unsigned long)kn->start_mark.line + 1;
    int rc = EPI_OK;
    if (!strcmp(k, "name")) {
      rc = get_text(L, vn, "name", sp->name, sizeof sp->name);
      if (!rc && (!sp->name[0] || strspn(sp->name, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnop"
                                                    "qrstuvwxyz0123456789_.-") != strlen(sp->name)))
        rc = fail_at(L, vn, "name '%s': allowed characters A-Z a-z 0-9 _ . -", sp->name);
    } else if (!strcmp(k, "title")) rc = get_text(L, vn, "title", sp->title, sizeof sp->title);
    else if (!strcmp(k, "set")) rc = load_set(L, vn);
    else if (!strcmp(k, "grid")) rc = load_grid(L, vn);
    else if (!strcmp(k, "zip")) rc = load_zip(L, vn);
    else if (!strcmp(k, "seeds")) rc = load_seeds(L, vn);
    else if (!strcmp(k, "cycles"))
      rc = load_cycle_count(L, vn, "cycles", 1, &sp->cycles, &sp->cycles_after_anneal);
    else if (!strcmp(k, "analysis")) rc = load_analysis(L, vn);
    else if (!strcmp(k, "out") && !sp->out[0]) rc = get_text(L, vn, "out", sp->out, sizeof sp->out);
    else if (!strcmp(k, "plot")) {
      char rel[EPI_SWEEP_PATH_LEN];
      rc = get_text(L, vn, "plot", rel, sizeof rel);
      if (!rc) rc = resolve(L, vn, rel, sp->plot, sizeof sp->plot);
    } else if (!strcmp(k, "pictures")) rc = load_pictures(L, vn);
    else if (!strcmp(k, "movie")) {
      rc = load_picture(L, vn, 1, &sp->movie);
      sp->has_movie = 1;
    }
    if (rc) return EPI_EINVAL;
  }
  if (!sp->nseeds) {
    double s;
    epi_config_get_number(&L->base, "run.seed", &s);
    sp->seed[0] = (long)s;
    sp->nseeds = 1;
  }
  return EPI_OK;
}

int epi_sweep_spec_load(epi_sweep_spec *sp, const char *path, const char *out_override,
                        char *err, size_t errlen)
{
  memset(sp, 0, sizeof *sp);
  sp->cycles = -1;
  snprintf(sp->path, sizeof sp->path, "%s", path);
  if (out_override) snprintf(sp->out, sizeof sp->out, "%s", out_override);
  FILE *f = fopen(path, "rb");
  if (!f) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return EPI_EINVAL;
  }
  yaml_parser_t parser;
  yaml_document_t doc;
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_file(&parser, f);
  if (!yaml_parser_load(&parser, &doc)) {
    const yaml_mark_t *m = parser.problem ? &parser.problem_mark : &parser.context_mark;
    snprintf(err, errlen, "%s:%lu:%lu: YAML syntax error: %s", path, (unsigned long)m->line + 1,
             (unsigned long)m->column + 1, parser.problem ? parser.problem : "unreadable");
    yaml_parser_delete(&parser);
    fclose(f);
    return EPI_EINVAL;
  }
  loader *L = calloc(1, sizeof *L);
  int rc = EPI_ENOMEM;
  if (L) {
    *L = (loader){.sp = sp, .doc = &doc, .err = err, .errlen = errlen};
    rc = load_root(L, yaml_document_get_root_node(&doc));
  }
  free(L);
  yaml_document_delete(&doc);
  yaml_parser_delete(&parser);
  fclose(f);
  if (rc) return rc;
  if (!sp->name[0]) { /* the file's name without .yaml */
    char tmp[EPI_SWEEP_PATH_LEN];
    snprintf(tmp, sizeof tmp, "%s", path);
    char *b = basename(tmp), *dot = strrchr(b, '.');
    if (dot && dot != b) *dot = 0;
    snprintf(sp->name, sizeof sp->name, "%s", b);
  }
  if (!sp->out[0]) snprintf(sp->out, sizeof sp->out, "out/sweep/%s", sp->name);
  sp->npoints = 1;
  for (size_t i = 0; i < sp->nfactors; i++) {
    if (sp->npoints * sp->factor_len[i] * sp->nseeds > EPI_SWEEP_MAX_RUNS) {
      snprintf(err, errlen, "%s: more than %d runs", path, EPI_SWEEP_MAX_RUNS);
      return EPI_EINVAL;
    }
    sp->npoints *= sp->factor_len[i];
  }
  sp->nruns = sp->npoints * sp->nseeds;
  for (size_t i = 0; i < sp->npictures + (size_t)sp->has_movie; i++) {
    epi_sweep_picture *p = i < sp->npictures ? &sp->picture[i] : &sp->movie;
    const char *what = i < sp->npictures ? "pictures" : "movie";
    if ((size_t)p->point >= sp->npoints) {
      snprintf(err, errlen, "%s: %s: point %ld, allowed 0 .. %zu", path, what, p->point,
               sp->npoints - 1);
      return EPI_EINVAL;
    }
    size_t s = 0;
    while (p->seed >= 0 && s < sp->nseeds && sp->seed[s] != p->seed) s++;
    if (s == sp->nseeds) {
      snprintf(err, errlen, "%s: %s: seed %ld is not one of the spec's seeds", path, what, p->seed);
      return EPI_EINVAL;
    }
    p->run = p->point * (long)sp->nseeds + (long)s;
  }
  /* Every point as a whole: constraints between keys, and the analysis window. */
  epi_config *c = malloc(sizeof *c);
  if (!c) return EPI_ENOMEM;
  for (size_t pt = 0; pt < sp->npoints && rc == EPI_OK; pt++) {
    rc = epi_sweep_spec_config(sp, pt * sp->nseeds, c, err, errlen);
    long from = rc ? 0 : epi_sweep_spec_from_cycle(sp, c);
    if (rc == EPI_OK && from >= c->run.cycles) {
      snprintf(err, errlen, "%s: run %zu: analysis.from_cycle %ld is not below the run's %ld "
               "cycles", path, pt * sp->nseeds, from, c->run.cycles);
      rc = EPI_EINVAL;
    }
  }
  free(c);
  return rc;
}

long epi_sweep_spec_from_cycle(const epi_sweep_spec *sp, const epi_config *cfg)
{
  return sp->from_cycle + (sp->from_after_anneal ? cfg->run.anneal_cycles : 0);
}

void epi_sweep_spec_free(epi_sweep_spec *sp)
{
  for (size_t i = 0; i < sp->naxes; i++) free(sp->axis[i].value), free(sp->axis[i].src);
  for (size_t i = 0; i < sp->nset; i++) free(sp->set[i].value), free(sp->set[i].src);
  sp->naxes = sp->nset = 0;
}

void epi_sweep_spec_point(const epi_sweep_spec *sp, size_t point, size_t *idx)
{
  size_t fidx[EPI_SWEEP_MAX_AXES];
  for (size_t f = sp->nfactors; f-- > 0;) {
    fidx[f] = point % sp->factor_len[f];
    point /= sp->factor_len[f];
  }
  for (size_t a = 0; a < sp->naxes; a++) idx[a] = fidx[sp->axis[a].factor];
}

int epi_sweep_spec_config(const epi_sweep_spec *sp, size_t run, epi_config *cfg, char *err,
                          size_t errlen)
{
  char msg[768], buf[64];
  size_t idx[EPI_SWEEP_MAX_AXES];
  epi_sweep_spec_point(sp, run / sp->nseeds, idx);
  epi_config_init(cfg);
  if (epi_config_load_file(cfg, sp->base, err, errlen)) return EPI_EINVAL;
  for (size_t i = 0; i < sp->nset; i++)
    if (epi_config_set_text(cfg, sp->set[i].key, sp->set[i].value[0], 0, sp->set[i].src[0], msg,
                            sizeof msg)) {
      snprintf(err, errlen, "%s: %s", sp->set[i].src[0], msg);
      return EPI_EINVAL;
    }
  for (size_t a = 0; a < sp->naxes; a++) {
    const epi_sweep_axis *ax = &sp->axis[a];
    if (epi_config_set_text(cfg, ax->key, ax->value[idx[a]], 0, ax->src[idx[a]], msg,
                            sizeof msg)) {
      snprintf(err, errlen, "%s: %s", ax->src[idx[a]], msg);
      return EPI_EINVAL;
    }
  }
  snprintf(buf, sizeof buf, "%ld", sp->seed[run % sp->nseeds]);
  epi_config_set_text(cfg, "run.seed", buf, 0, sp->path, msg, sizeof msg);
  if (sp->cycles > 0) {
    snprintf(buf, sizeof buf, "%ld", sp->cycles + (sp->cycles_after_anneal ? cfg->run.anneal_cycles : 0));
    epi_config_set_text(cfg, "run.cycles", buf, 0, sp->path, msg, sizeof msg);
  }
  if (epi_config_finalize(cfg, msg, sizeof msg)) {
    size_t pos = (size_t)snprintf(err, errlen, "%s: run %zu (", sp->path, run);
    for (size_t a = 0; a < sp->naxes && pos < errlen; a++)
      pos += (size_t)snprintf(err + pos, errlen - pos, "%s%s=%s", a ? ", " : "", sp->axis[a].key,
                              sp->axis[a].value[idx[a]]);
    if (pos < errlen) snprintf(err + pos, errlen - pos, "): %s", msg);
    return EPI_EINVAL;
  }
  return EPI_OK;
}

void epi_sweep_spec_run_dir(const epi_sweep_spec *sp, size_t run, char *buf, size_t len)
{
  snprintf(buf, len, "%s/runs/%04zu", sp->out, run);
}
