/* profile_pub.c - PROFILE from the tables of observables.h (see profile_pub.h). */
#include "profile_pub.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *name_of(const char *base, const char *suffix)
{
  size_t n = strlen(base) + strlen(suffix) + 1;
  char *s = malloc(n);
  if (s) snprintf(s, n, "%s%s", base, suffix);
  return s;
}

void analysis_profile_release(epi_profile_t *prof)
{
  for (int32_t c = 0; prof->column && c < prof->ncols; c++) free(prof->column[c]);
  for (int32_t i = 0; prof->name && i < prof->n; i++) free(prof->name[i]);
  free(prof->column);
  free(prof->column_unit); /* the units are the table's strings */
  free(prof->value);
  free(prof->name);
  free(prof->scalar_unit);
  free(prof->scalar);
  memset(prof, 0, sizeof *prof);
}

int analysis_profile_fill(const analysis_result *R, epi_profile_t *prof)
{
  memset(prof, 0, sizeof *prof);
  analysis_column cols[2 * AQ_N];
  const int nc = analysis_observables_columns(cols), nr = R->nrows;
  int ns = 0;
  for (int t = 0; t < AT_N; t++) {
    const unsigned f = analysis_observables_tissue[t].flags;
    if (R->tissue[t].absent || (f & ANALYSIS_OBS_BY_SIDES)) continue;
    ns += 1 + !!(f & ANALYSIS_OBS_SEM) + !!(f & ANALYSIS_OBS_TAU);
  }
  prof->cycle = R->cycle;
  prof->states = (int32_t)R->states;
  prof->nrows = nr;
  prof->ncols = nc;
  prof->nvalues = nc * nr;
  prof->n = ns;
  prof->column = calloc((size_t)nc, sizeof *prof->column);
  prof->column_unit = calloc((size_t)nc, sizeof *prof->column_unit);
  prof->value = malloc(((size_t)nc * (size_t)nr + 1) * sizeof *prof->value);
  prof->name = calloc((size_t)ns + 1, sizeof *prof->name);
  prof->scalar_unit = calloc((size_t)ns + 1, sizeof *prof->scalar_unit);
  prof->scalar = malloc(((size_t)ns + 1) * sizeof *prof->scalar);
  int fail = !prof->column || !prof->column_unit || !prof->value || !prof->name ||
             !prof->scalar_unit || !prof->scalar;
  for (int k = 0; k < nc && !fail; k++) {
    const analysis_row_observable *o = &analysis_observables_row[cols[k].q];
    fail |= !(prof->column[k] = name_of(o->name, cols[k].sem ? "_sem" : ""));
    prof->column_unit[k] = (char *)o->unit;
    for (int r = 0; r < nr; r++) {
      const analysis_value *v = &R->row[cols[k].q][r];
      prof->value[(size_t)k * (size_t)nr + (size_t)r] = cols[k].sem ? v->sem : v->v;
    }
  }
  int i = 0;
  for (int t = 0; t < AT_N && !fail; t++) {
    const analysis_tissue_observable *o = &analysis_observables_tissue[t];
    const analysis_tissue_value *v = &R->tissue[t];
    if (v->absent || (o->flags & ANALYSIS_OBS_BY_SIDES)) continue;
    const struct {
      unsigned flag;
      const char *suffix;
      double x;
    } part[] = {{0, "", v->v}, {ANALYSIS_OBS_SEM, "_sem", v->sem}, {ANALYSIS_OBS_TAU, "_tau_int", v->tau}};
    for (int j = 0; j < 3 && !fail; j++)
      if (!part[j].flag || (o->flags & part[j].flag)) {
        fail |= !(prof->name[i] = name_of(o->name, part[j].suffix));
        prof->scalar_unit[i] = (char *)o->unit;
        prof->scalar[i++] = part[j].x;
      }
  }
  if (fail) {
    analysis_profile_release(prof);
    return -1;
  }
  return 0;
}
