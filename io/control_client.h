/* control_client.h - asking a sim_node over <prefix>CONTROL, the way simctl does.
 *
 * A request (epi.control_t) names its run and instance, a client name and a request id that
 * sim_node echoes in its epi.reply_t on <prefix>REPLY; every client sees every reply, so it
 * keeps the ones with its client name and request id.  simctl and analysis_node (which asks
 * for the parameters in force when it starts late: a `get` of everything) both build their
 * requests and match the replies here.
 */
#ifndef EPI_CONTROL_CLIENT_H
#define EPI_CONTROL_CLIENT_H

#include <stddef.h>
#include <stdint.h>

#include "control_request.h" /* epi_control_request_id, epi_control_client_name */
#include "epi_control_t.h"
#include "epi_params_t.h"
#include "epi_reply_t.h"

/* q set to the request COMMAND [NAME] for run_id / instance ("" = any process of the run)
 * from client, with a fresh request id and the wall time; every string is borrowed. */
void epi_control_request(epi_control_t *q, const char *command, const char *name,
                         const char *run_id, const char *instance, const char *client);

/* Whether reply r answers the request (request_id, client). */
int epi_control_reply_matches(const epi_reply_t *r, int64_t request_id, const char *client);

/* A reply to a `get` of everything (name "") carries what PARAMS carries: the revision in
 * force, the numeric keys and per-cell values as names and values, and the effective
 * configuration as YAML (in `reason`).  p is set to that PARAMS message (strings and arrays
 * borrowed from r; cycle = the reply's).  0, or -1 when r is not such a reply (refused, or
 * no YAML). */
int epi_control_reply_as_params(const epi_reply_t *r, epi_params_t *p);

#endif
