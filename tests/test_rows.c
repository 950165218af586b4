/* test_rows.c - rows from the free edge, directions, Eq. 26 and orientation (model/rows.h).
 *
 *  - a hand-built 5x5 square island: rows 1/2/3 with 16/8/1 cells (only edge neighbours
 *    count, corners are row 1), r_hat from the island centre;
 *  - seven hexagons: the centre is row 2, the ring row 1, r_hat along the centre lines;
 *  - a stripe 4 cells around and 5 rows high: rows 1,2,3,2,1 and r_hat = +-y;
 *  - a periodic tiling: no free edge, every row 0;
 *  - sigma is the cumulative sum of Tr; row means skip NaN;
 *  - the long axis and cos 2 theta, |cos theta| of rotated rectangles and an elongated
 *    hexagon; isotropic shapes have no axis.
 */
#include <math.h>
#include <stdlib.h>

#include "geometry.h"
#include "rows.h"
#include "test_tension_meshes.h"
#include "testlib.h"

static void test_square_island(const epi_params *p)
{
  epi_mesh *m = square_grid(5, 5, EPI_BOX_OPEN, p);
  epi_rows *r = epi_rows_alloc(m->nc);
  CHECK(epi_rows_compute(r, m) == 0, "rows computed");
  CHECK_EQ_INT(r->nrows, 3, "5x5 island: 3 rows");
  int count[4] = {0};
  for (int j = 0; j < 5; j++)
    for (int i = 0; i < 5; i++) {
      int want = 1 + (int)fmin(fmin(i, 4 - i), fmin(j, 4 - j));
      int got = r->row[i + 5 * j];
      CHECK_EQ_INT(got, want, "cell (%d,%d) row", i, j);
      if (got >= 0 && got <= 3) count[got]++;
    }
  CHECK_EQ_INT(count[1], 16, "row 1 cells");
  CHECK_EQ_INT(count[2], 8, "row 2 cells");
  CHECK_EQ_INT(count[3], 1, "row 3 cells");
  CHECK_CLOSE(r->cx, 2.5, 1e-12, "island centre x");
  CHECK_CLOSE(r->cy, 2.5, 1e-12, "island centre y");
  /* corner (0,0): centre (0.5,0.5) -> r_hat = (-1,-1)/sqrt 2; edge middle (4,2): (+1, 0) */
  CHECK_CLOSE(r->rx[0], -M_SQRT1_2, 1e-12, "corner r_hat x");
  CHECK_CLOSE(r->ry[0], -M_SQRT1_2, 1e-12, "corner r_hat y");
  CHECK_CLOSE(r->rx[4 + 5 * 2], 1.0, 1e-12, "right edge r_hat x");
  CHECK_CLOSE(r->ry[4 + 5 * 2], 0.0, 1e-12, "right edge r_hat y");
  CHECK_CLOSE(hypot(r->rx[12], r->ry[12]), 0.0, 0.0, "the centre cell has no direction");

  /* per-row means and Eq. 26 */
  double q[25], mean[3], sigma[3];
  int cnt[3];
  for (size_t c = 0; c < 25; c++) q[c] = 10.0 * r->row[c] + (c == 0 ? NAN : 0.0);
  epi_rows_mean(r, q, mean, cnt);
  CHECK_EQ_INT(cnt[0], 15, "NaN cells are skipped");
  CHECK_CLOSE(mean[0], 10.0, 1e-12, "row 1 mean");
  CHECK_CLOSE(mean[2], 30.0, 1e-12, "row 3 mean");
  const double tr[3] = {0.5, 0.25, -0.125};
  epi_rows_cumsum(tr, 3, sigma);
  CHECK_CLOSE(sigma[0], 0.5, 0, "sigma(1) = Tr(1)");
  CHECK_CLOSE(sigma[1], 0.75, 0, "sigma(2) = Tr(1) + Tr(2)");
  CHECK_CLOSE(sigma[2], 0.625, 0, "sigma(3)");
  epi_rows_free(r);
  epi_mesh_free(m);
}

static void test_hex_island(const epi_params *p)
{
  epi_mesh *m = hex_island7(0.62, p);
  char msg[256];
  CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "seven-hexagon island valid: %s", msg);
  epi_rows *r = epi_rows_alloc(1); /* grows on demand */
  epi_rows_compute(r, m);
  CHECK_EQ_INT(r->nrows, 2, "7 hexagons: 2 rows");
  CHECK_EQ_INT(r->row[0], 2, "centre hexagon is row 2");
  for (int k = 1; k <= 6; k++) {
    CHECK_EQ_INT(r->row[k], 1, "ring hexagon %d is row 1", k);
    double t = (k - 1) * M_PI / 3.0;
    CHECK_CLOSE(r->rx[k], cos(t), 1e-9, "ring hexagon %d r_hat x", k);
    CHECK_CLOSE(r->ry[k], sin(t), 1e-9, "ring hexagon %d r_hat y", k);
  }
  epi_rows_free(r);
  epi_mesh_free(m);
}

