/* test_mc_incremental.c - the O(1) displacement (mc_displace.c: cached measures updated from
 * the moved vertex's two edges, convexity at three vertices) against the full evaluation it
 * replaced, its oracle:
 *  - 1.4 x 10^6 random proposals in all (5 x 10^5 on a periodic monolayer, 2 x 10^5 on a
 *    soft one with wide cells, 5 x 10^5 on an island with basal centres, 2 x 10^5 on a
 *    stripe), every move kind, accepted by Metropolis at a noise where about half the
 *    displacements and some junction formations and removals are accepted;
 *  - every displacement and every junction removal (mc_collapse.c) is evaluated both ways:
 *    the same verdict (valid or not) and the same dE within 1e-12 (energies of order 1);
 *    a removal's new cell measures within 1e-12 relative too;
 *  - after every accepted move (of any kind) the cached measures of the cells it touched
 *    (area, centroid, perimeter, shared length, sum of l^2, energy) equal a fresh evaluation
 *    within 1e-12 relative (the centroid relative to its conditioning: cell_drift), and
 *    every 2000 proposals those of every cell do;
 *  - epi_mesh_cache_resync reports the drift it corrects, below 1e-12, by the same measure:
 *    a cached centroid moved by 1e-9 reads 1e-9 / (max(1, sqrt A) max(1, P^2 / (4 pi A))), A
 *    and P measured here, on a square and on each run's worst-conditioned cell.
 *  - every displacement is also evaluated with the minimum image taken at every position
 *    (epi_displace_eval_minimg): the same proposal bit for bit, where the O(1) evaluation
 *    skips it (a vertex far from the periodic box's ends) and where it does not; so is every
 *    junction removal (epi_collapse_eval_minimg);
 *  - every junction removal's vertex has the neighbour list (which picks the edge) of the
 *    search it replaced (neighbours_reference), and so has every vertex every 2000
 *    proposals; every valid removal's new rings are those of the ring search it replaced
 *    (removal_rings_same);
 *  - after every accepted move each vertex of the cells it touched (and a removal's renamed
 *    vertex) has its stored ring slots equal to a search of the rings, and every 2000
 *    proposals epi_mesh_check passes (it compares every vertex's slots);
 *  - in the MC cycle, every junction removal that reuses the neighbour list its prefetch
 *    stage found three attempts earlier (propose_hinted: no move changed the topology in
 *    between, mc.c) gets the list a fresh epi_mesh_vertex_neighbours gives, and the
 *    proposal epi_propose_collapse_u makes without it, bit for bit (hint_case).
 * CI runs it also on the model with the example term of docs/contributing.md registered
 * (test_mc_incremental_example, sigma_free 0.1: outline cells then shrink to slivers).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_randist.h>

#include "energy.h"
#include "geometry.h"
#include "mc.h"
#include "mc_internal.h"
#include "scene.h"
#include "testlib.h"
#include "tissue.h"

/* Largest relative difference between the cache of cell c and a fresh evaluation: the
 * resync's own measure (epi_cell_cache_drift, energy.h).  The centroid's is relative to
 * sqrt(area) times its condition number, the isoperimetric ratio P^2 / (4 pi A) (1 for a
 * disc, 1.10 for a regular hexagon): r = S / (3 A) with S and A sums of cross products of
 * size P^2, so both evaluations of it err by ~eps P^3 / A.  A sliver (found with the
 * free-edge tension of tests/examples/free_tension.h at 0.1: an outline triangle of area
 * 4.7e-5, perimeter 2.16, ratio 7.9e3) has a centroid that no evaluation knows better than
 * ~1e-12, while its energy and lengths agree to 1e-15. */
static double cell_drift(const epi_mesh *m, const epi_params *p, size_t c)
{
  epi_cell_eval ev;
  epi_mesh_cell_evaluate(m, p, c, &ev);
  return epi_cell_cache_drift(m, c, &ev);
}

/* The resync's report for a known error: cell c's cached centroid moved by delta (other
 * caches exact) must read delta / (max(1, sqrt A) max(1, P^2 / (4 pi A))), A and P measured
 * here from the cell's outline; its ratio returned. */
