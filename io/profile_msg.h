/* profile_msg.h - reading a PROFILE (lcmtypes/profile_t.lcm, version 3) by name.
 *
 * Version 3 carries the per-row profile as named columns (value[c * nrows + r - 1]) and the
 * per-tissue numbers as named scalars, so readers ask for what they plot by name and a
 * profile without that column (an older analysis_node, a version-1 message without the
 * Fig. 4e errors) simply lacks it.  epi_profile_msg_from_v2 is the conversion that
 * io/msg_decode.h applies to messages of versions 1 and 2.
 */
#ifndef EPI_PROFILE_MSG_H
#define EPI_PROFILE_MSG_H

#include <stddef.h>

#include "epi_profile_t.h"
#include "epi_profile_v2_t.h"

/* Column `name` (nrows values, row 1 first), or NULL when the profile has none. */
const double *epi_profile_msg_column(const epi_profile_t *p, const char *name);
/* The scalar `name` into *v: 0, or -1 (and *v NaN) when the profile has none. */
int epi_profile_msg_scalar(const epi_profile_t *p, const char *name, double *v);
/* 0 when the lengths agree (nrows >= 0, nvalues = ncols * nrows), else -1 and a reason. */
int epi_profile_msg_check(const epi_profile_t *p, char *err, size_t errlen);
/* The version-3 message of a version-2 one (a version-1 one arrives as version 2 with
 * nshape 0: it then has no Fig. 4e columns), allocated field by field with malloc so that
 * epi_profile_t_decode_cleanup releases it; the columns keep their version-2 names and
 * order (profile.csv's), units "" (version 2 carried none).  0, or -1 when out of memory
 * (nothing to release then). */
int epi_profile_msg_from_v2(const epi_profile_v2_t *o, epi_profile_t *p);

#endif