static void test_stripe_and_periodic(const epi_params *p)
{
  epi_mesh *m = square_grid(4, 5, EPI_BOX_STRIPE, p);
  char msg[256];
  CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "stripe valid: %s", msg);
  epi_rows *r = epi_rows_alloc(m->nc);
  epi_rows_compute(r, m);
  CHECK_EQ_INT(r->nrows, 3, "stripe of 5 rows: rows 1..3");
  const int want[5] = {1, 2, 3, 2, 1};
  for (int j = 0; j < 5; j++)
    for (int i = 0; i < 4; i++) {
      int c = i + 4 * j;
      CHECK_EQ_INT(r->row[c], want[j], "stripe cell (%d,%d) row", i, j);
      if (j != 2) CHECK_CLOSE(r->ry[c], j > 2 ? 1.0 : -1.0, 0, "stripe (%d,%d) edge normal", i, j);
      CHECK_CLOSE(r->rx[c], 0.0, 0, "stripe normal has no x part");
    }
  epi_mesh_free(m);

  const double l0 = sqrt(2.0 * p->a0 / (3.0 * sqrt(3.0)));
  m = hex_periodic(4, 4, l0, p);
  epi_rows_compute(r, m);
  CHECK_EQ_INT(r->nrows, 0, "periodic tiling has no rows");
  int any = 0;
  for (size_t c = 0; c < m->nc; c++) any |= r->row[c] != 0 || r->rx[c] != 0.0 || r->ry[c] != 0.0;
  CHECK(!any, "periodic tiling: every cell row 0 without a direction");
  epi_rows_free(r);
  epi_mesh_free(m);
}

/* Rectangle w x h centred at (cx, cy), rotated by alpha, CCW. */
static void rectangle(double w, double h, double alpha, double cx, double cy, double *x, double *y)
{
  const double u[4] = {-0.5, 0.5, 0.5, -0.5}, v[4] = {-0.5, -0.5, 0.5, 0.5};
  for (int k = 0; k < 4; k++) {
    double px = u[k] * w, py = v[k] * h;
    x[k] = cx + px * cos(alpha) - py * sin(alpha);
    y[k] = cy + px * sin(alpha) + py * cos(alpha);
  }
}

static void test_orientation(void)
{
  const double alphas[] = {0.0, 0.3, 1.0, M_PI / 2, -1.2, 2.8};
  const double betas[] = {0.0, 0.7, -2.0};
  for (size_t a = 0; a < sizeof alphas / sizeof *alphas; a++) {
    double x[4], y[4], aspect;
    rectangle(2.0, 0.5, alphas[a], 3.0, -1.0, x, y);
    double phi = epi_polygon_long_axis(x, y, 4, &aspect);
    CHECK_CLOSE(aspect, 4.0, 1e-9, "2 x 0.5 rectangle aspect = 4 (alpha %.2f)", alphas[a]);
    /* axes are defined mod pi */
    CHECK_CLOSE(cos(2.0 * (phi - alphas[a])), 1.0, 1e-12, "long axis at alpha = %.2f (got %.4f)",
                alphas[a], phi);
    for (size_t b = 0; b < sizeof betas / sizeof *betas; b++) {
      double c2, ac;
      epi_polygon_orientation(x, y, 4, cos(betas[b]), sin(betas[b]), &c2, &ac);
      CHECK_CLOSE(c2, cos(2.0 * (alphas[a] - betas[b])), 1e-12, "cos 2theta, alpha %.2f beta %.2f",
                  alphas[a], betas[b]);
      CHECK_CLOSE(ac, fabs(cos(alphas[a] - betas[b])), 1e-12, "|cos theta|, alpha %.2f beta %.2f",
                  alphas[a], betas[b]);
    }
  }
  /* aligned with r_hat: +1; perpendicular: -1 */
  double x[6], y[6], c2, ac;
  rectangle(1.5, 0.6, 0.0, 0, 0, x, y);
  epi_polygon_orientation(x, y, 4, 1.0, 0.0, &c2, &ac);
  CHECK_CLOSE(c2, 1.0, 1e-12, "aligned rectangle: cos 2theta = 1");
  epi_polygon_orientation(x, y, 4, 0.0, -1.0, &c2, &ac);
  CHECK_CLOSE(c2, -1.0, 1e-12, "perpendicular rectangle: cos 2theta = -1");
  CHECK_CLOSE(ac, 0.0, 1e-12, "perpendicular rectangle: |cos theta| = 0");
  /* a hexagon stretched by 1.5 along 40 degrees */
  const double g = 40.0 * M_PI / 180.0;
  for (int k = 0; k < 6; k++) {
    double t = k * M_PI / 3.0, px = 1.5 * cos(t), py = sin(t);
    x[k] = px * cos(g) - py * sin(g);
    y[k] = px * sin(g) + py * cos(g);
  }
  double aspect = epi_polygon_orientation(x, y, 6, 1.0, 0.0, &c2, &ac);
  CHECK_CLOSE(aspect, 1.5, 1e-9, "stretched hexagon aspect 1.5");
  CHECK_CLOSE(c2, cos(2 * g), 1e-12, "stretched hexagon cos 2theta");
  /* isotropic: a square and a regular hexagon have no long axis */
  rectangle(1.0, 1.0, 0.4, 0, 0, x, y);
  epi_polygon_orientation(x, y, 4, 1.0, 0.0, &c2, &ac);
  CHECK(isnan(c2) && isnan(ac), "a square has no long axis (NaN, skipped in averages)");
}

int main(void)
{
  epi_params p;
  epi_params_set_defaults(&p);
  test_square_island(&p);
  test_hex_island(&p);
  test_stripe_and_periodic(&p);
  test_orientation();
  return testlib_summary();
}
