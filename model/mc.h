/* mc.h - the Metropolis Monte Carlo of the apical layer (MODEL.md).
 *
 * One attempt: pick a vertex uniformly, then one of the moves of the table (epi_mc_opts:
 * by default the three registered ones, model/mc.c, with equal weights):
 * displacement (uniform distance in [0, dr], uniform direction), junction formation (split
 * a vertex of degree >= 4; new junction of length uniform in (0, dr]) and junction removal
 * (collapse one of its edges to the midpoint).  Invalid meshes are refused; the rest are
 * accepted with min(1, exp(-dE/chi)).  dE comes from the few cells the move touches.
 * One cycle = as many attempts as there are vertices.
 *
 * Order of the attempts within a cycle (epi_mc_order): MODEL.md's is "uniform", every
 * attempt at a vertex drawn uniformly from the whole tissue.  "blocked" splits the vertex
 * ids (which are in spatial order, epi_mesh_reorder_vertices) into blocks of block_size,
 * visits the blocks in a random order and makes as many attempts in each, at vertices drawn
 * uniformly within it, as it has vertices.  Every attempt is still a Metropolis update with
 * a symmetric proposal, so the stationary distribution is the same Boltzmann distribution;
 * only the sequence of attempts differs (docs/model.md, "Order of attempts").  It keeps an
 * attempt's data in the caches in tissues far larger than them (docs/performance.md).
 */
#ifndef EPI_MC_H
#define EPI_MC_H

#include <gsl/gsl_rng.h>
#include <stdint.h>

#include "energy.h"
#include "mesh.h"
#include "params.h"

/* A build may register one more move from outside the tree: EPI_MOVES_EXTRA_HEADER names a
 * header that defines EPI_MOVES_EXTRA(X) as its registry line (the worked example of
 * docs/contributing.md, built and tested in CI: tests/examples/mc_rest.h).  The shipped
 * model has none. */
#ifdef EPI_MOVES_EXTRA_HEADER
#include EPI_MOVES_EXTRA_HEADER
#endif
#ifndef EPI_MOVES_EXTRA
#define EPI_MOVES_EXTRA(X)
#endif

/* The registry of moves: one line per move type, X(name, NAME), each exported by its file
 * model/mc_<name>.c as `const epi_move_type epi_move_<name>`.  The order is that of their
 * indices (EPI_MOVE_<NAME>) in the default move table (epi_mc_opts_set_defaults) and in the
 * statistics. */
#define EPI_MOVES(X)         \
  X(displace, DISPLACE)      \
  X(split, SPLIT)            \
  X(collapse, COLLAPSE)      \
  EPI_MOVES_EXTRA(X)

#define EPI_MOVE_ENUM(name, NAME) EPI_MOVE_##NAME,
typedef enum { EPI_MOVES(EPI_MOVE_ENUM) EPI_NMOVES } epi_move_kind;
#undef EPI_MOVE_ENUM

/* Name of registered move k ("displace", "split", "collapse"), or "?". */
const char *epi_move_name(epi_move_kind k);

#define EPI_MAX_MOVES 8 /* capacity of a move table (registered moves and any a caller adds) */

typedef struct {
  uint64_t attempted[EPI_MAX_MOVES];
  uint64_t invalid[EPI_MAX_MOVES];  /* proposals refused as invalid meshes (or not applicable) */
  uint64_t accepted[EPI_MAX_MOVES];
  /* accepted formations that join two cells which shared no junction (mc_t1.c): */
  uint64_t t1;       /* ... across a pair a removal separated: a neighbour exchange */
  uint64_t restored; /* ... the pair a removal separated: the removal undone */
} epi_mc_stats;

/* The statistics as named counters (mc_stats.c): "mc.attempted.<move>",
 * "mc.invalid.<move>", "mc.accepted.<move>" for the registered moves (displace, split,
 * collapse), then "mc.t1" and "mc.restored".  Name i (NULL outside 0 ..
 * EPI_MC_NCOUNTERS-1) and its value in st. */
