/* wire_check.h - check that bytes received from LCM are a well-formed encoding of a type
 * BEFORE handing them to the lcm-gen decoder.
 *
 * Why: LCM 1.3.1's generated decoders trust the lengths they read.  A message whose
 * fingerprint is right but whose body is damaged (a fuzzer, a stale sender, a torn
 * datagram) can make them malloc() a negative length and memcpy() gigabytes, or leave a
 * string without its terminating NUL for strcmp() to run past.  The check walks the
 * encoding with the type's layout: every length in range, every string NUL-terminated,
 * every array inside the buffer.  After it passes, the decoder cannot fail or overrun.
 *
 * Layouts are written by hand from the lcmtypes/ files (tests/test_wire_check.c checks each one
 * against real encodings, so a change of a type that is not mirrored here fails a test).
 * Syntax: space-separated fields, each a type, optionally ":name" to remember an integer
 * as a length, optionally "[name]" to make it an array of that length:
 *   i8 i16 i32 i64 f32 f64 bool str       e.g. "i32:n str[n] f64[n]"
 */
#ifndef EPI_WIRE_CHECK_H
#define EPI_WIRE_CHECK_H

#include <stddef.h>
#include <stdint.h>

/* Layouts of the project's types (fields after the 8-byte fingerprint). */
extern const char *const epi_wire_layout_control;
extern const char *const epi_wire_layout_reply;
extern const char *const epi_wire_layout_params;
extern const char *const epi_wire_layout_state;
extern const char *const epi_wire_layout_profile;
/* ... and of their version 1 (lcmtypes/legacy/, X_v1_t.lcm), for logs written before v2 */
extern const char *const epi_wire_layout_control_v1;
extern const char *const epi_wire_layout_reply_v1;
extern const char *const epi_wire_layout_params_v1;
extern const char *const epi_wire_layout_state_v1;
extern const char *const epi_wire_layout_profile_v1;
/* profile_t's version 2 (version 3 has named columns) */
extern const char *const epi_wire_layout_profile_v2;

/* 0 if buf[0..len) starts with the fingerprint `hash` (as lcm-gen's __X_get_hash()
 * returns it) followed by a valid encoding of `layout`; -1 with a one-line reason
 * otherwise (err may be NULL).  Trailing bytes after the encoding are allowed (LCM's
 * decoders ignore them too). */
int epi_wire_check(const void *buf, size_t len, int64_t hash, const char *layout, char *err,
                   size_t errlen);
/* The same check; on success *used (if not NULL) is the length of the encoding,
 * fingerprint included (trailing bytes excluded). */
int epi_wire_measure(const void *buf, size_t len, int64_t hash, const char *layout,
                     size_t *used, char *err, size_t errlen);

#endif
