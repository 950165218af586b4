/* checkpoint.c - writing and reading run checkpoints (see checkpoint.h). */
#include "checkpoint.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char MAGIC[8] = {'E', 'P', 'I', 'C', 'K', 'P', 'T', '\n'};
static const char END_MARK[4] = {'E', 'N', 'D', '\n'};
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

/* ---- writing: records into a growing buffer ------------------------------------------- */

typedef struct {
  unsigned char *p;
  size_t n, cap;
  int oom;
} wbuf;

static void put(wbuf *b, const void *data, size_t n)
{
  if (b->oom) return;
  if (b->n + n > b->cap) {
    size_t cap = b->cap ? b->cap : 1 << 16;
    while (cap < b->n + n) cap *= 2;
    unsigned char *q = realloc(b->p, cap);
    if (!q) {
      b->oom = 1;
      return;
    }
    b->p = q;
    b->cap = cap;
  }
  if (n) memcpy(b->p + b->n, data, n);
  b->n += n;
}

static void put_u32(wbuf *b, uint32_t v) { put(b, &v, sizeof v); }
static void put_u64(wbuf *b, uint64_t v) { put(b, &v, sizeof v); }

static void put_rec(wbuf *b, const char tag[4], const void *data, size_t n)
{
  put(b, tag, 4);
  put_u64(b, n);
  put(b, data, n);
}

/* The header record: counts and flags that size every array after it. */
typedef struct {
  int64_t cycle, seq_state, seq_params;
  int32_t revision, box_kind;
  uint64_t nc, nv, nv_cap;
  double lx, ly;
  int32_t has_basal, has_sub, m, n_overrides;
} head_rec;

typedef struct {
  double weight[EPI_NMOVES];
  int32_t confined;
  double box[4];
} mcop_rec;

