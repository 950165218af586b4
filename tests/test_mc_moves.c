/* test_mc_moves.c - moves as type objects (mc.h, epi_move_type): a fourth, trivial move
 * added to the table of a test's MC options is drawn at its weight, through the pipelined
 * cycle (epi_mc_cycle), and the registered moves at theirs; a move of weight 0 is never
 * drawn; the registered moves' names and the lookup by name; the cycle of a table without
 * skip and other_end hooks (model/mc.c, cycle_plain) makes the attempts of the general
 * pipeline bit for bit.  CI runs it also on the model
 * with the example move of docs/contributing.md registered (test_mc_moves_rest: "rest" is
 * then a fourth registered move, and "stay" a fifth). */
#include <math.h>
#include <string.h>

#include "mc.h"
#include "testlib.h"
#include "tissue.h"

static const epi_move_type stay_move;

/* "stay": proposes to leave v where it is (dE = 0, always valid), applies nothing. */
static int stay_propose(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                        const double *u_ahead, gsl_rng *rng, epi_proposal *prop)
{
  (void)m, (void)p, (void)o, (void)u_ahead, (void)rng;
  prop->type = &stay_move;
  prop->v = v;
  prop->ncell = 0;
  prop->dE = 0.0;
  return 0;
}

static void stay_apply(epi_mesh *m, const epi_proposal *prop) { (void)m, (void)prop; }

static const epi_move_type stay_move = {"stay", 1, stay_propose, stay_apply, NULL, NULL, NULL,
                                        NULL};

/* |observed fraction - expected| in binomial standard deviations. */
static double sds(uint64_t k, uint64_t n, double p)
{
  return fabs((double)k / (double)n - p) / sqrt(p * (1.0 - p) / (double)n);
}

/* A table that cycle_plain takes (displacements, and "stay" at 0.5) and the same table with
 * a split at weight 1e-300, which sends epi_mc_cycle to the general pipeline: the sums of
 * the weights are the same doubles (1 + 1e-300 == 1), so both draw the same moves from the
 * same numbers, and the trajectories must be the same bits.  On a periodic tissue and on an
 * island (outline vertices, an open box). */
static void plain_same_as_general(epi_scene_kind kind, int size, const char *what)
{
  epi_params p;
  epi_params_set_defaults(&p);
  epi_mesh *a = test_tissue(kind, size, &p), *b = test_tissue(kind, size, &p);
  gsl_rng *ra = test_rng(7), *rb = test_rng(7);
  epi_mc_opts oa;
  epi_mc_opts_set_defaults(&oa);
  oa.weight[EPI_MOVE_SPLIT] = oa.weight[EPI_MOVE_COLLAPSE] = 0.0;
  epi_mc_opts_add_move(&oa, &stay_move, 0.5);
  epi_mc_opts ob = oa;
  ob.weight[EPI_MOVE_SPLIT] = 1e-300;
  epi_mc_stats sa, sb;
  test_mc_lockstep(a, b, &p, &oa, &ob, ra, rb, 40, &sa, &sb);
  CHECK(a->nv == b->nv && !memcmp(a->vxy, b->vxy, 2 * a->nv * sizeof a->vxy[0]),
        "%s: the plain cycle's positions are the general pipeline's, bit for bit", what);
  int same_cells = a->nc == b->nc;
  for (size_t c = 0; same_cells && c < a->nc; c++)
    same_cells = !memcmp(&a->cell[c], &b->cell[c], sizeof a->cell[c]);
  CHECK(same_cells, "%s: the cell caches are the same bits", what);
  CHECK(!memcmp(&sa, &sb, sizeof sa), "%s: the same counts (displacements accepted %llu / %llu)",
        what, (unsigned long long)sa.accepted[EPI_MOVE_DISPLACE],
        (unsigned long long)sb.accepted[EPI_MOVE_DISPLACE]);
  CHECK(sa.attempted[EPI_MOVE_SPLIT] == 0 && sa.attempted[EPI_MOVE_DISPLACE] > 0 &&
            sa.attempted[EPI_NMOVES] > 0,
        "%s: displacements and stays drawn, no split", what);
  CHECK(gsl_rng_get(ra) == gsl_rng_get(rb), "%s: the generators are at the same place", what);
  gsl_rng_free(ra);
  gsl_rng_free(rb);
  epi_mesh_free(a);
  epi_mesh_free(b);
}

int main(void)
{
  plain_same_as_general(EPI_SCENE_CONFLUENT, 12, "confluent");
  plain_same_as_general(EPI_SCENE_ISLAND, 5, "island");

  CHECK_STR(epi_move_name(EPI_MOVE_DISPLACE), "displace", "registered move 0");
  CHECK_STR(epi_move_name(EPI_MOVE_SPLIT), "split", "registered move 1");
  CHECK_STR(epi_move_name(EPI_MOVE_COLLAPSE), "collapse", "registered move 2");

  epi_params p;
  epi_params_set_defaults(&p);
  epi_mesh *m = test_tissue(EPI_SCENE_CONFLUENT, 12, &p);
  gsl_rng *rng = test_rng(5);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  CHECK_EQ_INT(o.nmoves, EPI_NMOVES, "the defaults hold the registered moves");
  const int k = epi_mc_opts_add_move(&o, &stay_move, 0.5);
  CHECK_EQ_INT(k, EPI_NMOVES, "the fourth move gets index %d", EPI_NMOVES);
  CHECK_EQ_INT(epi_mc_opts_find_move(&o, "stay"), k, "found by name");
  CHECK_EQ_INT(epi_mc_opts_find_move(&o, "collapse"), EPI_MOVE_COLLAPSE, "collapse by name");
  CHECK_EQ_INT(epi_mc_opts_find_move(&o, "nothing"), -1, "an unknown name");

  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  for (int c = 0; c < 300; c++) epi_mc_cycle(m, &p, &o, rng, &st);
  uint64_t n = 0;
  for (int i = 0; i < o.nmoves; i++) n += st.attempted[i];
  double wsum = 0.0; /* every registered move at weight 1, and the fourth at 0.5 */
  for (int i = 0; i < o.nmoves; i++) wsum += o.weight[i];
  CHECK(fabs(wsum - (EPI_NMOVES + 0.5)) < 1e-12, "weights sum to %g", wsum);
  for (int i = 0; i < o.nmoves; i++) {
    const double want = o.weight[i] / wsum, z = sds(st.attempted[i], n, want);
    CHECK(z < 5.0, "move %s drawn %.4f of %llu attempts, weight says %.4f (%.1f sd)",
          o.move[i]->name, (double)st.attempted[i] / (double)n, (unsigned long long)n, want, z);
  }
  CHECK(st.accepted[k] == st.attempted[k] && st.invalid[k] == 0,
        "the trivial move is always valid and accepted (%llu of %llu)",
        (unsigned long long)st.accepted[k], (unsigned long long)st.attempted[k]);
  CHECK(st.accepted[EPI_MOVE_DISPLACE] > 0, "the registered moves still run");
  char msg[256];
  CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "mesh valid: %s", msg);

  /* weight 0: never drawn */
  o.weight[k] = 0.0;
  memset(&st, 0, sizeof st);
  for (int c = 0; c < 20; c++) epi_mc_cycle(m, &p, &o, rng, &st);
  CHECK(st.attempted[k] == 0, "a move of weight 0 is never drawn (%llu)",
        (unsigned long long)st.attempted[k]);
  gsl_rng_free(rng);
  epi_mesh_free(m);
  return testlib_summary();
}
