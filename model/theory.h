/* theory.h - the paper's mean-field boundary between the soft and hard regimes (Eq. 17-24),
 * for comparison with measured tissues (docs/figures.md, Fig. 2c).
 *
 * For a tissue of regular n-gons of area a0 zeta, the mean junctional tension vanishes at
 *   K0 = sqrt(eta / (4 a0 zeta)) J - 2 lambda a0 eta (zeta - 1),   eta_n = (n/4) cot(pi/n)
 * (Eq. 24; the hexagon line K0 = 0.806 J at zeta = 1).  A real packing is not regular: at
 * T = 0 the mean junction length is J / (2K) and, with six sides on average, <l> = <P>/6,
 * so the tissue's own shape index q = P / sqrt(a) stands for an effective eta_eff = 36 / q^2.
 * Put into the same Eq. 24 it gives K0_eff = 3 J / (q sqrt(a0 zeta)) at zeta = 1
 * (../shared/MODEL.md, "Theory to test against").
 */
#ifndef EPI_THEORY_H
#define EPI_THEORY_H

/* eta_n = (n/4) cot(pi/n), the perimeter-area factor of a regular n-gon (P^2 = n^2 a / eta);
 * NaN for n < 3. */
double epi_theory_eta(int n);

/* The shape factor that a packing of mean shape index q stands for: 36 / q^2 (NaN for q <= 0). */
double epi_theory_eta_effective(double q);

/* Eq. 24: K0 = sqrt(eta / (4 a0 zeta)) J - 2 lambda a0 eta (zeta - 1).  NaN unless eta, a0
 * and zeta are > 0. */
double epi_theory_k0(double eta, double J, double lambda, double a0, double zeta);

/* Eq. 24 for regular hexagons (eta_6 = 2.598). */
double epi_theory_k0_hexagon(double J, double lambda, double a0, double zeta);

/* Eq. 24 with eta_eff = 36 / q^2: 3 J / (q sqrt(a0 zeta)) - 2 lambda a0 (36 / q^2) (zeta - 1). */
double epi_theory_k0_effective(double q, double J, double lambda, double a0, double zeta);

#endif
