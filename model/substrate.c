#include "substrate.h"

#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cil.h"
#include "energy.h"

struct epi_substrate {
  size_t nc;
  int m;
  double *P;      /* [nc*m] ray lengths */
  double *Pnext;  /* [nc*m] output of contact inhibition, swapped with P */
  double *fx, *fy; /* [nc] traction F_p */
  epi_cil *cil;   /* workspace, also owns the cos/sin table of the ray angles */
};

const char *epi_integrator_name(epi_integrator k)
{
  switch (k) {
  case EPI_INTEGRATOR_EULER: return "euler";
  case EPI_INTEGRATOR_EXACT: return "exact";
  }
  return "?";
}

int epi_integrator_parse(const char *name, epi_integrator *k)
{
  if (!name) return -1;
  if (strcmp(name, "euler") == 0) {
    *k = EPI_INTEGRATOR_EULER;
    return 0;
  }
  if (strcmp(name, "exact") == 0) {
    *k = EPI_INTEGRATOR_EXACT;
    return 0;
  }
  return -1;
}

epi_substrate *epi_substrate_alloc(size_t nc, int m)
{
  if (m < 3 || m > EPI_CIL_MAX_M) return NULL;
  epi_substrate *s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->nc = nc;
  s->m = m;
  size_t nr = (nc ? nc : 1) * (size_t)m;
  s->P = calloc(nr, sizeof *s->P);
  s->Pnext = calloc(nr, sizeof *s->Pnext);
  s->fx = calloc(nc ? nc : 1, sizeof *s->fx);
  s->fy = calloc(nc ? nc : 1, sizeof *s->fy);
  s->cil = epi_cil_alloc(nc, m);
  if (!s->P || !s->Pnext || !s->fx || !s->fy || !s->cil) {
    epi_substrate_free(s);
    return NULL;
  }
  return s;
}

void epi_substrate_free(epi_substrate *s)
{
  if (!s) return;
  free(s->P);
  free(s->Pnext);
  free(s->fx);
  free(s->fy);
  epi_cil_free(s->cil);
  free(s);
}

static int bad(char *msg, size_t len, const char *field, double v, const char *allowed)
{
  if (msg && len) snprintf(msg, len, "params.%s = %g: %s", field, v, allowed);
  return EPI_EINVAL;
}

int epi_substrate_check_params(const epi_params *p, epi_integrator integ, char *msg,
                               size_t msglen)
{
  const struct { const char *name; double v; } nn[] = {
    {"gamma", p->gamma}, {"rho", p->rho}, {"h0", p->h0}, {"s", p->s}, {"A1", p->A1},
    {"dt", p->dt}, {"c", p->c}};
  for (size_t i = 0; i < sizeof nn / sizeof nn[0]; i++)
    if (!(nn[i].v >= 0) || !isfinite(nn[i].v))
      return bad(msg, msglen, nn[i].name, nn[i].v, "must be finite and >= 0");
  if (p->m < 3 || p->m > EPI_CIL_MAX_M)
    return bad(msg, msglen, "m", p->m, "must be an integer in [3, 1024]");
  if (integ == EPI_INTEGRATOR_EULER && p->gamma * p->dt >= 2)
    return bad(msg, msglen, "gamma", p->gamma,
               "gamma * dt must be < 2 for substrate.integrator = euler (unstable); "
               "use a smaller gamma or dt, or the exact integrator");
  if (integ == EPI_INTEGRATOR_EULER && p->s * p->dt >= 2)
    return bad(msg, msglen, "s", p->s,
               "s * dt must be < 2 for substrate.integrator = euler (unstable); "
               "use a smaller s or dt, or the exact integrator");
  if (integ != EPI_INTEGRATOR_EULER && integ != EPI_INTEGRATOR_EXACT) {
    if (msg && msglen)
      snprintf(msg, msglen, "substrate.integrator = %d: allowed are euler, exact", (int)integ);
    return EPI_EINVAL;
  }
  return 0;
}

/* Both integrators as P <- A1 + (P - A1) a + sigma N(0,1) (see substrate.h). */
static void relax_coefficients(const epi_params *p, epi_integrator integ, double *a,
                               double *sigma)
{
  const double g = p->gamma, dt = p->dt;
  if (integ == EPI_INTEGRATOR_EXACT) {
    *a = exp(-g * dt);
    /* (1 - e^{-2 g dt}) / (2 g) -> dt as g -> 0; expm1 keeps small g dt accurate */
    double var = g > 0 ? -expm1(-2.0 * g * dt) / (2.0 * g) : dt;
    *sigma = p->rho * sqrt(var);
  } else {
    *a = 1.0 - g * dt;
    *sigma = p->rho * sqrt(dt);
  }
}