int epi_checkpoint_write(const char *path, const epi_checkpoint *ck, size_t *bytes, char *err,
                         size_t errlen)
{
  const epi_mesh *m = ck->mesh;
  head_rec h;
  memset(&h, 0, sizeof h); /* padding bytes too: same state, same file */
  h.cycle = ck->cycle;
  h.seq_state = ck->seq_state;
  h.seq_params = ck->seq_params;
  h.revision = ck->revision;
  h.box_kind = (int32_t)m->box.kind;
  h.nc = m->nc;
  h.nv = m->nv;
  h.nv_cap = m->nv_cap;
  h.lx = m->box.lx;
  h.ly = m->box.ly;
  h.has_basal = m->bx != NULL;
  h.has_sub = ck->sub != NULL;
  h.m = ck->sub ? epi_substrate_m(ck->sub) : 0;
  h.n_overrides = ck->n_overrides;
  if (ck->sub && epi_substrate_ncells(ck->sub) != m->nc) {
    snprintf(err, errlen, "%s: substrate has %zu cells, the mesh %zu", path,
             epi_substrate_ncells(ck->sub), m->nc);
    return EPI_EINVAL;
  }

  wbuf b = {0};
  put(&b, MAGIC, sizeof MAGIC);
  put_u32(&b, EPI_CHECKPOINT_VERSION);
  put_u32(&b, BYTE_ORDER_MARK);
  put_rec(&b, "HEAD", &h, sizeof h);
  put_rec(&b, "CONF", ck->config_yaml, strlen(ck->config_yaml));
  put_rec(&b, "RUNI", ck->run_id, strlen(ck->run_id));
  uint64_t st[3 * EPI_NMOVES + 2];
  for (int k = 0; k < EPI_NMOVES; k++) {
    st[k] = ck->stats.attempted[k];
    st[EPI_NMOVES + k] = ck->stats.invalid[k];
    st[2 * EPI_NMOVES + k] = ck->stats.accepted[k];
  }
  st[3 * EPI_NMOVES] = ck->stats.t1;
  st[3 * EPI_NMOVES + 1] = ck->stats.restored;
  put_rec(&b, "STAT", st, sizeof st);
  mcop_rec mo;
  memset(&mo, 0, sizeof mo);
  memcpy(mo.weight, ck->mc_opts.weight, sizeof mo.weight);
  mo.confined = ck->mc_opts.confined;
  mo.box[0] = ck->mc_opts.box_x0;
  mo.box[1] = ck->mc_opts.box_y0;
  mo.box[2] = ck->mc_opts.box_x1;
  mo.box[3] = ck->mc_opts.box_y1;
  put_rec(&b, "MCOP", &mo, sizeof mo);
  /* overrides: n_overrides counts, then the cells */
  int32_t on[EPI_MAX_OVERRIDES] = {0};
  size_t ncells = 0;
  for (int i = 0; i < ck->n_overrides; i++) ncells += (size_t)(on[i] = ck->override_n[i]);
  put(&b, "OVRD", 4);
  put_u64(&b, sizeof on + ncells * sizeof(int32_t));
  put(&b, on, sizeof on);
  for (int i = 0; i < ck->n_overrides; i++)
    for (int q = 0; q < on[i]; q++) {
      int32_t c = ck->override_cells[i][q];
      put(&b, &c, sizeof c);
    }

  const size_t nc = m->nc, nv = m->nv;
  put_rec(&b, "VXY ", m->vxy, 2 * nv * sizeof *m->vxy);
  put_rec(&b, "VCLS", m->vcells, nv * sizeof *m->vcells);
  put_rec(&b, "CELL", m->cell, nc * sizeof *m->cell);
  put_rec(&b, "RING", m->ring, nc * EPI_MAX_SIDES * sizeof *m->ring);
  put_rec(&b, "LOST", m->lost_with, nc * sizeof *m->lost_with);
  if (h.has_basal) {
    put_rec(&b, "BX  ", m->bx, nc * sizeof(double));
    put_rec(&b, "BY  ", m->by, nc * sizeof(double));
  }
  if (h.has_sub) {
    put_rec(&b, "RAYS", epi_substrate_rays(ck->sub), nc * (size_t)h.m * sizeof(double));
    put_rec(&b, "TRX ", epi_substrate_traction_x(ck->sub), nc * sizeof(double));
    put_rec(&b, "TRY ", epi_substrate_traction_y(ck->sub), nc * sizeof(double));
  }
  const char *rname = gsl_rng_name(ck->rng);
  size_t rsize = gsl_rng_size(ck->rng);
  put(&b, "RNG ", 4);
  put_u64(&b, 4 + strlen(rname) + 8 + rsize);
  put_u32(&b, (uint32_t)strlen(rname));
  put(&b, rname, strlen(rname));
  put_u64(&b, rsize);
  put(&b, gsl_rng_state(ck->rng), rsize);
  put(&b, END_MARK, 4);
  uint64_t sum = b.oom ? 0 : fnv1a(b.p, b.n);
  put_u64(&b, sum);
  if (b.oom) {
    free(b.p);
    snprintf(err, errlen, "%s: out of memory building the checkpoint", path);
    return EPI_ENOMEM;
  }

  /* temporary file + rename: a crash mid-write never leaves a half checkpoint at path */
  size_t plen = strlen(path) + 32;
  char *tmp = malloc(plen);
  if (!tmp) {
    free(b.p);
    snprintf(err, errlen, "%s: out of memory", path);
    return EPI_ENOMEM;
  }
  snprintf(tmp, plen, "%s.tmp.%ld", path, (long)getpid());
  FILE *f = fopen(tmp, "wb");
  int rc = EPI_OK;
  if (!f) {
    snprintf(err, errlen, "%s: cannot create: %s", tmp, strerror(errno));
    rc = EPI_EINVAL;
  } else {
    size_t w = fwrite(b.p, 1, b.n, f);
    int close_rc = fclose(f);
    if (w != b.n || close_rc != 0) {
      snprintf(err, errlen, "%s: write failed: %s", tmp, strerror(errno));
      rc = EPI_EINVAL;
    } else if (rename(tmp, path) != 0) {
      snprintf(err, errlen, "%s: cannot rename to %s: %s", tmp, path, strerror(errno));
      rc = EPI_EINVAL;
    }
    if (rc) remove(tmp);
  }
  if (!rc && bytes) *bytes = b.n;
  free(tmp);
  free(b.p);
  return rc;
}