#define EPI_MC_NCOUNTERS (3 * EPI_NMOVES + 2)
const char *epi_mc_stats_counter_name(int i);
uint64_t epi_mc_stats_counter(const epi_mc_stats *st, int i);

struct epi_mc_opts;
struct epi_proposal;

/* What a move's prefetch hook (other_end) learned of an attempt that its proposal may reuse:
 * a junction removal's neighbour list of v (epi_mesh_vertex_neighbours, which picks the
 * edge).  Valid while no move has changed the mesh's topology (rings, vertex cell lists):
 * positions alone do not change it.  n = 0: nothing kept. */
typedef struct {
  int n;
  int32_t nb[EPI_MAX_VCELLS + 1];
} epi_move_hint;

/* A move type (GSL style: a name and function pointers; each model/mc_X.c exports one).
 * The MC draws an attempt's vertex, its move (by the table's weights) and n_ahead uniforms
 * some attempts before making it (mc.c prefetches its data meanwhile), then calls propose
 * with them; a valid proposal accepted by Metropolis is applied.  Its statistics are the
 * attempted / invalid / accepted counters of epi_mc_stats at its index in the table, saved
 * by its name (checkpoints).  skip and other_end are prefetch hints (NULL: none). */
typedef struct epi_move_type {
  const char *name;
  int n_ahead; /* uniforms drawn with the attempt (<= EPI_MOVE_MAX_AHEAD) */
  /* Draw and evaluate a proposal at v: 0 when valid (prop->dE set, prop->type = this type),
   * or EPI_EMESH / EPI_ECAP / EPI_EINVAL when refused. */
  int (*propose)(const epi_mesh *m, const epi_params *p, const struct epi_mc_opts *o, int32_t v,
                 const double *u_ahead, gsl_rng *rng, struct epi_proposal *prop);
  /* Apply a valid proposal of this type (rings, vertex sets, positions, the cache). */
  void (*apply)(epi_mesh *m, const struct epi_proposal *prop);
  /* 1 when the proposal at v is refused from v's own record (its cells need no prefetch). */
  int (*skip)(const epi_mesh *m, int32_t v);
  /* A second vertex whose cells the proposal will read, or -1; into keep (not NULL) what
   * propose_hinted may reuse of the mesh as it is now (keep->n = 0: nothing). */
  int32_t (*other_end)(const epi_mesh *m, int32_t v, const double *u_ahead,
                       epi_move_hint *keep);
  /* Prefetch the vertex positions the proposal at v reads, once v's cell list, cells and
   * rings have arrived (NULL: none; model/mc.c says why). */
  void (*prefetch_positions)(const epi_mesh *m, int32_t v);
  /* propose, reusing what other_end kept (h), called by the MC cycle only when no move has
   * changed the mesh's topology since other_end ran on v: the same proposal bit for bit
   * (NULL: propose is called). */
  int (*propose_hinted)(const epi_mesh *m, const epi_params *p, const struct epi_mc_opts *o,
                        int32_t v, const double *u_ahead, const epi_move_hint *h, gsl_rng *rng,
                        struct epi_proposal *prop);
} epi_move_type;

#define EPI_MOVE_MAX_AHEAD 2

#define EPI_MOVE_EXTERN(name, NAME) extern const epi_move_type epi_move_##name;
EPI_MOVES(EPI_MOVE_EXTERN)
#undef EPI_MOVE_EXTERN

typedef enum { EPI_MC_ORDER_UNIFORM = 0, EPI_MC_ORDER_BLOCKED = 1 } epi_mc_order;

const char *epi_mc_order_name(epi_mc_order k);

typedef struct epi_mc_opts {
  int nmoves;                              /* moves in the table */
  const epi_move_type *move[EPI_MAX_MOVES]; /* the registered ones by default */
  double weight[EPI_MAX_MOVES]; /* relative move probabilities; the model uses 1, 1, 1 */
  int confined;              /* expanding island before release: vertices stay in the box */
  double box_x0, box_y0, box_x1, box_y1;
  epi_mc_order order;        /* default EPI_MC_ORDER_UNIFORM */
  size_t block_size;         /* vertices per block of EPI_MC_ORDER_BLOCKED (>= 1) */
} epi_mc_opts;

