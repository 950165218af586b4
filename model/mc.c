/* mc.c - the Metropolis driver: choose a vertex and a move, evaluate, accept, apply. */
/* GSL's own inline gsl_rng_uniform and gsl_rng_uniform_int (the same generator calls, one
 * function call fewer per draw; an attempt draws 4-5 numbers). */
#define HAVE_INLINE 1
#include "mc.h"

#include <math.h>
#include <string.h>

#include "mc_displace.h"
#include "mc_internal.h"

/* The registered moves (EPI_MOVES, mc.h), in the order of their indices. */
#define MOVE_ADDRESS(name, NAME) &epi_move_##name,
static const epi_move_type *const registered[] = {EPI_MOVES(MOVE_ADDRESS)};
#undef MOVE_ADDRESS
_Static_assert(sizeof registered / sizeof registered[0] == EPI_NMOVES, "EPI_NMOVES: the registry");
_Static_assert(EPI_NMOVES <= EPI_MAX_MOVES, "raise EPI_MAX_MOVES");

static const char *const order_names[] = {"uniform", "blocked"};

const char *epi_mc_order_name(epi_mc_order k)
{
  return (k == EPI_MC_ORDER_UNIFORM || k == EPI_MC_ORDER_BLOCKED) ? order_names[k] : "?";
}

const char *epi_move_name(epi_move_kind k)
{
  return (k >= 0 && k < EPI_NMOVES) ? registered[k]->name : "?";
}

void epi_mc_opts_set_defaults(epi_mc_opts *o)
{
  memset(o, 0, sizeof *o);
  o->nmoves = EPI_NMOVES;
  for (int k = 0; k < EPI_NMOVES; k++) {
    o->move[k] = registered[k];
    o->weight[k] = 1.0;
  }
  o->confined = 0;
  o->box_x0 = o->box_y0 = o->box_x1 = o->box_y1 = 0.0;
  o->order = EPI_MC_ORDER_UNIFORM;
  o->block_size = EPI_MC_BLOCK_DEFAULT;
}

int epi_mc_opts_add_move(epi_mc_opts *o, const epi_move_type *t, double weight)
{
  if (o->nmoves >= EPI_MAX_MOVES || t->n_ahead > EPI_MOVE_MAX_AHEAD) return -1;
  o->move[o->nmoves] = t;
  o->weight[o->nmoves] = weight;
  return o->nmoves++;
}

int epi_mc_opts_find_move(const epi_mc_opts *o, const char *name)
{
  for (int k = 0; k < o->nmoves; k++)
    if (!strcmp(o->move[k]->name, name)) return k;
  return -1;
}

int epi_mc_propose(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                   epi_move_kind kind, int32_t v, gsl_rng *rng, epi_proposal *prop)
{
  if ((int)kind < 0 || (int)kind >= o->nmoves) return EPI_EINVAL;
  const epi_move_type *t = o->move[kind];
  double u[EPI_MOVE_MAX_AHEAD];
  for (int i = 0; i < t->n_ahead; i++) u[i] = gsl_rng_uniform(rng);
  return t->propose(m, p, o, v, u, rng, prop);
}

void epi_mc_apply(epi_mesh *m, const epi_proposal *prop) { epi_mc_apply_counted(m, prop, NULL); }

void epi_mc_apply_counted(epi_mesh *m, const epi_proposal *prop, epi_mc_stats *st)
{
  if (prop->type == &epi_move_split || prop->type == &epi_move_collapse)
    epi_mc_t1_account(m, prop, st);
  prop->type->apply(m, prop);
}

/* What an attempt is made of, drawn before it is made (the MC cycle draws it ahead): the
 * vertex, the move (index in the table) and the uniforms its type wants ahead (a junction
 * removal: the one that picks the edge). */
typedef struct {
  int32_t v;
  int kind;
  double u[EPI_MOVE_MAX_AHEAD];
  const epi_move_hint *hint; /* what the move's other_end kept of v, valid, or NULL (mc.c) */
} attempt_draw;

/* The sum of the table's weights, in the order draw_attempt has always summed them. */
static double weight_sum(const epi_mc_opts *o)
{
  double wsum = 0.0;
  for (int k = 0; k < o->nmoves; k++) wsum += o->weight[k];
  return wsum;
}

