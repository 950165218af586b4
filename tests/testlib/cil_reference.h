/* cil_reference.h - the contact inhibition routine as it was before the batched version of
 * issue 13 (model/cil.c at commit 7483a42), kept as the oracle for tests and benchmarks.
 *
 * Same contract as epi_cil_apply: reads P_in, writes P_out, fills w's statistics.  It uses
 * the workspace's grid with bins of twice the largest ray, a search per cell over the 3 x 3
 * block (every pair visited from both sides), then per ordered pair the cone of rays
 * (epi_cil_cone) and the branch-free distance filter, then per candidate the sector search
 * from the double-precision angle, the inside test and the sector walk (epi_cil_contains,
 * epi_cil_retract).  What it shares with epi_cil_apply is what issue 13 left unchanged:
 * the set-up (epi_cil_prepare: reaches, grid, bin order), the cone, the sector search and
 * the walk.  epi_cil_apply must give the same P_out bit for bit
 * (tests/test_cil_equivalence.c; bench_substrate times the two in alternation).
 */
#ifndef EPI_CIL_REFERENCE_H
#define EPI_CIL_REFERENCE_H

#include "cil.h"

int epi_cil_apply_reference(epi_cil *w, const epi_box *box, size_t nc, const double *cx,
                            const double *cy, const double *P_in, double *P_out);

#endif