static double report_check(const char *name, epi_mesh *m, const epi_params *p, size_t c)
{
  double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
  const int n = epi_mesh_cell_unwrap(m, c, x, y);
  const double A = fabs(epi_polygon_area(x, y, n)), P = epi_polygon_perimeter(x, y, n);
  const double ratio = P * P / (4.0 * M_PI * A), delta = 1e-9;
  const double want = delta / (fmax(1.0, sqrt(A)) * fmax(1.0, ratio));
  epi_mesh_cache_resync(m, p);
  m->cell[c].ax += delta;
  const double got = epi_mesh_cache_resync(m, p);
  CHECK_REL(got, want, 1e-5, "%s: cell %zu (A %.3g, P^2 / 4 pi A %.4g), centroid off by %g: "
            "the resync reports %.6g, want %.6g", name, c, A, ratio, delta, got, want);
  CHECK(epi_mesh_cache_resync(m, p) == 0.0, "%s: ... and corrects it", name);
  return ratio;
}

/* Largest relative difference between two evaluations of one cell, ev against the full
 * evaluation's: the resync's measure (cell_drift) applied to a cell record holding ev. */
static double eval_diff(const epi_mesh *m, int32_t c, const epi_cell_eval *ev,
                        const epi_cell_eval *full)
{
  epi_mesh tmp = *m;
  epi_cell cell = m->cell[c];
  epi_cell_store_eval(&cell, ev);
  tmp.cell = &cell;
  return epi_cell_cache_drift(&tmp, 0, full);
}

/* The number of stored ring slots of vertex u that differ from a search of the ring. */
static int slots_wrong(const epi_mesh *m, int32_t u)
{
  if (u < 0 || (size_t)u >= m->nv) return 0;
  const epi_vertex_cells *vc = &m->vcells[u];
  int wrong = 0;
  for (int q = 0; q < vc->n; q++)
    wrong += epi_vertex_slot(vc, q) != epi_mesh_cell_slot(m, (size_t)vc->cell[q], u);
  return wrong;
}

/* The distinct neighbours of v as epi_mesh_vertex_neighbours listed them until 2026-12-15
 * (the oracle of its first-occurrence compare): the next and the previous vertex in each of
 * v's cells (rings searched), each kept unless already kept, at most EPI_MAX_VCELLS + 1. */
static int neighbours_reference(const epi_mesh *m, int32_t v, int32_t *out)
{
  int d = 0;
  for (int q = 0; q < m->vcells[v].n; q++) {
    const size_t c = (size_t)m->vcells[v].cell[q];
    const int n = m->cell[c].n, s = epi_mesh_cell_slot(m, c, v);
    const epi_ring_slot *r = epi_mesh_ring(m, c);
    const int32_t cand[2] = {r[(s + 1) % n].v, r[(s + n - 1) % n].v};
    for (int t = 0; t < 2; t++) {
      int seen = 0;
      for (int e = 0; e < d; e++) seen |= out[e] == cand[t];
      if (!seen && d < EPI_MAX_VCELLS + 1) out[d++] = cand[t];
    }
  }
  return d;
}

/* 1 when epi_mesh_vertex_neighbours(v) is neighbours_reference(v), entry for entry. */
static int neighbours_same(const epi_mesh *m, int32_t v)
{
  int32_t a[EPI_MAX_VCELLS + 1], b[EPI_MAX_VCELLS + 1];
  const int da = epi_mesh_vertex_neighbours(m, v, a), db = neighbours_reference(m, v, b);
  return da == db && !memcmp(a, b, (size_t)da * sizeof a[0]);
}

/* 1 when a valid removal's new rings are those of the construction it had until
 * 2026-12-15: in each cell of the proposal the ring searched for v and w, the slot where
 * the edge v-w starts (if the ring has it) left out, w renamed v. */