#define EPI_MC_BLOCK_DEFAULT 4096 /* ~2000 cells: their records fit in a 1 MB L2 */

/* Defaults: the registered moves at weight 1 each, uniform order. */
void epi_mc_opts_set_defaults(epi_mc_opts *o);
/* Append a move type at a weight; returns its index, or -1 when the table is full. */
int epi_mc_opts_add_move(epi_mc_opts *o, const epi_move_type *t, double weight);
/* Index of the move called name in the table, or -1. */
int epi_mc_opts_find_move(const epi_mc_opts *o, const char *name);

/* Largest set of cells one proposal may touch. */
#define EPI_PROP_MAXC (2 * EPI_MAX_VCELLS)

/* A proposal, evaluated but not yet applied (see epi_mc_propose). */
typedef struct epi_proposal {
  const epi_move_type *type;  /* what made it, and applies it (its identity: a move's
                                 propose sets only this, no index of the registry) */
  int32_t v, w;  /* displace: v; split: v becomes v1 and w = nv the new v2;
                    collapse: v is kept (moved to the midpoint), w is removed */
  double pv[2];  /* new position of v */
  double pw[2];  /* split: position of the new vertex w */
  int32_t pair[2]; /* split: the faces the new junction joins; collapse: the faces the
                      removed junction separated (cells, or EPI_FREE at the outline) */
  int ncell;
  int32_t cell[EPI_PROP_MAXC];
  uint8_t n[EPI_PROP_MAXC];                   /* new ring lengths (topological moves) */
  epi_ring_slot ring[EPI_PROP_MAXC][EPI_MAX_SIDES]; /* new rings (topological moves) */
  epi_cell_eval eval[EPI_PROP_MAXC];          /* new geometry and energy of each cell */
  double dE;
  const epi_params *params; /* collapse: the parameters it was evaluated with (its apply
                               stores the full evaluation's caches, mc_collapse.c) */
} epi_proposal;

/* Draw a proposal of the move at index `kind` of o's table at vertex v (its n_ahead uniforms
 * first, then what it draws itself) and evaluate it.  Returns 0 when it is a valid mesh
 * (prop->dE set), or EPI_EMESH / EPI_ECAP / EPI_EINVAL when it is refused (not applicable at
 * v, invalid mesh, capacity, no such move). */
int epi_mc_propose(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                   epi_move_kind kind, int32_t v, gsl_rng *rng, epi_proposal *prop);
/* Apply an evaluated, valid proposal (its type's apply: rings, vertex sets, the cache).  An
 * accepted junction formation or removal also updates the T1 memory (m->lost_with) and,
 * when st is not NULL, counts st->t1 / st->restored (mc_t1.c). */
void epi_mc_apply(epi_mesh *m, const epi_proposal *prop);
void epi_mc_apply_counted(epi_mesh *m, const epi_proposal *prop, epi_mc_stats *st);

/* T1 accounting of a valid topological proposal about to be applied (mc_t1.c): a removal
 * that leaves its two cells with no junction in common records them as a lost pair; a
 * formation joining two cells with no junction in common counts as restored when they are
 * a lost pair, as a T1 when a lost pair sits on the two sides of the new junction (one
 * cell at v only, the other at w only), and as neither otherwise (e.g. the square
 * lattice's first splits).  Displacements: nothing. */
void epi_mc_t1_account(epi_mesh *m, const epi_proposal *prop, epi_mc_stats *st);

/* One attempt at a uniformly chosen vertex; returns 1 if a move was accepted. */
int epi_mc_attempt(epi_mesh *m, const epi_params *p, const epi_mc_opts *o, gsl_rng *rng,
                   epi_mc_stats *st);
/* One MC cycle: nv attempts (nv read at the start of the cycle). */
void epi_mc_cycle(epi_mesh *m, const epi_params *p, const epi_mc_opts *o, gsl_rng *rng,
                  epi_mc_stats *st);

#endif
