/* registry.h - the energy terms of E_i (Eq. 7), one file each in model/terms/.
 *
 * A term is a header NAME.h that defines, with the functions of adhesion.h as the pattern:
 *   EPI_TERM_PARAMS_NAME(P)   its parameters, P(name, scope, default, min, max, min_open,
 *                             live, help) each: they become fields of epi_params (params.h),
 *                             rows params.<name> of the configuration schema (so YAML,
 *                             --set, --help-config, PARAMS and live `simctl set` know them)
 *                             and defaults (epi_params_set_defaults);
 *   epi_term_NAME_energy      from the ring's measures (ring_measure.h): the MC's hot path;
 *   epi_term_NAME_gradient    added into gx, gy for every ring vertex: the analytic tension;
 *   epi_term_NAME_edge, _edge_tension   the part one edge owns and its d/dl: the ablation
 *                             protocol's "own terms" (tension.h);
 * each taking the term's parameters, in the order of its list, after the fixed arguments.
 *
 * Registering it is one line below plus its #include: EPI_TERMS_APICAL for terms of the
 * apical layer alone, EPI_TERMS_COUPLING for terms that read the basal centre (they enter
 * only when the mesh has one).  The order of the lists is the order in which the energies are
 * summed (part of the rounding of E_i, so of the trajectories) and the order of the schema's
 * rows: apical terms, then chi and dr, then coupling terms (io/config_schema.c).
 * energy.h has the operations over all terms; tests/test_terms.c checks every registered one.
 */
#ifndef EPI_TERMS_REGISTRY_H
#define EPI_TERMS_REGISTRY_H

#include "adhesion.h"
#include "area.h"
#include "contractility.h"
#include "spring.h"

/* A build may register one more apical term from outside the tree: EPI_TERMS_EXTRA_HEADER
 * names its file, which defines EPI_TERMS_EXTRA_APICAL(X, arg) as its registry line (the
 * worked example of docs/contributing.md, built and tested in CI: tests/examples/).  The
 * shipped model has none. */
#ifdef EPI_TERMS_EXTRA_HEADER
#include EPI_TERMS_EXTRA_HEADER
#endif
#ifndef EPI_TERMS_EXTRA_APICAL
#define EPI_TERMS_EXTRA_APICAL(X, arg)
#endif

/* X(name, arg): arg is passed through (see EPI_TERMS_PARAMS). */
#define EPI_TERMS_APICAL(X, arg) \
  X(adhesion, arg)               \
  X(contractility, arg)          \
  X(area, arg)                   \
  EPI_TERMS_EXTRA_APICAL(X, arg)

#define EPI_TERMS_COUPLING(X, arg) \
  X(spring, arg)

#define EPI_TERMS(X, arg) EPI_TERMS_APICAL(X, arg) EPI_TERMS_COUPLING(X, arg)

/* Every parameter of the listed terms, P(name, scope, default, min, max, min_open, live,
 * help) each. */
#define EPI_TERM_PARAMS_OF(name, P) EPI_TERM_PARAMS_##name(P)
#define EPI_TERMS_APICAL_PARAMS(P) EPI_TERMS_APICAL(EPI_TERM_PARAMS_OF, P)
#define EPI_TERMS_COUPLING_PARAMS(P) EPI_TERMS_COUPLING(EPI_TERM_PARAMS_OF, P)
#define EPI_TERMS_PARAMS(P) EPI_TERMS(EPI_TERM_PARAMS_OF, P)

#endif
