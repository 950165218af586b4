/* test_t1 - a T1 transition happens through junction removal followed by junction
 * formation the other way: cells A and B that shared the junction stop being neighbours,
 * the cells C and D at its ends become neighbours, A and B lose a side, C and D gain one.
 * And the plain MC in the soft regime performs T1s by itself.
 *
 * The MC's T1 count (mc_t1.c, docs/model.md "T1"): the removal records A and B as a lost
 * pair; the split that joins C and D across them counts one T1, the split that joins A and
 * B again counts one "restored", neither counts for the other; the square lattice's first
 * splits (no removal before them) count as neither; in the soft regime the count is
 * positive and each T1 is one exchange of neighbour pairs. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "energy.h"
#include "mc.h"
#include "scene.h"
#include "testlib.h"
#include "tissue.h"

static int are_neighbours(const epi_mesh *m, int32_t a, int32_t b)
{
  for (int k = 0; k < m->cell[a].n; k++)
    if (epi_mesh_ring(m, (size_t)a)[k].nbr == b) return 1;
  return 0;
}

/* Number of (unordered) neighbour pairs that differ between two meshes with the same cells. */
static long neighbour_changes(const epi_mesh *x, const epi_mesh *y)
{
  long d = 0;
  for (size_t c = 0; c < x->nc; c++)
    for (size_t e = c + 1; e < x->nc; e++)
      d += are_neighbours(x, (int32_t)c, (int32_t)e) != are_neighbours(y, (int32_t)c, (int32_t)e);
  return d;
}

