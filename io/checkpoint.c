/* checkpoint.c - writing and reading run checkpoints (see checkpoint.h). */
#include "checkpoint.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "safe_file.h"
#include "wire_check.h"

/* What the programs before checkpoint_t wrote (format versions 1 to 5): refused by name. */
static const char LEGACY_MAGIC[8] = {'E', 'P', 'I', 'C', 'K', 'P', 'T', '\n'};
#define BYTE_ORDER_MARK 0x01020304u

static uint64_t fnv1a(const unsigned char *p, size_t n)
{
  uint64_t h = 14695981039346656037ull;
  for (size_t i = 0; i < n; i++) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

uint64_t epi_checkpoint_checksum(const void *buf, size_t n)
{
  return n < 8 ? 0 : fnv1a(buf, n - 8);
}

static uint64_t be_u64(const unsigned char *p)
{
  uint64_t v = 0;
  for (int i = 0; i < 8; i++) v = (v << 8) | p[i];
  return v;
}

/* ---- writing: the run as a checkpoint_t, encoded by lcm-gen's code ------------------- */

/* The arrays a checkpoint_t holds that the run does not have in that shape. */
typedef struct {
  char *names[EPI_MAX_MOVES];
  double *vx, *vy, *cell_d[9];
  int8_t *vn;
  int32_t *vcell, *rv, *rn, *ocell;
  int16_t *cnv;
  double **ray;
} enc_arrays;

static void enc_arrays_free(enc_arrays *a)
{
  free(a->vx);
  free(a->vy);
  for (int i = 0; i < 9; i++) free(a->cell_d[i]);
  free(a->vn);
  free(a->vcell);
  free(a->rv);
  free(a->rn);
  free(a->ocell);
  free(a->cnv);
  free(a->ray);
}

/* The cached and parameter fields of epi_cell, in checkpoint_t's order (cell_J ..
 * cell_sum_l2); a field of epi_cell not listed here would not survive a checkpoint, which
 * test_checkpoint's comparison of the whole records catches. */
static double *cell_field(epi_cell *c, int i)
{
  double *f[9] = {&c->J, &c->K, &c->energy, &c->area, &c->perim, &c->ax, &c->ay,
                  &c->shared_len, &c->sum_l2};
  return f[i];
}

/* The whole file in memory (malloc'ed into *out, *n bytes); `what` names it in messages. */
static int encode(const epi_checkpoint *ck, const char *what, unsigned char **out, size_t *nout,
                  char *err, size_t errlen)
{
  const epi_mesh *m = ck->mesh;
  const size_t nc = m->nc, nv = m->nv;
  if (ck->sub && epi_substrate_ncells(ck->sub) != nc) {
    snprintf(err, errlen, "%s: substrate has %zu cells, the mesh %zu", what,
             epi_substrate_ncells(ck->sub), nc);
    return EPI_EINVAL;
  }
  if (nc > INT32_MAX / EPI_MAX_SIDES || m->nv_cap > INT32_MAX / EPI_MAX_VCELLS) {
    snprintf(err, errlen, "%s: a mesh of %zu cells and %zu vertices is too large for a "
             "checkpoint", what, nc, m->nv_cap);
    return EPI_EINVAL;
  }
  epi_checkpoint_t msg;
  memset(&msg, 0, sizeof msg);
  enc_arrays a;
  memset(&a, 0, sizeof a);
  msg.version = EPI_CHECKPOINT_VERSION;
  msg.run_id = (char *)ck->run_id;
  msg.config_yaml = ck->config_yaml;
  msg.cycle = ck->cycle;
  msg.revision = ck->revision;
  msg.seq_state = ck->seq_state;
  msg.seq_params = ck->seq_params;

  msg.nmoves = ck->mc_opts.nmoves;
  int64_t att[EPI_MAX_MOVES], inv[EPI_MAX_MOVES], acc[EPI_MAX_MOVES];
  double wt[EPI_MAX_MOVES];
  for (int k = 0; k < ck->mc_opts.nmoves; k++) {
    a.names[k] = (char *)ck->mc_opts.move[k]->name;
    wt[k] = ck->mc_opts.weight[k];
    att[k] = (int64_t)ck->stats.attempted[k];
    inv[k] = (int64_t)ck->stats.invalid[k];
    acc[k] = (int64_t)ck->stats.accepted[k];
  }
  msg.move_name = a.names;
  msg.move_weight = wt;
  msg.move_attempted = att;
  msg.move_invalid = inv;
  msg.move_accepted = acc;
  msg.t1 = (int64_t)ck->stats.t1;
  msg.restored = (int64_t)ck->stats.restored;
  msg.confined = ck->mc_opts.confined != 0;
  msg.confine_box[0] = ck->mc_opts.box_x0;
  msg.confine_box[1] = ck->mc_opts.box_y0;
  msg.confine_box[2] = ck->mc_opts.box_x1;
  msg.confine_box[3] = ck->mc_opts.box_y1;

  int32_t on[EPI_MAX_OVERRIDES];
  msg.n_overrides = ck->n_overrides;
  msg.override_n = on;
  for (int i = 0; i < ck->n_overrides; i++) msg.n_override_cells += on[i] = ck->override_n[i];
  a.ocell = malloc(((size_t)msg.n_override_cells + 1) * sizeof(int32_t));

  msg.box_kind = (int8_t)m->box.kind;
  msg.box_lx = m->box.lx;
  msg.box_ly = m->box.ly;
  msg.nv = (int32_t)nv;
  msg.nv_cap = (int32_t)m->nv_cap;
  a.vx = malloc((nv + 1) * sizeof(double));
  a.vy = malloc((nv + 1) * sizeof(double));
  a.vn = malloc(nv + 1);
  a.vcell = malloc((nv * EPI_MAX_VCELLS + 1) * sizeof(int32_t));
  msg.nc = (int32_t)nc;
  a.cnv = malloc((nc + 1) * sizeof(int16_t));
  a.rv = malloc((nc * EPI_MAX_SIDES + 1) * sizeof(int32_t));
  a.rn = malloc((nc * EPI_MAX_SIDES + 1) * sizeof(int32_t));
  int oom = !a.ocell || !a.vx || !a.vy || !a.vn || !a.vcell || !a.cnv || !a.rv || !a.rn;
  for (int i = 0; i < 9; i++) oom |= !(a.cell_d[i] = malloc((nc + 1) * sizeof(double)));
  if (ck->sub) oom |= !(a.ray = malloc((nc + 1) * sizeof *a.ray));
  unsigned char *buf = NULL;
  int len = 0;
  if (!oom) {
    int32_t q = 0;
    for (int i = 0; i < ck->n_overrides; i++)
      for (int k = 0; k < on[i]; k++) a.ocell[q++] = ck->override_cells[i][k];
    msg.override_cell = a.ocell;
    q = 0;
    for (size_t v = 0; v < nv; v++) {
      a.vx[v] = m->vxy[2 * v];
      a.vy[v] = m->vxy[2 * v + 1];
      a.vn[v] = (int8_t)m->vcells[v].n;
      for (int k = 0; k < m->vcells[v].n; k++) a.vcell[q++] = m->vcells[v].cell[k];
    }
    msg.n_vertex_cells = q;
    msg.vx = a.vx;
    msg.vy = a.vy;
    msg.vertex_ncells = a.vn;
    msg.vertex_cell = a.vcell;
    q = 0;
    for (size_t c = 0; c < nc; c++) {
      const epi_ring_slot *r = epi_mesh_ring(m, c);
      a.cnv[c] = m->cell[c].n;
      for (int k = 0; k < m->cell[c].n; k++, q++) a.rv[q] = r[k].v, a.rn[q] = r[k].nbr;
      for (int i = 0; i < 9; i++) a.cell_d[i][c] = *cell_field(&m->cell[c], i);
    }
    msg.cell_nv = a.cnv;
    msg.ring_len = q;
    msg.ring_vertex = a.rv;
    msg.ring_nbr = a.rn;
    msg.cell_J = a.cell_d[0];
    msg.cell_K = a.cell_d[1];
    msg.cell_energy = a.cell_d[2];
    msg.cell_area = a.cell_d[3];
    msg.cell_perimeter = a.cell_d[4];
    msg.cell_ax = a.cell_d[5];
    msg.cell_ay = a.cell_d[6];
    msg.cell_shared_len = a.cell_d[7];
    msg.cell_sum_l2 = a.cell_d[8];
    msg.lost_with = m->lost_with;
    if (m->bx) {
      msg.nb = (int32_t)nc;
      msg.basal_x = m->bx;
      msg.basal_y = m->by;
    }
    if (ck->sub) {
      msg.nsub = (int32_t)nc;
      msg.m = epi_substrate_m(ck->sub);
      for (size_t c = 0; c < nc; c++)
        a.ray[c] = (double *)epi_substrate_rays(ck->sub) + c * (size_t)msg.m;
      msg.ray = a.ray;
      msg.traction_x = (double *)epi_substrate_traction_x(ck->sub);
      msg.traction_y = (double *)epi_substrate_traction_y(ck->sub);
    }
    msg.rng_type = (char *)gsl_rng_name(ck->rng);
    msg.rng_size = (int32_t)gsl_rng_size(ck->rng);
    msg.rng_state = gsl_rng_state(ck->rng);
    const uint32_t mark = BYTE_ORDER_MARK;
    memcpy(msg.byte_order, &mark, 4);
    len = epi_checkpoint_t_encoded_size(&msg);
    if (len > 0 && (buf = malloc((size_t)len)) &&
        epi_checkpoint_t_encode(buf, 0, len, &msg) != len) {
      free(buf);
      buf = NULL;
    }
  }
  enc_arrays_free(&a);
  if (!buf) {
    snprintf(err, errlen, "%s: out of memory building the checkpoint", what);
    return EPI_ENOMEM;
  }
  /* the checksum is the last field: its 8 bytes, written over the zero encoded */
  uint64_t sum = epi_checkpoint_checksum(buf, (size_t)len);
  for (int i = 0; i < 8; i++) buf[len - 1 - i] = (unsigned char)(sum >> (8 * i));
  *out = buf;
  *nout = (size_t)len;
  return EPI_OK;
}

int epi_checkpoint_write(const char *path, const epi_checkpoint *ck, size_t *bytes, char *err,
                         size_t errlen)
{
  unsigned char *p;
  size_t n;
  int rc = encode(ck, path, &p, &n, err, errlen);
  if (rc) return rc;
  /* temporary file + rename: a crash or a full disk never leaves a half checkpoint */
  if (epi_safe_file_write_path(path, p, n, EPI_SAFE_REPLACE, err, errlen)) rc = EPI_EIO;
  else if (bytes) *bytes = n;
  free(p);
  return rc;
}

int epi_checkpoint_write_at(int dirfd, const char *dir, const char *name, int flags,
                            const epi_checkpoint *ck, size_t *bytes, char *err, size_t errlen)
{
  unsigned char *p;
  size_t n;
  if (epi_safe_name_check(name, err, errlen)) return EPI_EINVAL;
  int rc = encode(ck, name, &p, &n, err, errlen);
  if (rc) return rc;
  if (epi_safe_file_write_at(dirfd, dir, name, p, n, flags, err, errlen)) rc = EPI_EIO;
  else if (bytes) *bytes = n;
  free(p);
  return rc;
}

/* ---- reading ------------------------------------------------------------------------ */

static char *read_file(const char *path, size_t *n, char *err, size_t errlen)
{
  FILE *f = fopen(path, "rb");
  if (!f) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return NULL;
  }
  size_t cap = 1 << 16, len = 0;
  char *p = malloc(cap);
  while (p) {
    size_t r = fread(p + len, 1, cap - len, f);
    len += r;
    if (len < cap) break;
    char *q = realloc(p, cap *= 2);
    if (!q) {
      free(p);
      p = NULL;
    } else {
      p = q;
    }
  }
  int bad = ferror(f);
  fclose(f);
  if (!p || bad) {
    free(p);
    snprintf(err, errlen, "%s: %s", path, bad ? "read error" : "out of memory");
    return NULL;
  }
  *n = len;
  return p;
}

