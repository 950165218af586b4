/* energy_terms.h - operations over every registered energy term (terms/registry.h).
 *
 * The sums are inline and unrolled at compile time over the registry, so the MC's hot path
 * pays nothing for the table: epi_terms_energy is the same arithmetic as writing the terms
 * out by hand, in registry order (the order of the rounding).  Coupling terms (the spring)
 * enter only when has_basal.  A term's parameters are passed as the scope of its list says:
 * CELL from the cell (epi_term_cell), TISSUE from epi_params.
 *
 * Single terms by index (epi_term_id) are for the generic test and the docs, not the hot path.
 */
#ifndef EPI_ENERGY_TERMS_H
#define EPI_ENERGY_TERMS_H

#include "params.h"
#include "ring_measure.h"

/* The argument list of a term's functions after the fixed ones: ", tc->J", ", p->lambda, p->a0".
 * Expands in a scope where tc (const epi_term_cell *) and p (const epi_params *) exist. */
#define EPI_TERM_ARG(name, scope, ...) , EPI_TERM_ARG_##scope(name)
#define EPI_TERM_ARG_CELL(name) tc->name
#define EPI_TERM_ARG_TISSUE(name) p->name
#define EPI_TERM_ARGS(term) EPI_TERM_PARAMS_##term(EPI_TERM_ARG)

/* E_i: the sum of the terms' energies from the measures of the cell's ring. */
static inline double epi_terms_energy(const epi_ring_measures *m, const epi_term_cell *tc,
                                      const epi_params *p, int has_basal)
{
  /* -0.0, not 0.0: it is the identity of IEEE addition (-0.0 + x == x for every x, +0.0 and
   * NaN included; 0.0 + -0.0 is +0.0), so the compiler drops the first addition and the sum
   * is the hand-written one: on displacements the table then costs no instruction
   * (docs/performance.md, "Cost of the term table").  The sum equals 0.0's bit for bit
   * but when every term is -0.0 (then it is -0.0, not +0.0: equal energies all the same). */
  double e = -0.0;
#define EPI_TERM_ADD_ENERGY(term, unused) e += epi_term_##term##_energy(m, tc EPI_TERM_ARGS(term));
  EPI_TERMS_APICAL(EPI_TERM_ADD_ENERGY, _)
  if (has_basal) {
    EPI_TERMS_COUPLING(EPI_TERM_ADD_ENERGY, _)
  }
#undef EPI_TERM_ADD_ENERGY
  return e;
}

/* dE_i/dr_k added into gx[k], gy[k], term by term in registry order. */
static inline void epi_terms_gradient(const epi_ring_view *r, const epi_term_cell *tc,
                                      const epi_params *p, int has_basal, double *gx, double *gy)
{
#define EPI_TERM_ADD_GRADIENT(term, unused) \
  epi_term_##term##_gradient(r, tc EPI_TERM_ARGS(term), gx, gy);
  EPI_TERMS_APICAL(EPI_TERM_ADD_GRADIENT, _)
  if (has_basal) {
    EPI_TERMS_COUPLING(EPI_TERM_ADD_GRADIENT, _)
  }
#undef EPI_TERM_ADD_GRADIENT
}

/* The energy one edge of length l owns in this cell (shared: a cell across it), and its
 * derivative in l (the edge's own line tension in this cell). */
static inline double epi_terms_edge(double l, int shared, const epi_term_cell *tc,
                                    const epi_params *p, int has_basal)
{
  double e = 0.0;
#define EPI_TERM_ADD_EDGE(term, unused) e += epi_term_##term##_edge(l, shared, tc EPI_TERM_ARGS(term));
  EPI_TERMS_APICAL(EPI_TERM_ADD_EDGE, _)
  if (has_basal) {
    EPI_TERMS_COUPLING(EPI_TERM_ADD_EDGE, _)
  }
#undef EPI_TERM_ADD_EDGE
  return e;
}

static inline double epi_terms_edge_tension(double l, int shared, const epi_term_cell *tc,
                                            const epi_params *p, int has_basal)
{
  double t = 0.0;
#define EPI_TERM_ADD_TENSION(term, unused) \
  t += epi_term_##term##_edge_tension(l, shared, tc EPI_TERM_ARGS(term));
  EPI_TERMS_APICAL(EPI_TERM_ADD_TENSION, _)
  if (has_basal) {
    EPI_TERMS_COUPLING(EPI_TERM_ADD_TENSION, _)
  }
#undef EPI_TERM_ADD_TENSION
  return t;
}

/* ---- single terms, by index -------------------------------------------------------------- */

typedef enum {
#define EPI_TERM_ENUM(term, unused) EPI_TERM_ID_##term,
  EPI_TERMS(EPI_TERM_ENUM, _)
#undef EPI_TERM_ENUM
  EPI_NTERMS
} epi_term_id;

#define EPI_TERM_MAX_PARAMS 8

typedef struct {
  const char *name;     /* "adhesion" */
  int coupling;         /* 1: enters only with basal centres */
  int nparams;
  const char *param[EPI_TERM_MAX_PARAMS]; /* "J": the schema's params.J */
} epi_term_info;

/* Term t (0 .. EPI_NTERMS-1), or NULL. */
const epi_term_info *epi_term_info_at(int t);
/* Term t's energy, gradient (added), edge energy and edge tension, as above. */
double epi_term_energy(int t, const epi_ring_measures *m, const epi_term_cell *tc,
                       const epi_params *p);
void epi_term_gradient(int t, const epi_ring_view *r, const epi_term_cell *tc,
                       const epi_params *p, double *gx, double *gy);
double epi_term_edge(int t, double l, int shared, const epi_term_cell *tc, const epi_params *p);
double epi_term_edge_tension(int t, double l, int shared, const epi_term_cell *tc,
                             const epi_params *p);

#endif