static int removal_rings_same(const epi_mesh *m, const epi_proposal *prop)
{
  for (int k = 0; k < prop->ncell; k++) {
    const size_t c = (size_t)prop->cell[k];
    const int n = m->cell[c].n;
    const epi_ring_slot *r = epi_mesh_ring(m, c);
    const int sv = epi_mesh_cell_slot(m, c, prop->v), sw = epi_mesh_cell_slot(m, c, prop->w);
    const int first = sv >= 0 && sw >= 0 ? ((sv + 1) % n == sw ? sv : sw) : -1;
    int len = 0;
    for (int t = 0; t < n; t++) {
      if (t == first) continue;
      const int32_t id = r[t].v == prop->w ? prop->v : r[t].v;
      if (len >= prop->n[k] || prop->ring[k][len].v != id || prop->ring[k][len].nbr != r[t].nbr)
        return 0;
      len++;
    }
    if (len != prop->n[k]) return 0;
  }
  return 1;
}

/* Whether two proposals are the same bits where the move reads them. */
static int same_proposal(const epi_proposal *a, const epi_proposal *b)
{
  if (a->ncell != b->ncell || memcmp(&a->dE, &b->dE, sizeof a->dE)) return 0;
  for (int q = 0; q < a->ncell; q++)
    if (a->cell[q] != b->cell[q] || memcmp(&a->eval[q], &b->eval[q], sizeof a->eval[q])) return 0;
  return 1;
}

/* The scene at a noise hot enough that junctions form and are removed (chi 0.1; K if > 0),
 * and a generator seeded with seed; NULL (a failed check) if the scene does not build. */
static epi_mesh *hot_scene(const char *name, epi_scene *sc, double K, unsigned long seed,
                           epi_params *p, gsl_rng **rng)
{
  epi_params_set_defaults(p);
  p->chi = 0.1;
  if (K > 0.0) p->K = K;
  char err[256];
  epi_mesh *m = epi_scene_build(sc, p, err, sizeof err);
  if (!CHECK(m != NULL, "%s: scene builds: %s", name, err)) return NULL;
  *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(*rng, seed);
  return m;
}

/* What the removal's propose_hinted got in the cycle (hint_case), counted by the wrapper
 * below: the cycle calls a move's hooks without user data, so the counts are the file's. */
static struct {
  long hinted, fresh;  /* proposals with the prefetch stage's list, and without */
  long list_wrong;     /* ... whose list is not epi_mesh_vertex_neighbours' now */
  long prop_differs;   /* ... whose proposal is not epi_propose_collapse_u's */
} hints;

static int checked_propose_hinted(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                                  int32_t v, const double *u_ahead, const epi_move_hint *h,
                                  gsl_rng *rng, epi_proposal *prop)
{
  hints.hinted++;
  int32_t nb[EPI_MAX_VCELLS + 1];
  const int n = epi_mesh_vertex_neighbours(m, v, nb);
  hints.list_wrong += n != h->n || memcmp(nb, h->nb, (size_t)n * sizeof nb[0]);
  const int rc = epi_move_collapse.propose_hinted(m, p, o, v, u_ahead, h, rng, prop);
  epi_proposal fresh;
  const int rc_fresh = epi_propose_collapse_u(m, p, o, v, u_ahead[0], &fresh);
  hints.prop_differs += rc != rc_fresh || (rc == EPI_OK && !same_proposal(prop, &fresh));
  return rc;
}

static int counted_propose(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                           int32_t v, const double *u_ahead, gsl_rng *rng, epi_proposal *prop)
{
  hints.fresh++;
  return epi_move_collapse.propose(m, p, o, v, u_ahead, rng, prop);
}

/* The cycle (epi_mc_cycle) with the removal's hooks wrapped to check the reused lists, at a
 * noise where removals and formations are accepted: the topology changes while lists are
 * on their way through the pipeline. */