void epi_substrate_relax(epi_substrate *s, const epi_params *p, epi_integrator integ,
                         gsl_rng *rng)
{
  double a, sigma;
  relax_coefficients(p, integ, &a, &sigma);
  const double A1 = p->A1;
  const size_t nr = s->nc * (size_t)s->m;
  double *P = s->P;
  if (sigma > 0) {
    for (size_t i = 0; i < nr; i++) {
      double v = A1 + (P[i] - A1) * a + gsl_ran_gaussian_ziggurat(rng, sigma);
      P[i] = v > 0 ? v : 0;
    }
  } else {
    for (size_t i = 0; i < nr; i++) {
      double v = A1 + (P[i] - A1) * a;
      P[i] = v > 0 ? v : 0;
    }
  }
}

int epi_substrate_contact(epi_substrate *s, const epi_box *box, const double *cx,
                          const double *cy)
{
  int rc = epi_cil_apply(s->cil, box, s->nc, cx, cy, s->P, s->Pnext);
  if (rc) return rc;
  double *t = s->P;
  s->P = s->Pnext;
  s->Pnext = t;
  return EPI_OK;
}

void epi_substrate_traction(epi_substrate *s, double h0)
{
  const int m = s->m;
  const double *cs = s->cil->cosj, *sn = s->cil->sinj;
  const double scale = h0 * (2.0 * M_PI / m);
  for (size_t c = 0; c < s->nc; c++) {
    const double *P = s->P + c * m;
    double x = 0, y = 0;
    for (int j = 0; j < m; j++) {
      x += P[j] * cs[j];
      y += P[j] * sn[j];
    }
    s->fx[c] = scale * x;
    s->fy[c] = scale * y;
  }
}

int epi_substrate_basal_update(epi_substrate *s, epi_mesh *mesh, const epi_params *p,
                               epi_integrator integ)
{
  if (!mesh->bx || !mesh->by || mesh->nc != s->nc) return EPI_EINVAL;
  const double k = p->s, dt = p->dt;
  /* exact: d(t+dt) = d e^{-k dt} + F (1 - e^{-k dt}) / k with d = r_b - r_a, which is
   * r_a + F/k + (r_b - r_a - F/k) e^{-k dt} written so that k = 0 gives r_b += F dt. */
  double decay, gain;
  if (integ == EPI_INTEGRATOR_EXACT) {
    decay = exp(-k * dt);
    gain = k > 0 ? -expm1(-k * dt) / k : dt;
  } else {
    decay = 1.0 - k * dt;
    gain = dt;
  }
  for (size_t c = 0; c < s->nc; c++) {
    double dx = mesh->bx[c] - mesh->cell[c].ax, dy = mesh->by[c] - mesh->cell[c].ay;
    epi_box_minimg(&mesh->box, &dx, &dy);
    double x = mesh->cell[c].ax + dx * decay + s->fx[c] * gain;
    double y = mesh->cell[c].ay + dy * decay + s->fy[c] * gain;
    epi_box_wrap(&mesh->box, &x, &y);
    mesh->bx[c] = x;
    mesh->by[c] = y;
  }
  return EPI_OK;
}

int epi_substrate_step(epi_substrate *s, epi_mesh *mesh, const epi_params *p,
                       epi_integrator integ, gsl_rng *rng)
{
  if (!mesh->bx || !mesh->by || mesh->nc != s->nc || p->m != s->m) return EPI_EINVAL;
  if (epi_substrate_check_params(p, integ, NULL, 0)) return EPI_EINVAL;
  epi_substrate_relax(s, p, integ, rng);
  int rc = epi_substrate_contact(s, &mesh->box, mesh->bx, mesh->by);
  if (rc) return rc;
  epi_substrate_traction(s, p->h0);
  rc = epi_substrate_basal_update(s, mesh, p, integ);
  if (rc) return rc;
  epi_mesh_cache_refresh(mesh, p);
  return EPI_OK;
}

int epi_substrate_m(const epi_substrate *s) { return s->m; }
size_t epi_substrate_ncells(const epi_substrate *s) { return s->nc; }
const double *epi_substrate_rays(const epi_substrate *s) { return s->P; }
const double *epi_substrate_traction_x(const epi_substrate *s) { return s->fx; }
const double *epi_substrate_traction_y(const epi_substrate *s) { return s->fy; }
const double *epi_substrate_cos(const epi_substrate *s) { return s->cil->cosj; }
const double *epi_substrate_sin(const epi_substrate *s) { return s->cil->sinj; }
size_t epi_substrate_retracted(const epi_substrate *s) { return s->cil->n_retracted; }
double *epi_substrate_rays_mut(epi_substrate *s) { return s->P; }
