/* profile_pub.h - the PROFILE message (lcmtypes/profile_t.lcm, version 3) of the averages:
 * profile.csv's columns by name, in its order, and summary.yaml's per-tissue numbers as
 * named scalars (NAME, NAME_sem, NAME_tau_int as the table of observables.h gives them;
 * the maps over polygon classes are in summary.yaml only). */
#ifndef EPI_ANALYSIS_PROFILE_PUB_H
#define EPI_ANALYSIS_PROFILE_PUB_H

#include "analysis.h"
#include "epi_profile_t.h"

/* Fill prof from R (arrays and names malloc'ed; the caller sets utime, run_id, instance,
 * seq, dropped).  Returns 0, or -1 when out of memory (nothing to release then). */
int analysis_profile_fill(const analysis_result *R, epi_profile_t *prof);
void analysis_profile_release(epi_profile_t *prof);

#endif