static void hint_case(const char *name, epi_scene *sc, int cycles)
{
  epi_params p;
  gsl_rng *rng;
  epi_mesh *m = hot_scene(name, sc, 0.0, 77, &p, &rng);
  if (!m) return;
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  epi_move_type checked = epi_move_collapse;
  checked.propose = counted_propose;
  checked.propose_hinted = checked_propose_hinted;
  o.move[EPI_MOVE_COLLAPSE] = &checked;
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  memset(&hints, 0, sizeof hints);
  for (int k = 0; k < cycles; k++) epi_mc_cycle(m, &p, &o, rng, &st);
  const uint64_t topo = st.accepted[EPI_MOVE_SPLIT] + st.accepted[EPI_MOVE_COLLAPSE];
  testlib_note("%s: %d cycles, %llu topology changes; removals: %ld with the kept list "
               "(%ld wrong lists, %ld other proposals), %ld without", name, cycles,
               (unsigned long long)topo, hints.hinted, hints.list_wrong, hints.prop_differs,
               hints.fresh);
  CHECK(topo > 100 && hints.fresh > 0 && hints.hinted > 2 * hints.fresh,
        "%s: accepted topology changes (%llu), removals with (%ld) and without (%ld) the list",
        name, (unsigned long long)topo, hints.hinted, hints.fresh);
  CHECK(hints.list_wrong == 0, "%s: every kept list is the fresh one (%ld differ)", name,
        hints.list_wrong);
  CHECK(hints.prop_differs == 0, "%s: every removal with the kept list is the one without "
        "(%ld differ)", name, hints.prop_differs);
  char msg[256];
  CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "%s: mesh valid at the end: %s", name, msg);
  gsl_rng_free(rng);
  epi_mesh_free(m);
}

