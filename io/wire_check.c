/* wire_check.c - structural check of LCM encodings before decoding (see wire_check.h).
 *
 * LCM encodes big-endian: integers of 1/2/4/8 bytes, float/double as IEEE bits, boolean as
 * one byte, a string as an int32 length that counts the terminating NUL, then the bytes.
 */
#include "wire_check.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* types v2: `instance` after run_id; state_t ends with the named Monte Carlo counters */
const char *const epi_wire_layout_control =
    "i64 str str i64 i64 str str str str i64 str";
const char *const epi_wire_layout_reply =
    "i64 str str i64 i64 str bool str i32 i64 bool i32:n str[n] f64[n]";
const char *const epi_wire_layout_params =
    "i64 str str i64 i64 i32 i32:n str[n] f64[n] str";
const char *const epi_wire_layout_state =
    "i64 str str i64 i64 i32 i8 f64 f64 f64 f64 "
    "i32:nv f64[nv] f64[nv] "
    "i32:nc i32:rl i16[nc] i32[nc] i32[rl] f64[nc] f64[nc] f64[nc] f64[nc] f64[nc] f64[nc] f64[nc] "
    "i32:nb f64[nb] f64[nb] f64[nb] f64[nb] "
    "i32 i32:nk f32[nk] "
    "i32:nn str[nn] i64[nn]";
/* profile_t v3: named columns (value[ncols * nrows] flat) and named scalars */
const char *const epi_wire_layout_profile =
    "i64 str str i64 i64 i32 i64 i32 i32:nc str[nc] str[nc] i32:nv f64[nv] i32:n str[n] str[n] f64[n]";
/* profile_t v2 (lcmtypes/legacy/profile_v2_t.lcm): instance after run_id; nshape and the
 * Fig. 4e arrays at the end */
const char *const epi_wire_layout_profile_v2 =
    "i64 str str i64 i64 i32 "
    "i32:nr i32[nr] f64[nr] f64[nr] f64[nr] f64[nr] f64[nr] f64[nr] f64[nr] f64[nr] f64[nr] "
    "f64[nr] f64[nr] i32[nr] "
    "f64 f64 f64 f64 f64 i64 "
    "i32:ns f64[ns] f64[ns] f64[ns] f64[ns]";

/* types v1 (lcmtypes/legacy/): what logs written before types v2 hold */
const char *const epi_wire_layout_control_v1 =
    "i64 str i64 i64 str str str str i64 str";
const char *const epi_wire_layout_reply_v1 =
    "i64 str i64 i64 str bool str i32 i64 bool i32:n str[n] f64[n]";
const char *const epi_wire_layout_params_v1 =
    "i64 str i64 i64 i32 i32:n str[n] f64[n] str";
const char *const epi_wire_layout_state_v1 =
    "i64 str i64 i64 i32 i8 f64 f64 f64 f64 "
    "i32:nv f64[nv] f64[nv] "
    "i32:nc i32:rl i16[nc] i32[nc] i32[rl] f64[nc] f64[nc] f64[nc] f64[nc] f64[nc] f64[nc] f64[nc] "
    "i32:nb f64[nb] f64[nb] f64[nb] f64[nb] "
    "i32 i32:nk f32[nk]";
const char *const epi_wire_layout_profile_v1 =
    "i64 str i64 i64 i32 "
    "i32:nr i32[nr] f64[nr] f64[nr] f64[nr] f64[nr] f64[nr] f64[nr] f64[nr] f64[nr] f64[nr] "
    "f64[nr] f64[nr] i32[nr] "
    "f64 f64 f64 f64 f64 i64";

#define MAX_NAMES 8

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
  char names[MAX_NAMES][8];
  int64_t vals[MAX_NAMES];
  int nnames = 0;
  const char *p = layout;
  while (*p) {
    while (*p == ' ') p++;
    if (!*p) break;
    char tok[32];
    size_t n = strcspn(p, " ");
    if (n >= sizeof tok) return fail(err, errlen, "bad layout token");
    memcpy(tok, p, n);
    tok[n] = 0;
    p += n;

    /* type[:name] or type[name] */
    char *colon = strchr(tok, ':'), *br = strchr(tok, '[');
    if (colon) *colon = 0;
    if (br) {
      *br = 0;
      char *end = strchr(br + 1, ']');
      if (end) *end = 0;
    }
    int64_t count = 1;
    if (br) {
      int k;
      for (k = 0; k < nnames && strcmp(names[k], br + 1); k++) {}
      if (k == nnames) return fail(err, errlen, "layout names unknown length '%s'",
                                   br + 1);
      count = vals[k];
      if (count < 0)
        return fail(err, errlen, "array [%s]: negative length %lld before byte %lld", br + 1,
                    (long long)count, (long long)pos);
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
