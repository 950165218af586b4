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
 * The layouts are generated from the .lcm files at build time (cmake/lcm_wire_layouts.py,
 * run by CMake over lcmtypes/ and lcmtypes/legacy/ into the build's epi_wire_layouts.h): a
 * changed or new type changes its check with no hand edit.  tests/test_wire_check.c checks
 * every one against lcm-gen's own encoder and decoder.
 * Syntax: space-separated fields, each a type, optionally ":name" to remember an integer
 * as a length, optionally one "[dim]" per array dimension, dim a remembered name or a
 * number (the count is their product):
 *   i8 i16 i32 i64 f32 f64 bool str       e.g. "i32:n str[n] f64[n]", "i32:n f64[n][4]"
 */
#ifndef EPI_WIRE_CHECK_H
#define EPI_WIRE_CHECK_H

#include <stddef.h>
#include <stdint.h>

/* epi_wire_layout_X for every type epi.X_t (fields after the 8-byte fingerprint), e.g.
 * epi_wire_layout_state, epi_wire_layout_state_v1, and the table epi_wire_types[] */
#include "epi_wire_layouts.h"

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