static const gsl_rng_type *rng_type_by_name(const char *name)
{
  for (const gsl_rng_type **t = gsl_rng_types_setup(); *t; t++)
    if (strcmp((*t)->name, name) == 0) return *t;
  return NULL;
}

static int fail(char *err, size_t errlen, const char *what, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static int fail(char *err, size_t errlen, const char *what, const char *fmt, ...)
{
  char msg[400];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  snprintf(err, errlen, "%s: %s", what, msg);
  return EPI_EINVAL;
}

#define FAIL(...) return fail(err, errlen, what, __VA_ARGS__)

/* The first of x[0..n) that is not finite, or -1. */
static long not_finite(const double *x, size_t n)
{
  for (size_t i = 0; i < n; i++)
    if (!isfinite(x[i])) return (long)i;
  return -1;
}

/* The decoded message's fields, checked against each other and the model's limits, into ck
 * (which then owns what it holds). */
static int unpack(const epi_checkpoint_t *msg, const char *what, epi_checkpoint *ck, char *err,
                  size_t errlen)
{
  if (msg->nc <= 0 || msg->nv < 0 || msg->nv > msg->nv_cap || msg->nc > INT32_MAX / EPI_MAX_SIDES)
    FAIL("nc %d, nv %d of capacity %d: out of range", msg->nc, msg->nv, msg->nv_cap);
  /* The vertex capacity is the one number that no array of the file backs (the mesh is
   * allocated for it): a tissue never has more than EPI_MAX_SIDES vertices per cell, and the
   * scenes allocate about 3 per cell (scene.c), so a larger capacity is a damaged file, not a
   * reason to allocate gigabytes. */
  if ((int64_t)msg->nv_cap > (int64_t)EPI_MAX_SIDES * msg->nc + 64)
    FAIL("vertex capacity %d for %d cells: out of range (at most %d per cell + 64)", msg->nv_cap,
         msg->nc, EPI_MAX_SIDES);
  if (msg->cycle < 0 || msg->seq_state < 0 || msg->seq_params < 0 || msg->revision < 0)
    FAIL("cycle %lld, revision %d, sequence numbers %lld, %lld: negative",
         (long long)msg->cycle, msg->revision, (long long)msg->seq_state,
         (long long)msg->seq_params);
  if (strlen(msg->run_id) >= sizeof ck->run_id) FAIL("run id of %zu bytes", strlen(msg->run_id));
  if (msg->box_kind < 0 || msg->box_kind > 2 || !isfinite(msg->box_lx) || !isfinite(msg->box_ly))
    FAIL("box kind %d (%g x %g): expected 0, 1 or 2 and finite sizes", msg->box_kind,
         msg->box_lx, msg->box_ly);
  const size_t nc = (size_t)msg->nc, nv = (size_t)msg->nv;
  ck->cycle = msg->cycle;
  ck->revision = msg->revision;
  ck->seq_state = msg->seq_state;
  ck->seq_params = msg->seq_params;
  snprintf(ck->run_id, sizeof ck->run_id, "%s", msg->run_id);
  if (!(ck->config_yaml = strdup(msg->config_yaml))) FAIL("out of memory");

  /* the moves by name: this program's registered moves, with the weights and counters of
   * those the file has (a move the file lacks keeps weight 1 and zero counts) */
  epi_mc_opts_set_defaults(&ck->mc_opts);
  if (msg->nmoves > EPI_MAX_MOVES) FAIL("%d moves, at most %d", msg->nmoves, EPI_MAX_MOVES);
  int seen[EPI_MAX_MOVES] = {0};
  for (int i = 0; i < msg->nmoves; i++) {
    const int k = epi_mc_opts_find_move(&ck->mc_opts, msg->move_name[i]);
    if (k < 0) FAIL("move '%s' is not one this program has", msg->move_name[i]);
    if (seen[k]++) FAIL("move '%s' stored twice", msg->move_name[i]);
    if (!isfinite(msg->move_weight[i]) || msg->move_weight[i] < 0)
      FAIL("move '%s': weight %g", msg->move_name[i], msg->move_weight[i]);
    ck->mc_opts.weight[k] = msg->move_weight[i];
    ck->stats.attempted[k] = (uint64_t)msg->move_attempted[i];
    ck->stats.invalid[k] = (uint64_t)msg->move_invalid[i];
    ck->stats.accepted[k] = (uint64_t)msg->move_accepted[i];
  }
  ck->stats.t1 = (uint64_t)msg->t1;
  ck->stats.restored = (uint64_t)msg->restored;
  ck->mc_opts.confined = msg->confined;
  if (not_finite(msg->confine_box, 4) >= 0) FAIL("confinement box not finite");
  ck->mc_opts.box_x0 = msg->confine_box[0];
  ck->mc_opts.box_y0 = msg->confine_box[1];
  ck->mc_opts.box_x1 = msg->confine_box[2];
  ck->mc_opts.box_y1 = msg->confine_box[3];

  if (msg->n_overrides < 0 || msg->n_overrides > EPI_MAX_OVERRIDES)
    FAIL("%d overrides, at most %d", msg->n_overrides, EPI_MAX_OVERRIDES);
  ck->n_overrides = msg->n_overrides;
  int32_t q = 0;
  for (int i = 0; i < msg->n_overrides; i++) {
    const int32_t n = msg->override_n[i];
    if (n < 0 || n > EPI_MAX_OVERRIDE_IDS || n > msg->n_override_cells - q)
      FAIL("override %d: %d cells (at most %d; %d listed in all)", i, n, EPI_MAX_OVERRIDE_IDS,
           msg->n_override_cells);
    ck->override_n[i] = n;
    for (int k = 0; k < n; k++, q++) {
      const int32_t c = msg->override_cell[q];
      if (c < 0 || (size_t)c >= nc) FAIL("override %d names cell %d", i, c);
      ck->override_cells[i][k] = c;
    }
  }
  if (q != msg->n_override_cells)
    FAIL("%d override cells listed, the counts add up to %d", msg->n_override_cells, q);

  epi_box box = {(epi_box_kind)msg->box_kind, msg->box_lx, msg->box_ly};
  epi_mesh *m = ck->mesh = epi_mesh_alloc(nc, (size_t)msg->nv_cap, box);
  if (!m) FAIL("out of memory for a mesh of %zu cells and %d vertices", nc, msg->nv_cap);
  m->nv = nv;
  q = 0;
  for (size_t v = 0; v < nv; v++) {
    if (!isfinite(msg->vx[v]) || !isfinite(msg->vy[v]))
      FAIL("vertex %zu at (%g, %g): not finite", v, msg->vx[v], msg->vy[v]);
    /* positions are kept wrapped into [0, l] in a periodic direction (epi_box_wrap: l
     * itself only by rounding), which the displacement's minimum-image shortcut relies on
     * (mc_displace.c) */
    if ((epi_box_wraps_x(&box) && !(msg->vx[v] >= 0.0 && msg->vx[v] <= box.lx)) ||
        (epi_box_wraps_y(&box) && !(msg->vy[v] >= 0.0 && msg->vy[v] <= box.ly)))
      FAIL("vertex %zu at (%g, %g): outside the %s box [0, %g] x [0, %g] (positions are stored "
           "wrapped into it)", v, msg->vx[v], msg->vy[v], epi_box_kind_name(box.kind), box.lx,
           box.ly);
    m->vxy[2 * v] = msg->vx[v];
    m->vxy[2 * v + 1] = msg->vy[v];
    const int n = msg->vertex_ncells[v];
    if (n < 0 || n > EPI_MAX_VCELLS || n > msg->n_vertex_cells - q)
      FAIL("vertex %zu has %d cells (at most %d; %d listed in all)", v, n, EPI_MAX_VCELLS,
           msg->n_vertex_cells);
    m->vcells[v].n = (uint8_t)n;
    for (int k = 0; k < n; k++, q++) {
      const int32_t c = msg->vertex_cell[q];
      if (c < 0 || (size_t)c >= nc) FAIL("vertex %zu names cell %d", v, c);
      m->vcells[v].cell[k] = c;
    }
  }
  if (q != msg->n_vertex_cells)
    FAIL("%d vertex cells listed, the counts add up to %d", msg->n_vertex_cells, q);

  static const char *const cell_what[9] = {
      "J", "K", "cached energy", "cached area", "cached perimeter", "cached centre x",
      "cached centre y", "cached shared length", "cached sum of squared lengths"};
  const double *cd[9] = {msg->cell_J, msg->cell_K, msg->cell_energy, msg->cell_area,
                         msg->cell_perimeter, msg->cell_ax, msg->cell_ay, msg->cell_shared_len,
                         msg->cell_sum_l2};
  q = 0;
  for (size_t c = 0; c < nc; c++) {
    const int n = msg->cell_nv[c];
    if (n < 3 || n > EPI_MAX_SIDES || n > msg->ring_len - q)
      FAIL("cell %zu: ring of %d vertices (3 to %d; %d listed in all)", c, n, EPI_MAX_SIDES,
           msg->ring_len);
    m->cell[c].n = (uint8_t)n;
    epi_ring_slot *r = epi_mesh_ring(m, c);
    for (int k = 0; k < n; k++, q++) {
      const int32_t v = msg->ring_vertex[q], nbr = msg->ring_nbr[q];
      if (v < 0 || (size_t)v >= nv || nbr < EPI_FREE || nbr >= (int32_t)nc)
        FAIL("cell %zu: ring slot %d names vertex %d and cell %d", c, k, v, nbr);
      r[k].v = v;
      r[k].nbr = nbr;
    }
    for (int i = 0; i < 9; i++) {
      if (!isfinite(cd[i][c])) FAIL("cell %zu: %s %g is not finite", c, cell_what[i], cd[i][c]);
      *cell_field(&m->cell[c], i) = cd[i][c];
    }
    if ((epi_box_wraps_x(&box) && !(m->cell[c].ax >= 0.0 && m->cell[c].ax <= box.lx)) ||
        (epi_box_wraps_y(&box) && !(m->cell[c].ay >= 0.0 && m->cell[c].ay <= box.ly)))
      FAIL("cell %zu: cached centre (%g, %g) outside the %s box [0, %g] x [0, %g] (stored "
           "wrapped into it, as positions)", c, m->cell[c].ax, m->cell[c].ay,
           epi_box_kind_name(box.kind), box.lx, box.ly);
    if (msg->lost_with[c] < -1 || msg->lost_with[c] >= (int32_t)nc)
      FAIL("cell %zu: T1 memory names cell %d", c, msg->lost_with[c]);
    m->lost_with[c] = msg->lost_with[c];
  }
  if (q != msg->ring_len) FAIL("%d ring slots listed, the rings add up to %d", msg->ring_len, q);

  if (msg->nb != 0 && msg->nb != msg->nc) FAIL("nb %d: expected 0 or nc %d", msg->nb, msg->nc);
  if (msg->nsub != 0 && (msg->nsub != msg->nc || msg->nb != msg->nc || msg->m < 3 || msg->m > 1024))
    FAIL("nsub %d with nb %d, m %d: expected 0, or nc %d with basal centres and m 3 to 1024",
         msg->nsub, msg->nb, msg->m, msg->nc);
  if (!msg->nsub && msg->m) FAIL("m %d without a substrate", msg->m);
  if (msg->nb) {
    if (epi_mesh_basal_alloc(m)) FAIL("out of memory");
    for (size_t c = 0; c < nc; c++) {
      if (!isfinite(msg->basal_x[c]) || !isfinite(msg->basal_y[c]))
        FAIL("basal centre of cell %zu at (%g, %g): not finite", c, msg->basal_x[c],
             msg->basal_y[c]);
      m->bx[c] = msg->basal_x[c];
      m->by[c] = msg->basal_y[c];
    }
  }
  /* The arrays are only trusted as a mesh once they pass the model's own check (the
   * checksum catches accidents, not a file written by a broken program). */
  char msgbuf[300];
  epi_mesh_slots_refresh(m); /* derived from the rings, not stored */
  if (epi_mesh_check(m, msgbuf, sizeof msgbuf)) FAIL("the stored mesh is invalid: %s", msgbuf);

  if (msg->nsub) {
    const size_t M = (size_t)msg->m;
    ck->sub = epi_substrate_alloc(nc, msg->m);
    ck->traction_x = malloc(nc * sizeof(double));
    ck->traction_y = malloc(nc * sizeof(double));
    if (!ck->sub || !ck->traction_x || !ck->traction_y) FAIL("out of memory");
    double *P = epi_substrate_rays_mut(ck->sub);
    for (size_t c = 0; c < nc; c++) {
      long j = not_finite(msg->ray[c], M);
      if (j >= 0) FAIL("protrusion ray %zu: %g is not finite", c * M + (size_t)j, msg->ray[c][j]);
      memcpy(P + c * M, msg->ray[c], M * sizeof(double));
    }
    long c = not_finite(msg->traction_x, nc);
    if (c < 0) c = not_finite(msg->traction_y, nc);
    if (c >= 0) FAIL("traction of cell %ld: not finite", c);
    memcpy(ck->traction_x, msg->traction_x, nc * sizeof(double));
    memcpy(ck->traction_y, msg->traction_y, nc * sizeof(double));
  }

  const uint32_t mark = BYTE_ORDER_MARK;
  if (memcmp(msg->byte_order, &mark, 4))
    FAIL("written on a machine of the other byte order (its generator state cannot be read here)");
  const gsl_rng_type *t = rng_type_by_name(msg->rng_type);
  if (!t) FAIL("unknown generator type '%s'", msg->rng_type);
  if (!(ck->rng = gsl_rng_alloc(t))) FAIL("out of memory");
  if ((size_t)msg->rng_size != gsl_rng_size(ck->rng))
    FAIL("generator '%s' state of %d bytes, this GSL uses %zu", msg->rng_type, msg->rng_size,
         gsl_rng_size(ck->rng));
  memcpy(gsl_rng_state(ck->rng), msg->rng_state, (size_t)msg->rng_size);
  return EPI_OK;
}

int epi_checkpoint_decode(const void *vbuf, size_t n, const char *what, epi_checkpoint *ck,
                          char *err, size_t errlen)
{
  const unsigned char *buf = vbuf;
  memset(ck, 0, sizeof *ck);
  if (n >= 8 && !memcmp(buf, LEGACY_MAGIC, 8)) {
    uint32_t ver = 0;
    if (n >= 12) memcpy(&ver, buf + 8, 4);
    FAIL("checkpoint version %u, this program reads version %d (epi.checkpoint_t): a "
         "checkpoint of the binary layout of earlier programs is not converted; finish that run "
         "with the program that wrote it, or start it again (docs/clients.md)", ver,
         EPI_CHECKPOINT_VERSION);
  }
  const uint64_t hash = (uint64_t)__epi_checkpoint_t_get_hash();
  if (n < 8 || be_u64(buf) != hash)
    FAIL("not an epi.checkpoint_t: the file does not start with its fingerprint 0x%016llx",
         (unsigned long long)hash);
  if (n < 12) FAIL("%zu bytes: truncated", n);
  const int32_t ver = (int32_t)((uint32_t)buf[8] << 24 | (uint32_t)buf[9] << 16 |
                                (uint32_t)buf[10] << 8 | buf[11]);
  if (ver != EPI_CHECKPOINT_VERSION)
    FAIL("checkpoint version %d, this program reads version %d", ver, EPI_CHECKPOINT_VERSION);
  /* the checksum before anything else is trusted; when it fails, the wire check says
   * whether the file was cut short or damaged inside */
  char why[200] = "";
  size_t used = 0;
  const int wire = epi_wire_measure(buf, n, (int64_t)hash, epi_wire_layout_checkpoint, &used,
                                    why, sizeof why);
  if (n < 20 || epi_checkpoint_checksum(buf, n) != be_u64(buf + n - 8)) {
    if (wire) FAIL("the file is truncated or its structure damaged (%s)", why);
    FAIL("checksum mismatch: the file is damaged");
  }
  if (wire) FAIL("not a valid epi.checkpoint_t encoding: %s", why);
  if (used != n) FAIL("%zu bytes after the checkpoint", n - used);
  epi_checkpoint_t msg;
  if (n > INT32_MAX || epi_checkpoint_t_decode(buf, 0, (int)n, &msg) != (int)n)
    FAIL("lcm-gen's decoder refused the checkpoint (out of memory?)");
  int rc = unpack(&msg, what, ck, err, errlen);
  epi_checkpoint_t_decode_cleanup(&msg);
  if (rc) epi_checkpoint_release(ck);
  return rc;
}

#undef FAIL

int epi_checkpoint_read(const char *path, epi_checkpoint *ck, char *err, size_t errlen)
{
  memset(ck, 0, sizeof *ck);
  size_t n;
  char *data = read_file(path, &n, err, errlen);
  if (!data) return EPI_EINVAL;
  int rc = epi_checkpoint_decode(data, n, path, ck, err, errlen);
  free(data);
  return rc;
}

void epi_checkpoint_release(epi_checkpoint *ck)
{
  free(ck->config_yaml);
  epi_mesh_free(ck->mesh);
  epi_substrate_free(ck->sub);
  free(ck->traction_x);
  free(ck->traction_y);
  if (ck->rng) gsl_rng_free(ck->rng);
  memset(ck, 0, sizeof *ck);
}
