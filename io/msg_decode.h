/* msg_decode.h - decode STATE / PARAMS / CONTROL / REPLY bytes of either message version.
 *
 * Types v2 added `instance` (the process of a run) after run_id in all four types and the
 * named Monte Carlo counters at the end of state_t.  LCM refuses bytes whose fingerprint
 * is not the type's, so a log written before v2 would no longer decode; lcmtypes/legacy/
 * keeps the v1 definitions (same fingerprints: lcm-gen does not hash the struct name).
 *
 * These decoders check the bytes structurally first (wire_check.h), then decode a v2
 * message directly, and a v1 message as the v2 message it corresponds to: instance "" and,
 * for state_t, no counters.  (The v1 bytes are rewritten into v2 bytes - an empty string
 * after run_id, an empty counter array at the end - and handed to the v2 decoder, so
 * there is one decoder per type and no field-by-field copy to keep in step.)
 *
 * Return 0 with *msg decoded (release it with the type's epi_X_t_decode_cleanup), or -1
 * with a one-line reason (wrong fingerprint, damaged encoding, out of memory).  *version
 * (if not NULL) is set to 1 or 2.
 */
#ifndef EPI_MSG_DECODE_H
#define EPI_MSG_DECODE_H

#include <stddef.h>

#include "epi_control_t.h"
#include "epi_params_t.h"
#include "epi_profile_t.h"
#include "epi_reply_t.h"
#include "epi_state_t.h"

int epi_msg_decode_state(const void *buf, size_t len, epi_state_t *msg, int *version,
                         char *err, size_t errlen);
int epi_msg_decode_params(const void *buf, size_t len, epi_params_t *msg, int *version,
                          char *err, size_t errlen);
int epi_msg_decode_control(const void *buf, size_t len, epi_control_t *msg, int *version,
                           char *err, size_t errlen);
int epi_msg_decode_reply(const void *buf, size_t len, epi_reply_t *msg, int *version,
                         char *err, size_t errlen);
/* PROFILE: version 3 (named columns and scalars, profile_msg.h reads them by name) is
 * decoded directly; version 2 (`instance` after run_id, the Fig. 4e arrays at the end) and
 * version 1 (neither) are decoded as version 2 and converted (epi_profile_msg_from_v2: a
 * version-1 message has no Fig. 4e columns).  *version is 3, 2 or 1. */
int epi_msg_decode_profile(const void *buf, size_t len, epi_profile_t *msg, int *version,
                           char *err, size_t errlen);

#endif
