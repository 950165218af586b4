/* instance.h - the id of one process of a run (types v2's `instance` field).
 *
 * run_id names a run (kept across a checkpoint and resume); the instance names the
 * process that publishes (sim_node) or asks (simctl), so that two processes that share a
 * run id - a resumed run while the old one still publishes, a copy started by mistake -
 * can be told apart.  16 hex digits from getrandom(): unique without coordination. */
#ifndef EPI_INSTANCE_H
#define EPI_INSTANCE_H

#include <stddef.h>

#define EPI_INSTANCE_LEN 17 /* 16 hex digits and the NUL */

/* Fill id (at least EPI_INSTANCE_LEN bytes) with a new instance id.  0, or -1 with a
 * message when the system's random source fails. */
int epi_instance_new(char *id, size_t len, char *err, size_t errlen);

#endif