/* ---- reading ------------------------------------------------------------------------ */

typedef struct {
  const unsigned char *p;
  size_t n, pos;
  const char *path;
  char *err;
  size_t errlen;
} rbuf;

static int rfail(rbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int rfail(rbuf *b, const char *fmt, ...)
{
  char msg[400];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  snprintf(b->err, b->errlen, "%s: byte %zu: %s", b->path, b->pos, msg);
  return EPI_EINVAL;
}

/* The next record must be `tag` with exactly `len` bytes (len == SIZE_MAX: any); its data
 * is returned in *data and its length in *got. */
static int get_rec(rbuf *b, const char tag[4], size_t len, const unsigned char **data,
                   size_t *got)
{
  if (b->n - b->pos < 12) return rfail(b, "file ends where record '%.4s' should start", tag);
  if (memcmp(b->p + b->pos, tag, 4) != 0)
    return rfail(b, "expected record '%.4s', found '%.4s'", tag, (const char *)b->p + b->pos);
  uint64_t l;
  memcpy(&l, b->p + b->pos + 4, 8);
  if (l > b->n - b->pos - 12)
    return rfail(b, "record '%.4s' claims %llu bytes, %zu remain", tag, (unsigned long long)l,
                 b->n - b->pos - 12);
  if (len != SIZE_MAX && l != len)
    return rfail(b, "record '%.4s' has %llu bytes, expected %zu", tag, (unsigned long long)l,
                 len);
  *data = b->p + b->pos + 12;
  if (got) *got = (size_t)l;
  b->pos += 12 + (size_t)l;
  return EPI_OK;
}

static int get_array(rbuf *b, const char tag[4], void *dst, size_t len)
{
  const unsigned char *d = NULL;
  int rc = get_rec(b, tag, len, &d, NULL);
  if (!rc && len) memcpy(dst, d, len);
  return rc;
}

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

static int parse(rbuf *b, epi_checkpoint *ck)
{
  if (b->n < sizeof MAGIC + 8 || memcmp(b->p, MAGIC, sizeof MAGIC) != 0)
    return rfail(b, "not an epithelial-simulator checkpoint (bad magic)");
  uint32_t ver, bom;
  memcpy(&ver, b->p + 8, 4);
  memcpy(&bom, b->p + 12, 4);
  b->pos = 8;
  if (bom != BYTE_ORDER_MARK) return rfail(b, "written on a machine of the other byte order");
  if (ver != EPI_CHECKPOINT_VERSION)
    return rfail(b, "checkpoint version %u, this program reads version %d", ver,
                 EPI_CHECKPOINT_VERSION);
  /* checksum before anything else is trusted */
  if (b->n < 16 + 12) return rfail(b, "file too short");
  size_t end = b->n - 12;
  uint64_t sum;
  memcpy(&sum, b->p + end + 4, 8);
  if (memcmp(b->p + end, END_MARK, 4) != 0) {
    b->pos = end;
    return rfail(b, "no end mark: the file is truncated");
  }
  if (fnv1a(b->p, end + 4) != sum) {
    b->pos = end;
    return rfail(b, "checksum mismatch: the file is damaged");
  }
  b->pos = 16;
  b->n = end; /* records stop at the end mark */

  head_rec h;
  int rc = get_array(b, "HEAD", &h, sizeof h);
  if (rc) return rc;
  if (h.nc == 0 || h.nv > h.nv_cap || h.nv_cap > (1ull << 40) || h.nc > (1ull << 40) ||
      h.n_overrides < 0 || h.n_overrides > EPI_MAX_OVERRIDES ||
      (h.has_sub && (h.m < 3 || h.m > 1024 || !h.has_basal)) || h.box_kind < 0 || h.box_kind > 2)
    return rfail(b, "header out of range (nc %llu, nv %llu of %llu, overrides %d, m %d)",
                 (unsigned long long)h.nc, (unsigned long long)h.nv,
                 (unsigned long long)h.nv_cap, h.n_overrides, h.m);
  ck->cycle = h.cycle;
  ck->revision = h.revision;
  ck->seq_state = h.seq_state;
  ck->seq_params = h.seq_params;
  ck->n_overrides = h.n_overrides;

  const unsigned char *d;
  size_t len;
  if ((rc = get_rec(b, "CONF", SIZE_MAX, &d, &len))) return rc;
  if (!(ck->config_yaml = malloc(len + 1))) return rfail(b, "out of memory");
  memcpy(ck->config_yaml, d, len);
  ck->config_yaml[len] = 0;
  if ((rc = get_rec(b, "RUNI", SIZE_MAX, &d, &len))) return rc;
  if (len >= sizeof ck->run_id) return rfail(b, "run id of %zu bytes", len);
  memcpy(ck->run_id, d, len);
  ck->run_id[len] = 0;

  uint64_t st[3 * EPI_NMOVES + 2];
  if ((rc = get_array(b, "STAT", st, sizeof st))) return rc;
  for (int k = 0; k < EPI_NMOVES; k++) {
    ck->stats.attempted[k] = st[k];
    ck->stats.invalid[k] = st[EPI_NMOVES + k];
    ck->stats.accepted[k] = st[2 * EPI_NMOVES + k];
  }
  ck->stats.t1 = st[3 * EPI_NMOVES];
  ck->stats.restored = st[3 * EPI_NMOVES + 1];
  mcop_rec mo;
  if ((rc = get_array(b, "MCOP", &mo, sizeof mo))) return rc;
  memcpy(ck->mc_opts.weight, mo.weight, sizeof mo.weight);
  ck->mc_opts.confined = mo.confined;
  ck->mc_opts.box_x0 = mo.box[0];
  ck->mc_opts.box_y0 = mo.box[1];
  ck->mc_opts.box_x1 = mo.box[2];
  ck->mc_opts.box_y1 = mo.box[3];

  size_t ovr_at = b->pos;
  if ((rc = get_rec(b, "OVRD", SIZE_MAX, &d, &len))) return rc;
  int32_t on[EPI_MAX_OVERRIDES];
  if (len < sizeof on) return rfail(b, "override record too short");
  memcpy(on, d, sizeof on);
  size_t want = sizeof on;
  for (int i = 0; i < EPI_MAX_OVERRIDES; i++) {
    if (on[i] < 0 || on[i] > EPI_MAX_OVERRIDE_IDS) return rfail(b, "override %d: %d cells", i, on[i]);
    want += (size_t)on[i] * sizeof(int32_t);
  }
  if (len != want) {
    b->pos = ovr_at;
    return rfail(b, "override record has %zu bytes, its counts need %zu", len, want);
  }
  const unsigned char *q = d + sizeof on;
  for (int i = 0; i < EPI_MAX_OVERRIDES; i++) {
    ck->override_n[i] = on[i];
    for (int k = 0; k < on[i]; k++, q += 4) {
      int32_t c;
      memcpy(&c, q, 4);
      if (c < 0 || (uint64_t)c >= h.nc) return rfail(b, "override %d names cell %d", i, c);
      ck->override_cells[i][k] = c;
    }
  }

  epi_box box = {(epi_box_kind)h.box_kind, h.lx, h.ly};
  const size_t nc = (size_t)h.nc, nv = (size_t)h.nv;
  epi_mesh *m = ck->mesh = epi_mesh_alloc(nc, (size_t)h.nv_cap, box);
  if (!m) return rfail(b, "out of memory for a mesh of %zu cells", nc);
  m->nv = nv;
  if ((rc = get_array(b, "VXY ", m->vxy, 2 * nv * sizeof *m->vxy)) ||
      (rc = get_array(b, "VCLS", m->vcells, nv * sizeof *m->vcells)) ||
      (rc = get_array(b, "CELL", m->cell, nc * sizeof *m->cell)) ||
      (rc = get_array(b, "RING", m->ring, nc * EPI_MAX_SIDES * sizeof *m->ring)) ||
      (rc = get_array(b, "LOST", m->lost_with, nc * sizeof *m->lost_with)))
    return rc;
  for (size_t c = 0; c < nc; c++)
    if (m->lost_with[c] < -1 || m->lost_with[c] >= (int32_t)nc)
      return rfail(b, "cell %zu: T1 memory names cell %d", c, m->lost_with[c]);
  if (h.has_basal) {
    if (epi_mesh_basal_alloc(m)) return rfail(b, "out of memory");
    if ((rc = get_array(b, "BX  ", m->bx, nc * sizeof(double))) ||
        (rc = get_array(b, "BY  ", m->by, nc * sizeof(double))))
      return rc;
  }
  /* The arrays are only trusted as a mesh once they pass the model's own check (the
   * checksum catches accidents, not a file written by a broken program). */
  for (size_t v = 0; v < nv; v++) {
    const epi_vertex_cells *vc = &m->vcells[v];
    if (vc->n > EPI_MAX_VCELLS)
      return rfail(b, "vertex %zu has %d cells (at most %d)", v, vc->n, EPI_MAX_VCELLS);
    for (int k = 0; k < vc->n; k++)
      if (vc->cell[k] < 0 || (size_t)vc->cell[k] >= nc)
        return rfail(b, "vertex %zu names cell %d", v, vc->cell[k]);
  }
  char msg[300];
  if (epi_mesh_check(m, msg, sizeof msg)) return rfail(b, "the stored mesh is invalid: %s", msg);

  if (h.has_sub) {
    ck->sub = epi_substrate_alloc(nc, h.m);
    ck->traction_x = malloc(nc * sizeof(double));
    ck->traction_y = malloc(nc * sizeof(double));
    if (!ck->sub || !ck->traction_x || !ck->traction_y) return rfail(b, "out of memory");
    if ((rc = get_array(b, "RAYS", epi_substrate_rays_mut(ck->sub),
                        nc * (size_t)h.m * sizeof(double))) ||
        (rc = get_array(b, "TRX ", ck->traction_x, nc * sizeof(double))) ||
        (rc = get_array(b, "TRY ", ck->traction_y, nc * sizeof(double))))
      return rc;
  }

  if ((rc = get_rec(b, "RNG ", SIZE_MAX, &d, &len))) return rc;
  uint32_t nl;
  uint64_t rsize;
  if (len < 12) return rfail(b, "generator record too short");
  memcpy(&nl, d, 4);
  if (nl > 64 || len < 4 + (size_t)nl + 8) return rfail(b, "generator name of %u bytes", nl);
  char name[65];
  memcpy(name, d + 4, nl);
  name[nl] = 0;
  memcpy(&rsize, d + 4 + nl, 8);
  const gsl_rng_type *t = rng_type_by_name(name);
  if (!t) return rfail(b, "unknown generator type '%s'", name);
  if (!(ck->rng = gsl_rng_alloc(t))) return rfail(b, "out of memory");
  if (rsize != gsl_rng_size(ck->rng) || len != 4 + (size_t)nl + 8 + rsize)
    return rfail(b, "generator '%s' state of %llu bytes, this GSL uses %zu", name,
                 (unsigned long long)rsize, gsl_rng_size(ck->rng));
  memcpy(gsl_rng_state(ck->rng), d + 4 + nl + 8, rsize);
  if (b->pos != b->n) return rfail(b, "%zu unexpected bytes before the end mark", b->n - b->pos);
  return EPI_OK;
}

int epi_checkpoint_read(const char *path, epi_checkpoint *ck, char *err, size_t errlen)
{
  memset(ck, 0, sizeof *ck);
  size_t n;
  char *data = read_file(path, &n, err, errlen);
  if (!data) return EPI_EINVAL;
  rbuf b = {(const unsigned char *)data, n, 0, path, err, errlen};
  int rc = parse(&b, ck);
  free(data);
  if (rc) epi_checkpoint_release(ck);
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
