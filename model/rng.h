/* rng.h - the random number generators a run may use (run.rng; docs/numerics.md, "The
 * re-baseline of 2026-12-15").
 *
 * taus2 (the default since 2026-12-15) is L'Ecuyer's maximally equidistributed combined
 * Tausworthe generator (period 2^88), the generator of issue 13's floor kernel; GSL draws a
 * uniform from it in ~4 ns on the development machine against ~10.5 ns for mt19937 (an MC
 * attempt draws 4-6, a basal step one Gaussian per ray).  mt19937 is the generator of every
 * run before that date, kept so that an old configuration can be rerun as it was
 * (`--set run.rng=mt19937`; the trajectories then still differ from the old program's in
 * the last bits of the displacement's arithmetic and in how a direction is drawn).
 * The generator's name is recorded in the configuration (PARAMS, provenance) and in every
 * checkpoint with its state.
 */
#ifndef EPI_RNG_H
#define EPI_RNG_H

#include <gsl/gsl_rng.h>

typedef enum { EPI_RNG_TAUS2 = 0, EPI_RNG_MT19937 = 1 } epi_rng_kind;

#define EPI_RNG_NKINDS 2
#define EPI_RNG_DEFAULT EPI_RNG_TAUS2 /* run.rng's default */

/* The name (GSL's, "taus2" / "mt19937"), or "?" for a kind out of range. */
const char *epi_rng_kind_name(epi_rng_kind k);
/* GSL's generator type of kind k, or NULL for a kind out of range. */
const gsl_rng_type *epi_rng_kind_type(epi_rng_kind k);
/* The kind of generator r (by its GSL name), or -1 for one that is not a run's kind. */
int epi_rng_kind_of(const gsl_rng *r);

#endif
