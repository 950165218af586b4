/* profile_msg.c - PROFILE by name, and the conversion of version 2 (see profile_msg.h). */
#include "profile_msg.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const double *epi_profile_msg_column(const epi_profile_t *p, const char *name)
{
  if (!p || p->nrows < 0 || p->nvalues != (int64_t)p->ncols * p->nrows) return NULL;
  for (int32_t c = 0; c < p->ncols; c++)
    if (strcmp(p->column[c], name) == 0) return p->value + (size_t)c * (size_t)p->nrows;
  return NULL;
}

int epi_profile_msg_scalar(const epi_profile_t *p, const char *name, double *v)
{
  *v = NAN;
  if (!p) return -1;
  for (int32_t i = 0; i < p->n; i++)
    if (strcmp(p->name[i], name) == 0) {
      *v = p->scalar[i];
      return 0;
    }
  return -1;
}

int epi_profile_msg_check(const epi_profile_t *p, char *err, size_t errlen)
{
  if (p->nrows < 0 || p->ncols < 0 || p->nvalues != (int64_t)p->ncols * p->nrows) {
    snprintf(err, errlen, "nvalues %d is not ncols %d x nrows %d", (int)p->nvalues,
             (int)p->ncols, (int)p->nrows);
    return -1;
  }
  return 0;
}

static char *dup(const char *s)
{
  size_t n = strlen(s ? s : "") + 1;
  char *d = malloc(n);
  if (d) memcpy(d, s ? s : "", n);
  return d;
}

int epi_profile_msg_from_v2(const epi_profile_v2_t *o, epi_profile_t *p)
{
  /* version 2's arrays in profile.csv's order; the counts were int32 */
  const int32_t nr = o->nrows > 0 ? o->nrows : 0;
  const int shape = o->nshape == o->nrows;
  struct {
    const char *name;
    const double *d;
    const int32_t *i;
  } col[] = {{"n_cells", NULL, o->n_cells},
             {"traction", o->traction, NULL},
             {"traction_sem", o->traction_sem, NULL},
             {"stress", o->stress, NULL},
             {"stress_sem", o->stress_sem, NULL},
             {"offset", o->offset, NULL},
             {"offset_normal", o->offset_normal, NULL},
             {"offset_parallel", o->offset_parallel, NULL},
             {"cos2theta", o->cos2theta, NULL},
             {"abscos", o->abscos, NULL},
             {"tension", o->tension, NULL},
             {"tension_sem", o->tension_sem, NULL},
             {"n_junctions", NULL, o->n_junctions},
             {"cos2theta_sem", o->cos2theta_sem, NULL},
             {"abscos_sem", o->abscos_sem, NULL},
             {"aspect", o->aspect, NULL},
             {"aspect_sem", o->aspect_sem, NULL}};
  const int ncols = shape ? 17 : 13; /* version 1: no Fig. 4e columns */
  const struct {
    const char *name;
    double v;
  } sc[] = {{"mean_tension", o->mean_tension},
            {"mean_tension_sem", o->mean_tension_sem},
            {"tension_positive_fraction", o->tension_positive_fraction},
            {"hexagon_fraction", o->hexagon_fraction},
            {"lewis_slope", o->lewis_slope}};
  const int nsc = (int)(sizeof sc / sizeof sc[0]);
  memset(p, 0, sizeof *p);
  p->utime = o->utime, p->seq = o->seq, p->cycle = o->cycle, p->states = o->states;
  p->dropped = o->dropped;
  p->nrows = nr, p->ncols = ncols, p->nvalues = ncols * nr, p->n = nsc;
  p->run_id = dup(o->run_id);
  p->instance = dup(o->instance);
  p->column = calloc((size_t)ncols, sizeof *p->column);
  p->column_unit = calloc((size_t)ncols, sizeof *p->column_unit);
  p->value = malloc(((size_t)ncols * (size_t)nr + 1) * sizeof *p->value);
  p->name = calloc((size_t)nsc, sizeof *p->name);
  p->scalar_unit = calloc((size_t)nsc, sizeof *p->scalar_unit);
  p->scalar = malloc((size_t)nsc * sizeof *p->scalar);
  int fail = !p->run_id || !p->instance || !p->column || !p->column_unit || !p->value ||
             !p->name || !p->scalar_unit || !p->scalar;
  for (int c = 0; c < ncols && !fail; c++) {
    fail |= !(p->column[c] = dup(col[c].name)) || !(p->column_unit[c] = dup(""));
    for (int32_t r = 0; r < nr; r++)
      p->value[(size_t)c * (size_t)nr + (size_t)r] = col[c].d ? col[c].d[r] : col[c].i[r];
  }
  for (int i = 0; i < nsc && !fail; i++) {
    fail |= !(p->name[i] = dup(sc[i].name)) || !(p->scalar_unit[i] = dup(""));
    p->scalar[i] = sc[i].v;
  }
  if (fail) {
    if (!p->column || !p->column_unit) p->ncols = 0; /* what cleanup may walk */
    if (!p->name || !p->scalar_unit) p->n = 0;
    epi_profile_t_decode_cleanup(p);
    memset(p, 0, sizeof *p);
    return -1;
  }
  return 0;
}