static void run_case(const char *name, epi_scene *sc, int basal, long nprop, double K)
{
  epi_params p;
  gsl_rng *rng;
  epi_mesh *m = hot_scene(name, sc, K, 4242, &p, &rng);
  if (!m) return;
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  for (int k = 0; k < 20; k++) epi_mc_cycle(m, &p, &o, rng, &st);
  if (basal) test_basal_offset(m, &p, rng, 0.3); /* the spring far from its minimum */
  long tried[EPI_NMOVES] = {0}, accepted[EPI_NMOVES] = {0}, verdict_differs = 0;
  long disp_valid = 0, col_verdict_differs = 0, col_valid = 0, col_invalid = 0;
  long minimg_differs = 0, slots_differ = 0, checks_failed = 0;
  long nbrs_differ = 0, rings_differ = 0, col_minimg_differs = 0;
  char why[256] = "";
  double worst_dE = 0.0, worst_touched = 0.0, worst_all = 0.0;
  double worst_col_dE = 0.0, worst_col_eval = 0.0;
  for (long t = 0; t < nprop; t++) {
    const int32_t v = (int32_t)gsl_rng_uniform_int(rng, m->nv);
    const epi_move_kind kind = (epi_move_kind)gsl_rng_uniform_int(rng, EPI_NMOVES);
    tried[kind]++;
    epi_proposal prop;
    int rc;
    if (kind == EPI_MOVE_DISPLACE) {
      const double r = p.dr * gsl_rng_uniform(rng), th = 2.0 * M_PI * gsl_rng_uniform(rng);
      const double nx = m->vxy[2 * v] + r * cos(th), ny = m->vxy[2 * v + 1] + r * sin(th);
      epi_proposal full, wrapped;
      rc = epi_displace_eval(m, &p, &o, v, nx, ny, &prop);
      const int rc_full = epi_displace_eval_full(m, &p, &o, v, nx, ny, &full);
      const int rc_wrapped = epi_displace_eval_minimg(m, &p, &o, v, nx, ny, &wrapped);
      if (rc_wrapped != rc || (rc == EPI_OK && !same_proposal(&prop, &wrapped))) {
        if (minimg_differs++ < 5)
          testlib_note("%s: proposal %ld at vertex %d: O(1) %d, with every minimum image %d "
                       "(dE %.17g, %.17g)", name, t, v, rc, rc_wrapped, prop.dE, wrapped.dE);
      }
      if ((rc == EPI_OK) != (rc_full == EPI_OK)) {
        if (verdict_differs++ < 5)
          testlib_note("%s: proposal %ld at vertex %d: O(1) says %d, full %d", name, t, v, rc,
                       rc_full);
      } else if (rc == EPI_OK) {
        disp_valid++;
        worst_dE = fmax(worst_dE, fabs(prop.dE - full.dE));
      }
    } else if (kind == EPI_MOVE_COLLAPSE) {
      /* the uniform that picks the edge, as epi_mc_propose draws it */
      const double u = gsl_rng_uniform(rng);
      epi_proposal full;
      rc = epi_propose_collapse_u(m, &p, &o, v, u, &prop);
      const int rc_full = epi_collapse_eval_full(m, &p, &o, v, u, &full);
      epi_proposal wrapped;
      const int rc_wrapped = epi_collapse_eval_minimg(m, &p, &o, v, u, &wrapped);
      if ((rc_wrapped != rc || (rc == EPI_OK && !same_proposal(&prop, &wrapped))) &&
          col_minimg_differs++ < 5)
        testlib_note("%s: removal %ld at vertex %d: O(1) %d, with every minimum image %d "
                     "(dE %.17g, %.17g)", name, t, v, rc, rc_wrapped, prop.dE, wrapped.dE);
      nbrs_differ += !neighbours_same(m, v);
      if (rc == EPI_OK && !removal_rings_same(m, &prop) && rings_differ++ < 5)
        testlib_note("%s: removal %ld at vertex %d: new rings not the searched ones", name, t, v);
      if ((rc == EPI_OK) != (rc_full == EPI_OK)) {
        if (col_verdict_differs++ < 5)
          testlib_note("%s: removal %ld at vertex %d (u %.17g): O(1) says %d, full %d", name,
                       t, v, u, rc, rc_full);
      } else if (rc == EPI_OK) {
        col_valid++;
        worst_col_dE = fmax(worst_col_dE, fabs(prop.dE - full.dE));
        for (int q = 0; q < prop.ncell; q++)
          worst_col_eval =
              fmax(worst_col_eval, eval_diff(m, prop.cell[q], &prop.eval[q], &full.eval[q]));
      } else {
        col_invalid++;
      }
    } else {
      rc = epi_mc_propose(m, &p, &o, kind, v, rng, &prop);
    }
    if (rc == EPI_OK && (prop.dE <= 0.0 || gsl_rng_uniform(rng) < exp(-prop.dE / p.chi))) {
      epi_mc_apply(m, &prop);
      accepted[kind]++;
      for (int q = 0; q < prop.ncell; q++) {
        const size_t c = (size_t)prop.cell[q];
        worst_touched = fmax(worst_touched, cell_drift(m, &p, c));
        for (int k = 0; k < m->cell[c].n; k++) slots_differ += slots_wrong(m, epi_mesh_ring(m, c)[k].v);
      }
      slots_differ += slots_wrong(m, prop.w); /* a removal renames the last vertex w */
    }
    if (t % 2000 == 1999) {
      for (size_t c = 0; c < m->nc; c++) worst_all = fmax(worst_all, cell_drift(m, &p, c));
      for (size_t u = 0; u < m->nv; u++) nbrs_differ += !neighbours_same(m, (int32_t)u);
      if (epi_mesh_check(m, why, sizeof why) && checks_failed++ == 0)
        testlib_note("%s: proposal %ld: %s", name, t, why);
    }
  }
  testlib_note("%s: %ld proposals: displace %ld/%ld accepted, split %ld/%ld, collapse %ld/%ld",
               name, nprop, accepted[0], tried[0], accepted[1], tried[1], accepted[2], tried[2]);
  CHECK(accepted[0] > tried[0] / 10 && accepted[1] > 0 && accepted[2] > 0,
        "%s: every move kind is accepted (%ld, %ld, %ld)", name, accepted[0], accepted[1],
        accepted[2]);
  CHECK(disp_valid > tried[0] / 4, "%s: %ld valid displacements", name, disp_valid);
  CHECK(verdict_differs == 0, "%s: O(1) and full evaluation give the same verdict (%ld differ)",
        name, verdict_differs);
  testlib_note("%s: removals: %ld valid, %ld invalid; worst dE %.3g, worst new measure %.3g "
               "(relative)", name, col_valid, col_invalid, worst_col_dE, worst_col_eval);
  CHECK(col_valid > tried[2] / 20 && col_invalid > tried[2] / 20,
        "%s: removals both valid (%ld) and invalid (%ld)", name, col_valid, col_invalid);
  CHECK(col_verdict_differs == 0,
        "%s: removals: O(1) and full evaluation give the same verdict (%ld differ)", name,
        col_verdict_differs);
  CHECK(worst_col_dE < 1e-12, "%s: removal dE O(1) vs full: worst %.3g", name, worst_col_dE);
  CHECK(worst_col_eval < 1e-12, "%s: removal's new measures O(1) vs full: worst relative %.3g",
        name, worst_col_eval);
  CHECK(minimg_differs == 0, "%s: O(1) and with every minimum image: the same bits (%ld differ)",
        name, minimg_differs);
  CHECK(col_minimg_differs == 0,
        "%s: removals: O(1) and with every minimum image: the same bits (%ld differ)", name,
        col_minimg_differs);
  CHECK(nbrs_differ == 0, "%s: vertex neighbours as the search lists them (%ld differ)", name,
        nbrs_differ);
  CHECK(rings_differ == 0, "%s: removals' new rings as the search builds them (%ld differ)",
        name, rings_differ);
  CHECK(slots_differ == 0, "%s: stored ring slots after the accepted moves (%ld wrong)", name,
        slots_differ);
  CHECK(checks_failed == 0, "%s: epi_mesh_check every 2000 proposals (%ld failed)", name,
        checks_failed);
  testlib_note("%s: worst dE %.3g, touched caches %.3g, all caches %.3g (relative)", name,
               worst_dE, worst_touched, worst_all);
  CHECK(worst_dE < 1e-12, "%s: dE O(1) vs full: worst %.3g", name, worst_dE);
  CHECK(worst_touched < 1e-12, "%s: caches of the touched cells vs fresh: worst relative %.3g",
        name, worst_touched);
  CHECK(worst_all < 1e-12, "%s: caches of all cells vs fresh: worst relative %.3g", name,
        worst_all);
  const double drift = epi_mesh_cache_resync(m, &p);
  testlib_note("%s: drift corrected by the resync: %.3g", name, drift);
  CHECK(drift < 1e-12, "%s: resync drift %.3g", name, drift);
  CHECK(epi_mesh_cache_resync(m, &p) == 0.0, "%s: a second resync finds nothing", name);
  /* the report's scale, on the worst-conditioned cell (a sliver in the example build) */
  size_t hi = 0;
  double rhi = 0.0;
  for (size_t c = 0; c < m->nc; c++) {
    const double r = m->cell[c].perim * m->cell[c].perim / (4.0 * M_PI * m->cell[c].area);
    if (r > rhi) rhi = r, hi = c;
  }
  testlib_note("%s: worst-conditioned cell %zu, P^2 / (4 pi A) = %.4g", name, hi,
               report_check(name, m, &p, hi));
  char msg[256];
  CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "%s: mesh valid at the end: %s", name, msg);
  gsl_rng_free(rng);
  epi_mesh_free(m);
}