/* wsum: weight_sum(o).  Inline: the cycle draws once per attempt (the call and its
 * returned struct were ~45 of ~1800 instructions of a displacement). */
static inline __attribute__((always_inline)) attempt_draw draw_attempt(int32_t v, const epi_mc_opts *o, double wsum, gsl_rng *rng)
{
  attempt_draw d;
  d.v = v;
  d.hint = NULL;
  const double u = gsl_rng_uniform(rng) * wsum;
  /* the first move whose cumulative weight exceeds u (the last if rounding leaves none) */
  double acc = 0.0;
  d.kind = o->nmoves - 1;
  for (int k = 0; k + 1 < o->nmoves; k++) {
    acc += o->weight[k];
    if (u < acc) {
      d.kind = k;
      break;
    }
  }
  for (int i = 0; i < o->move[d.kind]->n_ahead; i++) d.u[i] = gsl_rng_uniform(rng);
  return d;
}

/* One attempt: propose, accept by Metropolis, apply.  A displacement (the move of most
 * attempts) is proposed and applied by its inline parts (model/mc_displace.h), the code its
 * move type's hooks run, without the calls through them. */
static inline __attribute__((always_inline)) int
attempt(epi_mesh *m, const epi_params *p, const epi_mc_opts *o, gsl_rng *rng, epi_mc_stats *st,
        const attempt_draw *d)
{
  st->attempted[d->kind]++;
  const epi_move_type *t = o->move[d->kind];
  const int displace = t == &epi_move_displace;
  epi_proposal prop;
  int rc;
  if (displace) {
    double nx, ny;
    epi_displace_draw(m, p, d->v, rng, &nx, &ny);
    rc = epi_displace_eval(m, p, o, d->v, nx, ny, &prop);
  } else if (d->hint && t->propose_hinted) {
    rc = t->propose_hinted(m, p, o, d->v, d->u, d->hint, rng, &prop);
  } else {
    rc = t->propose(m, p, o, d->v, d->u, rng, &prop);
  }
  if (rc != EPI_OK) {
    st->invalid[d->kind]++;
    return 0;
  }
  /* -(dE / chi) is -dE / chi: the argument exp has always had */
  if (prop.dE > 0.0) {
    if (!(p->chi > 0.0) || epi_metropolis_rejects(gsl_rng_uniform(rng), prop.dE / p->chi))
      return 0;
  }
  if (displace) epi_displace_apply(m, &prop);
  else epi_mc_apply_counted(m, &prop, st);
  st->accepted[d->kind]++;
  return 1;
}

int epi_mc_attempt(epi_mesh *m, const epi_params *p, const epi_mc_opts *o, gsl_rng *rng,
                   epi_mc_stats *st)
{
  if (m->nv == 0) return 0;
  const attempt_draw d =
      draw_attempt((int32_t)gsl_rng_uniform_int(rng, m->nv), o, weight_sum(o), rng);
  return attempt(m, p, o, rng, st, &d);
}

/* Software prefetch.  Every helper below is always_inline: GCC 12 (-O3) deletes
 * __builtin_prefetch where it sees no other effect: the calls of a prefetching helper that
 * it does not inline (at 3a3de8c those of prefetch_cells and of the displacement's prefetch
 * went, and the displacement's hook compiled to a bare `ret`), and a loop of prefetches
 * only (below).  Check the count of prefetcht0 in `objdump -d` after changing these
 * (docs/performance.md, "Branch s9-drv").
 * In a tissue larger than the caches every attempt waits for a chain of dependent memory
 * reads: the vertex's cell list -> its cells and rings -> the ring
 * vertices, and for a junction removal also the other end's cell list -> its cells ->
 * their ring vertices.  The cycle therefore draws each attempt (vertex, move kind, edge)
 * five attempts ahead and walks the chain one link per attempt (bench/bench_mc,
 * docs/performance.md). */
static inline __attribute__((always_inline)) void
prefetch_vertex(const epi_mesh *m, int32_t v)
{
  __builtin_prefetch(&m->vxy[2 * v]);
  __builtin_prefetch(&m->vcells[v]);
}

