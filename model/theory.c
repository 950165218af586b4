#include "theory.h"

#include <math.h>

double epi_theory_eta(int n)
{
  if (n < 3) return NAN;
  return 0.25 * n / tan(M_PI / n);
}

double epi_theory_eta_effective(double q)
{
  return q > 0.0 ? 36.0 / (q * q) : NAN;
}

double epi_theory_k0(double eta, double J, double lambda, double a0, double zeta)
{
  if (!(eta > 0.0 && a0 > 0.0 && zeta > 0.0)) return NAN;
  return sqrt(eta / (4.0 * a0 * zeta)) * J - 2.0 * lambda * a0 * eta * (zeta - 1.0);
}

double epi_theory_k0_hexagon(double J, double lambda, double a0, double zeta)
{
  return epi_theory_k0(epi_theory_eta(6), J, lambda, a0, zeta);
}

double epi_theory_k0_effective(double q, double J, double lambda, double a0, double zeta)
{
  return epi_theory_k0(epi_theory_eta_effective(q), J, lambda, a0, zeta);
}
