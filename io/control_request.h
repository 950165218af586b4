/* control_request.h - one CONTROL request (epi.control_t) from a command and its arguments,
 * as simctl's command line gives them and view_node's widgets do: one encoding of the
 * commands for every client, so that a widget sends exactly what `simctl` sends.
 *
 *   set NAME VALUE | get [NAME] | pause | resume | step N | checkpoint NAME | stop
 *
 * The request is checked only as far as a client can (the arguments' count, N a whole
 * number >= 1, NAME of a checkpoint a bare file name); the values themselves are validated
 * by sim_node, which is the authority on what it accepts (docs/control.md). */
#ifndef EPI_CONTROL_REQUEST_H
#define EPI_CONTROL_REQUEST_H

#include <stddef.h>
#include <stdint.h>

#include "epi_control_t.h"

/* Fill q's command, name, value, count and path from cmd and its nargs arguments (the
 * strings are pointed to, not copied: they must outlive q); every other field is zeroed
 * ("" for strings) for the caller to address (run_id, instance), number (seq, request_id)
 * and sign (client, utime).  0, or -1 with a message such as "set needs NAME VALUE". */
int epi_control_request_fill(epi_control_t *q, const char *cmd, int nargs, char *const *args,
                             char *err, size_t errlen);

/* A request id unlikely to be reused by this or another client: the time in ns with the
 * process id in the high bits, >= 0. */
int64_t epi_control_request_id(void);

/* The client name of this process: "<tool>-<host>-<pid>" (replies echo it). */
void epi_control_client_name(const char *tool, char *buf, size_t len);

#endif