/* ncell: v's cell count where the caller knows it as a constant (0: read it). */
static inline __attribute__((always_inline)) void
prefetch_cells_n(const epi_mesh *m, int32_t v, int ncell)
{
  const epi_vertex_cells *vc = &m->vcells[v];
  const int nc = ncell ? ncell : vc->n;
  for (int q = 0; q < nc; q++) {
    const int32_t c = vc->cell[q];
    __builtin_prefetch(&m->cell[c]);
    __builtin_prefetch(epi_mesh_ring(m, (size_t)c)); /* slots 0..7: a ring of up to 8 sides */
  }
}

/* The loop unrolled at a vertex of 3 cells (nearly every one). */
static inline __attribute__((always_inline)) void
prefetch_cells(const epi_mesh *m, int32_t v)
{
  if (m->vcells[v].n == 3) prefetch_cells_n(m, v, 3);
  else prefetch_cells_n(m, v, 0);
}

/* No stage prefetches the ring vertices of a move without a prefetch_positions hook (the
 * split, the removal: v's, and the removal's other end w's).  The loop that did so
 * (prefetch_ring_vertices: every ring vertex of every cell around the vertex) was never
 * executed: GCC 12 deleted it from the pipeline (a loop of prefetches only), so every
 * figure of the move mix before 2026-12-15 22:30 UTC is without it; made to run again, it
 * cost ~107 instructions per mix attempt and 7.8% of the mix's CPU time at 9216 cells
 * (docs/performance.md, "Branch s9-drv"); at 10^5 cells it gained 0-5% of the mix. */

/* The second line of the cell records around v (shared_len, sum_l2: epi_cell), which a
 * junction removal's evaluation reads in each of its cells and prefetch_cells leaves out
 * (with the first line there it made displacements slower: mc_displace.c). */
static inline __attribute__((always_inline)) void
prefetch_cells_second_line(const epi_mesh *m, int32_t v)
{
  const epi_vertex_cells *vc = &m->vcells[v];
  for (int q = 0; q < vc->n; q++) __builtin_prefetch((const char *)&m->cell[vc->cell[q]] + 64);
}

#define EPI_MC_AHEAD 5

/* The pipeline's slots form a ring: attempt k + q is in slot (k + q) mod EPI_MC_AHEAD, read
 * from this table (i0 + q for q < EPI_MC_AHEAD) instead of a division.  Both cycles below
 * write their stages as k + 1 .. k + 5. */
_Static_assert(EPI_MC_AHEAD == 5, "the pipelines' stages are k + 1 .. k + 5");
static const uint8_t mod5[2 * EPI_MC_AHEAD] = {0, 1, 2, 3, 4, 0, 1, 2, 3, 4};

/* A drawn attempt on its way through the prefetch stages; w: a removal's other end as
 * seen when the vertex's rings arrived (the attempt picks the edge again, from what
 * other_end kept then if the topology has not changed since: move_hints). */
typedef struct {
  attempt_draw d;
  int32_t w;
  int skip; /* nothing beyond the vertex record is needed (a split refused by its count) */
} pipeline_slot;

/* What other_end kept of each slot's attempt, and the mesh's topo_version then (beside the
 * slots, which stay 32 bytes) */
typedef struct {
  epi_move_hint hint[EPI_MC_AHEAD];
  uint64_t topo[EPI_MC_AHEAD];
} move_hints;

/* Where the vertices of a cycle's attempts come from (epi_mc_order).  blocked: the j-th
 * block visited is (a j + c) mod nblocks, with c and a (coprime to nblocks) drawn once per
 * cycle: a random order of the blocks without storing one (any order that does not look at
 * the state keeps the Boltzmann distribution, docs/model.md). */
typedef struct {
  epi_mc_order order;
  size_t block_size, nblocks;
  size_t a, c;        /* blocked: the order of the blocks */
  size_t visited;     /* blocks entered so far */
  size_t cur, lo;     /* the current block and its first id */
  size_t left;        /* attempts left in it */
} vertex_source;

static size_t gcd(size_t x, size_t y)
{
  while (y) {
    size_t t = x % y;
    x = y;
    y = t;
  }
  return x;
}