int main(void)
{
  /* the scenes start as a square lattice: a square's conditioning is 4 / pi = 1.2732 */
  epi_params p;
  epi_params_set_defaults(&p);
  epi_mesh *sq = test_tissue(EPI_SCENE_CONFLUENT, 4, &p);
  CHECK_REL(report_check("square", sq, &p, 0), 4.0 / M_PI, 1e-9, "a square's P^2 / (4 pi A)");
  epi_mesh_free(sq);

  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_CONFLUENT;
  sc.nx = sc.ny = 8;
  run_case("periodic", &sc, 0, 500000, 0.0);
  hint_case("periodic cycle", &sc, 2000);
  /* soft (K below K0 = 0.302): cells of 9-10 sides and perimeters near 7 in the 8 x 8 box,
   * where the full evaluation's unwrapping about the moved vertex may refuse a cell that
   * does not contain it (a removal's cells at w only) */
  run_case("soft periodic", &sc, 0, 200000, 0.2);
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_ISLAND;
  sc.radius = 4;
  run_case("island", &sc, 1, 500000, 0.0);
  hint_case("island cycle", &sc, 2000);
  /* periodic in x only: the minimum-image shortcut looks at x alone there */
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_STRIPE;
  sc.nx = 12;
  sc.width = 4;
  run_case("stripe", &sc, 0, 200000, 0.0);
  return testlib_summary();
}
