/* wire_check.c - structural check of LCM encodings before decoding (see wire_check.h).
 *
 * LCM encodes big-endian: integers of 1/2/4/8 bytes, float/double as IEEE bits, boolean as
 * one byte, a string as an int32 length that counts the terminating NUL, then the bytes.
 */
#include "wire_check.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The layouts themselves (epi_wire_layout_state, ...) are generated from the .lcm files of
 * lcmtypes/ and lcmtypes/legacy/ at build time (cmake/lcm_wire_layouts.py -> epi_wire_layouts.c). */

#define MAX_NAMES 32 /* integer fields that size arrays, per type */
#define NAME_LEN 40

static int fail(char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static int fail(char *err, size_t errlen, const char *fmt, ...)
{
  if (err && errlen) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
  }
  return -1;
}

static int64_t be_int(const unsigned char *p, int n)
{
  uint64_t v = 0;
  for (int i = 0; i < n; i++) v = (v << 8) | p[i];
  if (n < 8 && (v >> (8 * n - 1)) & 1) v |= ~(uint64_t)0 << (8 * n); /* sign-extend */
  return (int64_t)v;
}

int epi_wire_check(const void *buf, size_t len, int64_t hash, const char *layout, char *err,
                   size_t errlen)
{
  return epi_wire_measure(buf, len, hash, layout, NULL, err, errlen);
}

int epi_wire_measure(const void *vbuf, size_t len, int64_t hash, const char *layout,
                     size_t *used, char *err, size_t errlen)
{
  const unsigned char *buf = vbuf;
  if (len < 8) return fail(err, errlen, "%zu bytes, shorter than a fingerprint", len);
  if (be_int(buf, 8) != hash)
    return fail(err, errlen, "wrong type fingerprint 0x%016llx (expected 0x%016llx)",
                (long long)be_int(buf, 8), (long long)hash);
  size_t pos = 8;
  char names[MAX_NAMES][NAME_LEN];
  int64_t vals[MAX_NAMES];
  int nnames = 0;
  const char *p = layout;
  while (*p) {
    while (*p == ' ') p++;
    if (!*p) break;
    char tok[128];
    size_t n = strcspn(p, " ");
    if (n >= sizeof tok) return fail(err, errlen, "bad layout token");
    memcpy(tok, p, n);
    tok[n] = 0;
    p += n;

    /* type[:name][dim]...: a dimension is a remembered name or a number; the count of a
     * multi-dimensional array is their product (LCM writes its elements in one run) */
    char *br = strchr(tok, '['), *colon = strchr(tok, ':');
    if (br) *br = 0;
    if (colon && (!br || colon < br)) *colon = 0;
    else colon = NULL;
    int64_t count = 1;
    for (char *d = br; d;) {
      char *end = strchr(d + 1, ']');
      if (!end) return fail(err, errlen, "bad layout token");
      *end = 0;
      int64_t dim;
      if (d[1] >= '0' && d[1] <= '9') {
        dim = strtoll(d + 1, NULL, 10);
      } else {
        int k;
        for (k = 0; k < nnames && strcmp(names[k], d + 1); k++) {}
        if (k == nnames) return fail(err, errlen, "layout names unknown length '%s'", d + 1);
        dim = vals[k];
        if (dim < 0)
          return fail(err, errlen, "array [%s]: negative length %lld before byte %lld", d + 1,
                      (long long)dim, (long long)pos);
      }
      /* no product can exceed the buffer's bytes (each element is at least one) */
      if (dim && count > (int64_t)len / dim)
        return fail(err, errlen, "array of %lld x %lld elements runs past the end (byte %lld)",
                    (long long)count, (long long)dim, (long long)pos);
      count *= dim;
      d = end[1] == '[' ? end + 1 : NULL;
    }
    int size;
    if (!strcmp(tok, "i8") || !strcmp(tok, "bool")) size = 1;
    else if (!strcmp(tok, "i16")) size = 2;
    else if (!strcmp(tok, "i32") || !strcmp(tok, "f32")) size = 4;
    else if (!strcmp(tok, "i64") || !strcmp(tok, "f64")) size = 8;
    else if (!strcmp(tok, "str")) size = 0;
    else return fail(err, errlen, "bad layout type '%s'", tok);

    if (size > 0) {
      if ((uint64_t)count > (len - pos) / (uint64_t)size)
        return fail(err, errlen, "%s array of %lld elements runs past the end (byte %lld)", tok,
                    (long long)count, (long long)pos);
      if (colon && count == 1) {
        if (nnames == MAX_NAMES) return fail(err, errlen, "too many layout names");
        if (strlen(colon + 1) >= NAME_LEN) return fail(err, errlen, "layout name too long");
        snprintf(names[nnames], sizeof names[nnames], "%s", colon + 1);
        vals[nnames++] = be_int(buf + pos, size);
      }
      pos += (size_t)count * (size_t)size;
      continue;
    }
    for (int64_t e = 0; e < count; e++) {
      if (len - pos < 4)
        return fail(err, errlen, "string length runs past the end (byte %lld of %lld)",
                    (long long)pos, (long long)len);
      int64_t sl = be_int(buf + pos, 4);
      pos += 4;
      if (sl < 1 || (uint64_t)sl > len - pos)
        return fail(err, errlen, "bad string length %lld at byte %lld", (long long)sl,
                    (long long)pos - 4);
      if (buf[pos + (size_t)sl - 1] != 0)
        return fail(err, errlen, "string at byte %lld (length %lld) is not NUL-terminated",
                    (long long)pos, (long long)sl);
      pos += (size_t)sl;
    }
  }
  if (used) *used = pos;
  return 0;
}