static void vertex_source_init(vertex_source *s, const epi_mesh *m, const epi_mc_opts *o,
                               gsl_rng *rng)
{
  memset(s, 0, sizeof *s);
  s->order = o->order;
  if (s->order != EPI_MC_ORDER_BLOCKED) return;
  s->block_size = o->block_size ? o->block_size : 1;
  s->nblocks = (m->nv + s->block_size - 1) / s->block_size;
  s->a = 1;
  if (s->nblocks > 1) { /* one block draws nothing: it is then the uniform order exactly */
    s->c = gsl_rng_uniform_int(rng, s->nblocks);
    do s->a = gsl_rng_uniform_int(rng, s->nblocks);
    while (gcd(s->a, s->nblocks) != 1);
  }
}

/* One past the last id of block b now: the last block also takes the ids splits append. */
static size_t block_end(const vertex_source *s, size_t b, size_t nv)
{
  size_t hi = (b + 1 == s->nblocks) ? nv : (b + 1) * s->block_size;
  return hi < nv ? hi : nv;
}

/* The next attempt's vertex.  blocked: uniform among the ids of the current block that
 * exist now; as many attempts per block as it had vertices when it was entered; a block
 * that removals emptied is passed over (block 0 never is: ids are dense from 0). */
static inline __attribute__((always_inline)) int32_t
vertex_source_next(vertex_source *s, const epi_mesh *m, gsl_rng *rng)
{
  if (s->order != EPI_MC_ORDER_BLOCKED) return (int32_t)gsl_rng_uniform_int(rng, m->nv);
  for (;;) {
    if (s->left > 0) {
      const size_t hi = block_end(s, s->cur, m->nv);
      if (s->lo < hi) {
        s->left--;
        return (int32_t)(s->lo + gsl_rng_uniform_int(rng, hi - s->lo));
      }
    }
    /* past the last block (the draws ahead run over the end of the cycle) the order repeats */
    s->cur = (s->a * (s->visited++ % s->nblocks) + s->c) % s->nblocks;
    s->lo = s->cur * s->block_size;
    const size_t hi = block_end(s, s->cur, m->nv);
    s->left = s->lo < hi ? hi - s->lo : 0;
  }
}

/* 1 when no move that the draw can pick (weight > 0) has a skip or an other_end hook: then
 * the pipeline's stages k + 2 and k + 1 and its skip tests have nothing to do (cycle_plain). */
static int table_is_plain(const epi_mc_opts *o)
{
  for (int k = 0; k < o->nmoves; k++)
    if (o->weight[k] > 0.0 && (o->move[k]->skip || o->move[k]->other_end)) return 0;
  return 1;
}

/* The positions the move of attempt d reads (stage k + 3 of the pipeline). */
static inline __attribute__((always_inline)) void prefetch_positions(const epi_mesh *m, const epi_move_type *t, int32_t v)
{
  if (t == &epi_move_displace) epi_displace_prefetch(m, v);
  else if (t->prefetch_positions) t->prefetch_positions(m, v);
}

/* epi_mc_cycle for a table_is_plain table (displacements only, or a caller's moves without
 * those hooks): the same draws in the same order, the same attempts and the same prefetches
 * as the general pipeline below, without its stages for a second vertex.  skip and
 * other_end are prefetch hints only, so a move of weight 0 that the draw's rounding might
 * still pick (the table's last) is made exactly as there, only not prefetched.
 * test_mc_moves compares the two pipelines' trajectories. */
static void cycle_plain(epi_mesh *m, const epi_params *p, const epi_mc_opts *o, gsl_rng *rng,
                        epi_mc_stats *st)
{
  const size_t n = m->nv;
  const double wsum = weight_sum(o);
  vertex_source src;
  vertex_source_init(&src, m, o, rng);
  attempt_draw ahead[EPI_MC_AHEAD];
  for (int t = 0; t < EPI_MC_AHEAD; t++) {
    ahead[t] = draw_attempt(vertex_source_next(&src, m, rng), o, wsum, rng);
    prefetch_vertex(m, ahead[t].v);
  }
  int i0 = 0; /* slot of attempt k */
  for (size_t k = 0; k < n; k++) {
    attempt_draw d = ahead[i0];
    attempt_draw *s = &ahead[i0]; /* k + 5 */
    *s = draw_attempt(vertex_source_next(&src, m, rng), o, wsum, rng);
    prefetch_vertex(m, s->v);
    s = &ahead[mod5[i0 + 4]]; /* k + 4 */
    if ((size_t)s->v < m->nv) prefetch_cells(m, s->v);
    s = &ahead[mod5[i0 + 3]]; /* k + 3 */
    if ((size_t)s->v < m->nv) prefetch_positions(m, o->move[s->kind], s->v);
    while ((size_t)d.v >= m->nv) d.v = (int32_t)gsl_rng_uniform_int(rng, m->nv);
    attempt(m, p, o, rng, st, &d);
    i0 = mod5[i0 + 1];
  }
}

