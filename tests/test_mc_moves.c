/* test_mc_moves.c - moves as type objects (mc.h, epi_move_type): a fourth, trivial move
 * added to the table of a test's MC options is drawn at its weight, through the pipelined
 * cycle (epi_mc_cycle), and the registered moves at theirs; a move of weight 0 is never
 * drawn; the registered moves' names and the lookup by name.  CI runs it also on the model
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

int main(void)
{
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
