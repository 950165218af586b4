/* test_theory.c - Eq. 24 (model/theory.h) against hand values (../shared/MODEL.md):
 * eta_n for triangle, square, pentagon, hexagon; the hexagon line K0 = 0.806 J, 0.302 at
 * J = 0.375; eta_eff of the regular hexagon's shape index; K0_eff = 3 J / q = 0.733 J for q = 4.09; the confluence term; bad input. */
#include <math.h>

#include "testlib.h"
#include "theory.h"

int main(void)
{
  CHECK_CLOSE(epi_theory_eta(3), 0.433, 5e-4, "eta_3 %.4f", epi_theory_eta(3));
  CHECK_CLOSE(epi_theory_eta(4), 1.0, 1e-12, "eta_4 %.4f", epi_theory_eta(4));
  CHECK_CLOSE(epi_theory_eta(5), 1.720, 5e-4, "eta_5 %.4f", epi_theory_eta(5));
  CHECK_CLOSE(epi_theory_eta(6), 2.598, 5e-4, "eta_6 %.4f", epi_theory_eta(6));
  /* a regular n-gon has P^2 / a = 4 n tan(pi/n) = n^2 / eta_n, so the hexagon's own shape
   * index 6 l / sqrt(3 sqrt(3) l^2 / 2) gives back eta_6 */
  const double qhex = 6.0 / sqrt(1.5 * sqrt(3.0));
  CHECK_CLOSE(qhex, 3.7224, 1e-4, "hexagon shape index %.4f", qhex);
  CHECK_CLOSE(epi_theory_eta_effective(qhex), epi_theory_eta(6), 1e-12,
              "eta_eff of the regular hexagon is eta_6");

  const double J = 0.375, lambda = 0.5;
  double k = epi_theory_k0_hexagon(J, lambda, 1.0, 1.0);
  CHECK_CLOSE(k, 0.302, 5e-4, "K0_hex(J = 0.375) = %.4f", k);
  CHECK_CLOSE(k / J, 0.806, 5e-4, "K0_hex / J = %.4f", k / J);
  double ke = epi_theory_k0_effective(4.09, J, lambda, 1.0, 1.0);
  CHECK_CLOSE(ke / J, 0.733, 5e-4, "K0_eff(q = 4.09) / J = %.4f", ke / J);
  CHECK_CLOSE(ke, 3.0 * J / 4.09, 1e-14, "K0_eff = 3 J / q at zeta = 1");
  /* a0 zeta scales the first term; zeta != 1 adds -2 lambda a0 eta (zeta - 1) */
  double kz = epi_theory_k0(2.0, 0.4, 0.5, 2.0, 0.8);
  CHECK_CLOSE(kz, sqrt(2.0 / (4.0 * 2.0 * 0.8)) * 0.4 - 2.0 * 0.5 * 2.0 * 2.0 * (0.8 - 1.0), 1e-14,
              "confluence term (%.6f)", kz);
  CHECK_CLOSE(epi_theory_k0_effective(4.0, 0.3, 0.5, 1.0, 1.2),
              3.0 * 0.3 / (4.0 * sqrt(1.2)) - 2.0 * 0.5 * (36.0 / 16.0) * 0.2, 1e-14,
              "K0_eff at zeta = 1.2 keeps the confluence term with eta_eff");
  CHECK(isnan(epi_theory_eta(2)) && isnan(epi_theory_eta_effective(0.0)) &&
            isnan(epi_theory_k0(2.598, J, lambda, 0.0, 1.0)) &&
            isnan(epi_theory_k0_effective(-1.0, J, lambda, 1.0, 1.0)),
        "undefined inputs give NaN");
  return testlib_summary();
}
