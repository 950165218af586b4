/* state_check.c - what a STATE must be before analysis_node trusts it (see state_check.h). */
#include "state_check.h"

#include <math.h>
#include <stdio.h>

#include "geometry.h"

/* The first non-finite (or, with nonneg, negative) entry of v[0..n-1], or -1. */
static long first_bad(const double *v, long n, int nonneg)
{
  for (long i = 0; i < n; i++)
    if (!isfinite(v[i]) || (nonneg && v[i] < 0.0)) return i;
  return -1;
}

int state_check_msg(const epi_state_t *msg, char *err, size_t errlen)
{
  const long nc = msg->nc, nv = msg->nv;
  if (nc <= 0 || nv < 3 || msg->ring_len < 3 * (int64_t)nc) {
    snprintf(err, errlen, "nv = %ld, nc = %ld, ring_len = %d do not describe a tissue", nv, nc,
             msg->ring_len);
    return -1;
  }
  if (!isfinite(msg->box_lx) || !isfinite(msg->box_ly) || msg->box_lx < 0 || msg->box_ly < 0) {
    snprintf(err, errlen, "box %g x %g is not finite and >= 0", msg->box_lx, msg->box_ly);
    return -1;
  }
  if ((msg->nb != 0 && msg->nb != msg->nc) ||
      (msg->ncontour != 0 && (int64_t)msg->ncontour != (int64_t)msg->nb * msg->m)) {
    snprintf(err, errlen, "nb = %d, m = %d, ncontour = %d: the basal layer must be absent or "
             "have nb = nc = %ld and ncontour 0 or nb * m", msg->nb, msg->m, msg->ncontour, nc);
    return -1;
  }
  int64_t off = 0;
  for (long c = 0; c < nc; c++) {
    if (msg->ring_offset[c] != off || msg->cell_nv[c] < 3 || msg->cell_nv[c] > EPI_MAX_SIDES) {
      snprintf(err, errlen, "cell %ld: %d sides at ring offset %d (expected 3..%d sides at "
               "offset %lld, the rings one after the other)", c, msg->cell_nv[c],
               msg->ring_offset[c], EPI_MAX_SIDES, (long long)off);
      return -1;
    }
    off += msg->cell_nv[c];
  }
  if (off != msg->ring_len || nv > off) {
    snprintf(err, errlen, "the rings hold %lld vertex slots, ring_len is %d and nv %ld (every "
             "vertex belongs to a ring)", (long long)off, msg->ring_len, nv);
    return -1;
  }
  const struct {
    const char *name;
    const double *v;
    long n;
    int nonneg;
  } arrays[] = {{"vx", msg->vx, nv, 0},          {"vy", msg->vy, nv, 0},
                {"J", msg->J, nc, 1},            {"K", msg->K, nc, 1},
                {"basal_x", msg->basal_x, msg->nb, 0}, {"basal_y", msg->basal_y, msg->nb, 0},
                {"traction_x", msg->traction_x, msg->nb, 0},
                {"traction_y", msg->traction_y, msg->nb, 0}};
  for (size_t k = 0; k < sizeof arrays / sizeof *arrays; k++) {
    long i = first_bad(arrays[k].v, arrays[k].n, arrays[k].nonneg);
    if (i >= 0) {
      snprintf(err, errlen, "%s[%ld] = %g (allowed: finite%s)", arrays[k].name, i, arrays[k].v[i],
               arrays[k].nonneg ? " and >= 0" : "");
      return -1;
    }
  }
  return 0;
}

int state_check_max_rows(size_t nc) { return (int)(nc / 6 + 1); }

int state_check_mesh(const epi_mesh *m, const epi_rows *rows, char *err, size_t errlen)
{
  double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
  for (size_t c = 0; c < m->nc; c++) {
    int n = epi_mesh_cell_unwrap(m, c, x, y);
    double a = epi_polygon_area(x, y, n);
    if (!(a > 0.0)) {
      snprintf(err, errlen, "cell %zu: area %g: its ring is not counter-clockwise", c, a);
      return -1;
    }
    if (!epi_polygon_is_convex(x, y, n)) {
      snprintf(err, errlen, "cell %zu is not a convex polygon", c);
      return -1;
    }
  }
  if (rows->nrows > state_check_max_rows(m->nc)) {
    snprintf(err, errlen, "%d rows from the edge for %zu cells: out of proportion (a tissue of "
             "%zu cells has at most %d)", rows->nrows, m->nc, m->nc, state_check_max_rows(m->nc));
    return -1;
  }
  return 0;
}

int state_check_run(const epi_state_t *msg, epi_scene_kind kind, int64_t run_nc, char *err,
                    size_t errlen)
{
  int want = kind == EPI_SCENE_CONFLUENT ? EPI_BOX_PERIODIC
             : kind == EPI_SCENE_STRIPE  ? EPI_BOX_STRIPE
                                         : EPI_BOX_OPEN;
  if (msg->boundary != want) {
    snprintf(err, errlen, "boundary %d, but the run's scene is %s (boundary %d)", msg->boundary,
             epi_scene_kind_name(kind), want);
    return -1;
  }
  if (run_nc > 0 && msg->nc != run_nc) {
    snprintf(err, errlen, "%d cells, but the run's states have %lld (the model neither divides "
             "nor removes cells)", msg->nc, (long long)run_nc);
    return -1;
  }
  return 0;
}