void epi_mc_cycle(epi_mesh *m, const epi_params *p, const epi_mc_opts *o, gsl_rng *rng,
                  epi_mc_stats *st)
{
  const size_t n = m->nv;
  if (n == 0) return;
  if (table_is_plain(o)) {
    cycle_plain(m, p, o, rng, st);
    return;
  }
  /* Attempts are drawn EPI_MC_AHEAD attempts ahead, each vertex (uniform: among all the
   * vertices there are when it is drawn; blocked: among those of the current block) by
   * vertex_source_next; one whose id no longer exists (removed by a junction removal in
   * between) is drawn again uniformly.  ahead[] is a ring: attempt k + q is in slot
   * (k + q) mod EPI_MC_AHEAD, and slot k mod EPI_MC_AHEAD takes attempt k + EPI_MC_AHEAD
   * once attempt k is out of it. */
  const double wsum = weight_sum(o);
  vertex_source src;
  vertex_source_init(&src, m, o, rng);
  pipeline_slot ahead[EPI_MC_AHEAD];
  move_hints kept;
  for (int t = 0; t < EPI_MC_AHEAD; t++) {
    ahead[t].d = draw_attempt(vertex_source_next(&src, m, rng), o, wsum, rng);
    ahead[t].w = -1;
    ahead[t].skip = 0;
    prefetch_vertex(m, ahead[t].d.v);
  }
  int i0 = 0; /* slot of attempt k */
  for (size_t k = 0; k < n; k++) {
    const int i1 = mod5[i0 + 1], i2 = mod5[i0 + 2], i3 = mod5[i0 + 3], i4 = mod5[i0 + 4];
    attempt_draw d = ahead[i0].d;
    /* the hint is of the mesh before attempts k - 3 .. k - 1: still this mesh's if none of
     * them changed its topology (epi_mesh.topo_version); kept[i0] stays until stage k + 3
     * takes the slot again */
    if (ahead[i0].w >= 0 && kept.topo[i0] == m->topo_version) d.hint = &kept.hint[i0];
    pipeline_slot *s = &ahead[i0];                              /* k + 5 */
    s->d = draw_attempt(vertex_source_next(&src, m, rng), o, wsum, rng);
    s->w = -1;
    s->skip = 0;
    prefetch_vertex(m, s->d.v);
    s = &ahead[i4];                                             /* k + 4 */
    if ((size_t)s->d.v < m->nv) {
      /* most splits are refused from the cell count alone: their cells are not needed */
      const epi_move_type *t = o->move[s->d.kind];
      s->skip = t->skip && t->skip(m, s->d.v);
      if (!s->skip) prefetch_cells(m, s->d.v);
    }
    s = &ahead[i3];                                             /* k + 3 */
    if ((size_t)s->d.v < m->nv && !s->skip) {
      const epi_move_type *t = o->move[s->d.kind];
      prefetch_positions(m, t, s->d.v);
      if (t->other_end) {
        s->w = t->other_end(m, s->d.v, s->d.u, &kept.hint[i3]);
        kept.topo[i3] = m->topo_version;
        if (s->w >= 0) {
          prefetch_vertex(m, s->w);
          prefetch_cells_second_line(m, s->d.v);
        }
      }
    }
    s = &ahead[i2];                                             /* k + 2 */
    if (s->w >= 0 && (size_t)s->w < m->nv) prefetch_cells(m, s->w);
    s = &ahead[i1];                                             /* k + 1 */
    if (s->w >= 0 && (size_t)s->w < m->nv) prefetch_cells_second_line(m, s->w);
    while ((size_t)d.v >= m->nv) {
      d.v = (int32_t)gsl_rng_uniform_int(rng, m->nv);
      d.hint = NULL;
    }
    attempt(m, p, o, rng, st, &d);
    i0 = i1;
  }
}
