/* test_substrate_basal.c - stage 4: the basal-centre update dr_b/dt = F_p + s (r_a - r_b)
 * with F_p and r_a held fixed, against its closed forms:
 *   exact: r_b - r_a = F/s (1 - e^{-s t})            (to round-off, any dt)
 *   euler: r_b - r_a = F/s (1 - (1 - s dt)^n)
 *   s = 0: r_b = r_a + F t for both;
 * the restoring sign (an offset without traction decays), and wrapping across a periodic
 * seam (minimum image of r_b - r_a).  Only the mesh's centre arrays are used here.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "mesh.h"
#include "params.h"
#include "substrate.h"
#include "testlib.h"

enum { NC = 3 };

typedef struct {
  epi_mesh mesh;
  epi_cell cell[NC];
  double bx[NC], by[NC];
} fake_mesh;

static void fake_init(fake_mesh *f, epi_box box)
{
  memset(f, 0, sizeof *f);
  f->mesh.box = box;
  f->mesh.nc = NC;
  f->mesh.cell = f->cell;
  f->mesh.bx = f->bx;
  f->mesh.by = f->by;
}

/* Contours with tractions F_c = h0 pi eps_c (cos th_c, sin th_c) exactly. */
static void set_modes(epi_substrate *s, const epi_params *p, const double *eps,
                      const double *th)
{
  double *P = epi_substrate_rays_mut(s);
  for (int c = 0; c < NC; c++)
    for (int j = 0; j < p->m; j++)
      P[c * p->m + j] = p->A1 + eps[c] * cos(2 * M_PI * j / p->m - th[c]);
  epi_substrate_traction(s, p->h0);
}

static void run(epi_integrator integ, double s_stiff, double dt, int n)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.s = s_stiff;
  p.dt = dt;
  epi_substrate *s = epi_substrate_alloc(NC, p.m);
  double eps[NC] = {0.1, 0.2, 0.05}, th[NC] = {0.3, 2.0, -1.0};
  set_modes(s, &p, eps, th);
  fake_mesh f;
  epi_box open = {EPI_BOX_OPEN, 0, 0};
  fake_init(&f, open);
  for (int c = 0; c < NC; c++) {
    f.cell[c].ax = f.bx[c] = 1.5 * c;
    f.cell[c].ay = f.by[c] = -0.5 * c;
  }
  const double *fx = epi_substrate_traction_x(s), *fy = epi_substrate_traction_y(s);
  double worst = 0;
  for (int i = 1; i <= n; i++) {
    CHECK_EQ_INT(epi_substrate_basal_update(s, &f.mesh, &p, integ), 0, "update");
    double t = i * dt, g;
    if (s_stiff == 0) g = t;
    else if (integ == EPI_INTEGRATOR_EXACT) g = -expm1(-s_stiff * t) / s_stiff;
    else g = (1 - pow(1 - s_stiff * dt, i)) / s_stiff;
    for (int c = 0; c < NC; c++) {
      double ex = fx[c] * g, ey = fy[c] * g;
      double e = hypot(f.bx[c] - f.cell[c].ax - ex, f.by[c] - f.cell[c].ay - ey);
      double rel = e / hypot(ex, ey);
      if (rel > worst) worst = rel;
    }
  }
  CHECK(worst < 64 * n * DBL_EPSILON, "%s s=%g dt=%g: offset follows its closed form "
        "(worst relative error %.2e over %d steps)", epi_integrator_name(integ), s_stiff, dt,
        worst, n);
  epi_substrate_free(s);
}

static void test_restoring(void)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.s = 0.05;
  epi_substrate *s = epi_substrate_alloc(NC, p.m); /* all P = 0: no traction */
  epi_substrate_traction(s, p.h0);
  fake_mesh f;
  epi_box open = {EPI_BOX_OPEN, 0, 0};
  fake_init(&f, open);
  for (int c = 0; c < NC; c++) {
    f.cell[c].ax = c;
    f.bx[c] = c + 0.2;
  }
  for (int integ = 0; integ < 2; integ++) {
    for (int c = 0; c < NC; c++) f.bx[c] = c + 0.2;
    epi_substrate_basal_update(s, &f.mesh, &p, (epi_integrator)integ);
    double want = integ == EPI_INTEGRATOR_EXACT ? 0.2 * exp(-p.s) : 0.2 * (1 - p.s);
    CHECK_CLOSE(f.bx[1] - f.cell[1].ax, want, 1e-15, "%s: the spring pulls r_b back to r_a",
                epi_integrator_name((epi_integrator)integ));
  }
  epi_substrate_free(s);
}

static void test_seam(void)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.s = 0.01;
  epi_substrate *s = epi_substrate_alloc(NC, p.m);
  double eps[NC] = {0.3, 0.3, 0.3}, th[NC] = {0, M_PI, M_PI / 2};
  set_modes(s, &p, eps, th);
  fake_mesh f;
  epi_box per = {EPI_BOX_PERIODIC, 10, 8};
  fake_init(&f, per);
  /* r_a near the right seam, r_b just across it (offset -0.1 in minimum image) */
  double ax[NC] = {9.98, 0.01, 5}, ay[NC] = {4, 4, 7.99};
  for (int c = 0; c < NC; c++) {
    f.cell[c].ax = ax[c];
    f.cell[c].ay = ay[c];
    f.bx[c] = ax[c];
    f.by[c] = ay[c];
  }
  f.bx[0] = 0.05; /* = 10.05 - 10: offset +0.07 */
  for (int i = 0; i < 5; i++) epi_substrate_basal_update(s, &f.mesh, &p, EPI_INTEGRATOR_EXACT);
  int inside = 1;
  for (int c = 0; c < NC; c++)
    inside &= f.bx[c] >= 0 && f.bx[c] < per.lx && f.by[c] >= 0 && f.by[c] < per.ly;
  CHECK(inside, "basal centres wrapped into the box");
  double F = p.h0 * M_PI * 0.3, g = -expm1(-p.s * 5) / p.s;
  double d0 = f.bx[0] - f.cell[0].ax, d1 = f.bx[1] - f.cell[1].ax, d2 = f.by[2] - f.cell[2].ay, z = 0;
  epi_box_minimg(&per, &d0, &z);
  epi_box_minimg(&per, &d1, &z);
  epi_box_minimg(&per, &z, &d2);
  CHECK_CLOSE(d0, 0.07 * exp(-p.s * 5) + F * g, 1e-12, "offset across the seam (x)");
  CHECK_CLOSE(d1, -F * g, 1e-12, "offset across the seam (x, left)");
  CHECK_CLOSE(d2, F * g, 1e-12, "offset across the seam (y)");
  epi_substrate_free(s);
}

int main(void)
{
  run(EPI_INTEGRATOR_EXACT, 0.001, 1.0, 500);
  run(EPI_INTEGRATOR_EXACT, 0.5, 3.0, 50); /* s dt > 2: euler would blow up, exact is fine */
  run(EPI_INTEGRATOR_EULER, 0.001, 1.0, 500);
  run(EPI_INTEGRATOR_EULER, 0.2, 0.5, 100);
  run(EPI_INTEGRATOR_EXACT, 0.0, 1.0, 100);
  run(EPI_INTEGRATOR_EULER, 0.0, 1.0, 100);
  test_restoring();
  test_seam();
  return testlib_summary();
}