int main(void)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.chi = 0.005;
  char msg[256];
  epi_mesh *m = test_tissue(EPI_SCENE_CONFLUENT, 8, &p);
  gsl_rng *rng = test_rng(3);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  epi_mc_stats st;
  test_mc_run(m, &p, rng, 200, NULL);

  /* An inner junction (v, w) between A and B whose ends are 3-fold. */
  int32_t A = -1, B = -1, v = -1, w = -1;
  for (size_t c = 0; c < m->nc && A < 0; c++)
    for (int k = 0; k < m->cell[c].n; k++) {
      const epi_ring_slot *r = epi_mesh_ring(m, c);
      int32_t a = r[k].v, b = r[(k + 1) % m->cell[c].n].v;
      if (m->vcells[a].n == 3 && m->vcells[b].n == 3) {
        A = (int32_t)c;
        B = r[k].nbr;
        v = a;
        w = b;
        break;
      }
    }
  if (!CHECK(A >= 0, "found a junction between two 3-fold vertices")) return testlib_summary();
  /* C and D: the third cells at v and at w */
  int32_t C = -1, D = -1;
  for (int q = 0; q < 3; q++) {
    int32_t c = m->vcells[v].cell[q], d = m->vcells[w].cell[q];
    if (c != A && c != B) C = c;
    if (d != A && d != B) D = d;
  }
  CHECK(!are_neighbours(m, C, D), "C and D are not neighbours before");
  const int nA = m->cell[A].n, nB = m->cell[B].n, nC = m->cell[C].n, nD = m->cell[D].n;

  /* removal of (v, w): draw collapse proposals at v until the one on that edge comes up */
  epi_proposal prop;
  int found = 0;
  for (int t = 0; t < 1000 && !found; t++)
    found = epi_mc_propose(m, &p, &o, EPI_MOVE_COLLAPSE, v, rng, &prop) == EPI_OK && prop.w == w;
  if (!CHECK(found, "the collapse of (v, w) is a valid proposal")) return testlib_summary();
  int32_t u = (prop.v == (int32_t)m->nv - 1) ? prop.w : prop.v;
  CHECK((prop.pair[0] == A && prop.pair[1] == B) || (prop.pair[0] == B && prop.pair[1] == A),
        "the removal's pair is A, B (%d, %d)", prop.pair[0], prop.pair[1]);
  memset(&st, 0, sizeof st);
  epi_mc_apply_counted(m, &prop, &st);
  CHECK(m->lost_with[A] == B && m->lost_with[B] == A, "A and B recorded as a lost pair");
  CHECK(st.t1 == 0 && st.restored == 0, "a removal alone is no T1");
  CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "mesh valid after removal: %s", msg);
  CHECK_EQ_INT(m->vcells[u].n, 4, "merged vertex is 4-fold");
  CHECK(!are_neighbours(m, A, B), "A and B are no longer neighbours after the removal");

  /* formation the other way: a split of u whose new junction separates A from B */
  found = 0;
  epi_mesh *after = NULL;
  for (int t = 0; t < 1000 && !found; t++) {
    if (epi_mc_propose(m, &p, &o, EPI_MOVE_SPLIT, u, rng, &prop) != EPI_OK) continue;
    epi_mesh *x = epi_mesh_clone(m);
    epi_mc_stats sx;
    memset(&sx, 0, sizeof sx);
    epi_mc_apply_counted(x, &prop, &sx);
    if (are_neighbours(x, C, D)) {
      found = 1;
      after = x;
      CHECK(sx.t1 == 1 && sx.restored == 0, "the split joining C and D counts one T1 (%llu, %llu)",
            (unsigned long long)sx.t1, (unsigned long long)sx.restored);
      CHECK(x->lost_with[A] == -1 && x->lost_with[B] == -1, "the lost pair is consumed");
    } else {
      CHECK(are_neighbours(x, A, B), "the other split restores A|B");
      CHECK(sx.t1 == 0 && sx.restored == 1, "the split joining A and B again counts restored");
      epi_mesh_free(x);
    }
  }
  if (!CHECK(found, "a split making C and D neighbours is proposed")) return testlib_summary();
  CHECK(epi_mesh_check(after, msg, sizeof msg) == 0, "mesh valid after the T1: %s", msg);
  CHECK(are_neighbours(after, C, D) && !are_neighbours(after, A, B), "T1: C|D replaced A|B");
  CHECK_EQ_INT(after->cell[A].n, nA - 1, "A lost a side");
  CHECK_EQ_INT(after->cell[B].n, nB - 1, "B lost a side");
  CHECK_EQ_INT(after->cell[C].n, nC + 1, "C gained a side");
  CHECK_EQ_INT(after->cell[D].n, nD + 1, "D gained a side");
  epi_mesh_free(after);
  epi_mesh_free(m);

  /* the square lattice's first splits: new neighbours, but no removal before them */
  p.K = 0.45;
  p.chi = 0.005;
  m = test_tissue(EPI_SCENE_CONFLUENT, 8, &p);
  memset(&st, 0, sizeof st);
  test_mc_run(m, &p, rng, 20, &st);
  /* (a removal accepted meanwhile may be followed by a counted formation: at most one
   * counted formation per removal) */
  CHECK(st.accepted[EPI_MOVE_SPLIT] >= 32 &&
            st.t1 + st.restored <= st.accepted[EPI_MOVE_COLLAPSE],
        "the lattice's %llu first splits are not counted: %llu T1s, %llu restores, %llu "
        "removals", (unsigned long long)st.accepted[EPI_MOVE_SPLIT], (unsigned long long)st.t1,
        (unsigned long long)st.restored, (unsigned long long)st.accepted[EPI_MOVE_COLLAPSE]);
  epi_mesh_free(m);

  /* the MC does T1s by itself in the soft regime (K below K0 = 0.302) */
  p.K = 0.2;
  p.chi = 0.03;
  m = test_tissue(EPI_SCENE_CONFLUENT, 8, &p);
  test_mc_run(m, &p, rng, 100, NULL);
  epi_mesh *ref = epi_mesh_clone(m);
  memset(&st, 0, sizeof st);
  test_mc_run(m, &p, rng, 2000, &st);
  long changes = neighbour_changes(ref, m);
  testlib_note("soft regime: %ld neighbour-pair changes in 2000 cycles (%llu removals, %llu formations)",
               changes, (unsigned long long)st.accepted[EPI_MOVE_COLLAPSE],
               (unsigned long long)st.accepted[EPI_MOVE_SPLIT]);
  CHECK(changes >= 20, "the soft tissue rearranges its neighbours (T1s)");
  testlib_note("soft regime: %llu T1s and %llu restores counted", (unsigned long long)st.t1,
               (unsigned long long)st.restored);
  /* every T1 needs a removal before it; the pair changes that remain are at most two per
   * T1 plus those of the removals not (yet) followed by a formation */
  CHECK(st.t1 >= 5 && st.t1 + st.restored <= st.accepted[EPI_MOVE_COLLAPSE],
        "T1s counted (%llu), at most one per removal (%llu removals, %llu restores)",
        (unsigned long long)st.t1, (unsigned long long)st.accepted[EPI_MOVE_COLLAPSE],
        (unsigned long long)st.restored);
  CHECK((long)st.t1 * 2 >= changes / 4,
        "the T1 count accounts for the neighbour changes (%llu T1s, %ld pair changes)",
        (unsigned long long)st.t1, changes);
  epi_mesh_free(ref);
  epi_mesh_free(m);
  gsl_rng_free(rng);
  return testlib_summary();
}
