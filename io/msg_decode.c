/* msg_decode.c - decoding of both message versions (see msg_decode.h). */
#include "msg_decode.h"

#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "epi_control_v1_t.h"
#include "epi_params_v1_t.h"
#include "epi_profile_v1_t.h"
#include "epi_profile_v2_t.h"
#include "epi_reply_v1_t.h"
#include "epi_state_v1_t.h"
#include "profile_msg.h"
#include "wire_check.h"

typedef struct {
  const char *name;
  int64_t hash_v2, hash_v1;
  const char *layout_v2, *layout_v1;
  int trailing_array; /* v2 appends one empty array (its int32 length) at the end */
} msg_type;

/* a one-line reason into err (which may be NULL), and -1 */
#define FAIL(...)                                               \
  do {                                                          \
    if (err && errlen) snprintf(err, errlen, __VA_ARGS__);      \
    return -1;                                                  \
  } while (0)

static int64_t be64(const unsigned char *p)
{
  uint64_t v = 0;
  for (int i = 0; i < 8; i++) v = (v << 8) | p[i];
  return (int64_t)v;
}

static void put_be(unsigned char *p, uint64_t v, int n)
{
  for (int i = n - 1; i >= 0; i--, v >>= 8) p[i] = (unsigned char)(v & 0xff);
}

/* Check buf as a v2 or v1 encoding of t; on success *out is the v2 encoding (buf itself,
 * or a malloc'ed rewrite of a v1 one, then *owned = 1) and *outlen its length. */
static int to_v2(const msg_type *t, const void *vbuf, size_t len, const unsigned char **out,
                 size_t *outlen, int *owned, int *version, char *err, size_t errlen)
{
  const unsigned char *buf = vbuf;
  char why[200];
  *owned = 0;
  if (len > INT_MAX) FAIL("%zu bytes: too long for an LCM message", len);
  if (len >= 8 && be64(buf) == t->hash_v1) {
    size_t used;
    if (epi_wire_measure(buf, len, t->hash_v1, t->layout_v1, &used, why, sizeof why))
      FAIL("%zu bytes that are not a valid %s (version 1): %s", len,
                  t->name, why);
    /* fingerprint (8), utime (8), run_id (int32 length counting the NUL, then bytes):
     * checked above, so the length is in range */
    size_t sl = ((size_t)buf[16] << 24) | ((size_t)buf[17] << 16) | ((size_t)buf[18] << 8) |
                (size_t)buf[19];
    size_t cut = 20 + sl, extra = 5 + (t->trailing_array ? 4 : 0);
    unsigned char *nb = malloc(used + extra);
    if (!nb) FAIL("out of memory decoding a %s", t->name);
    put_be(nb, (uint64_t)t->hash_v2, 8);
    memcpy(nb + 8, buf + 8, cut - 8);
    put_be(nb + cut, 1, 4); /* instance: "" (length 1: the NUL) */
    nb[cut + 4] = 0;
    memcpy(nb + cut + 5, buf + cut, used - cut);
    if (t->trailing_array) put_be(nb + used + 5, 0, 4);
    *out = nb;
    *outlen = used + extra;
    *owned = 1;
    if (version) *version = 1;
    return 0;
  }
  if (epi_wire_check(buf, len, t->hash_v2, t->layout_v2, why, sizeof why)) {
    if (len >= 8 && be64(buf) != t->hash_v2)
      FAIL("%zu bytes that are not a valid %s: fingerprint 0x%016llx, expected 0x%016llx "
                  "(version 2) or 0x%016llx (version 1)",
                  len, t->name, (unsigned long long)be64(buf), (unsigned long long)t->hash_v2,
                  (unsigned long long)t->hash_v1);
    FAIL("%zu bytes that are not a valid %s: %s", len, t->name, why);
  }
  *out = buf;
  *outlen = len;
  if (version) *version = 2;
  return 0;
}

/* One decoder per type: check / rewrite, then the lcm-gen v2 decoder. */
#define EPI_MSG_DECODER(kind, TYPE, trailing)                                                \
  int epi_msg_decode_##kind(const void *buf, size_t len, TYPE##_t *msg, int *version,      \
                            char *err, size_t errlen)                                      \
  {                                                                                         \
    const msg_type t = {"epi." #kind "_t", (int64_t)__##TYPE##_t_get_hash(),                \
                        (int64_t)__##TYPE##_v1_t_get_hash(), epi_wire_layout_##kind,        \
                        epi_wire_layout_##kind##_v1, trailing};                             \
    const unsigned char *b;                                                                 \
    size_t n;                                                                               \
    int owned;                                                                              \
    if (to_v2(&t, buf, len, &b, &n, &owned, version, err, errlen)) return -1;              \
    int rc = TYPE##_t_decode(b, 0, (int)n, msg);                                            \
    if (owned) free((void *)b);                                                             \
    if (rc < 0) FAIL("%zu bytes: the %s decoder refused them", len,    \
                            t.name);                                                        \
    return 0;                                                                               \
  }

EPI_MSG_DECODER(state, epi_state, 1)
EPI_MSG_DECODER(params, epi_params, 0)
EPI_MSG_DECODER(control, epi_control, 0)
EPI_MSG_DECODER(reply, epi_reply, 0)
/* PROFILE of version 2, or of version 1 through the rewrite (nshape 0 appended), as the
 * version-2 type: what the conversion below reads. */
static int decode_profile_v2(const void *buf, size_t len, epi_profile_v2_t *msg, int *version,
                             char *err, size_t errlen)
{
  const msg_type t = {"epi.profile_t", (int64_t)__epi_profile_v2_t_get_hash(),
                      (int64_t)__epi_profile_v1_t_get_hash(), epi_wire_layout_profile_v2,
                      epi_wire_layout_profile_v1, 1};
  const unsigned char *b;
  size_t n;
  int owned;
  if (to_v2(&t, buf, len, &b, &n, &owned, version, err, errlen)) return -1;
  int rc = epi_profile_v2_t_decode(b, 0, (int)n, msg);
  if (owned) free((void *)b);
  if (rc < 0) FAIL("%zu bytes: the epi.profile_t (version 2) decoder refused them", len);
  return 0;
}

/* Version 3 directly; versions 1 and 2 decoded as version 2 and converted
 * (profile_msg.h), so every reader sees one type with named columns. */
int epi_msg_decode_profile(const void *buf, size_t len, epi_profile_t *msg, int *version,
                           char *err, size_t errlen)
{
  const int64_t h3 = (int64_t)__epi_profile_t_get_hash();
  char why[200];
  if (len >= 8 && be64(buf) == h3) {
    if (len > INT_MAX) FAIL("%zu bytes: too long for an LCM message", len);
    if (epi_wire_check(buf, len, h3, epi_wire_layout_profile, why, sizeof why))
      FAIL("%zu bytes that are not a valid epi.profile_t: %s", len, why);
    if (epi_profile_t_decode(buf, 0, (int)len, msg) < 0)
      FAIL("%zu bytes: the epi.profile_t decoder refused them", len);
    if (epi_profile_msg_check(msg, why, sizeof why)) {
      epi_profile_t_decode_cleanup(msg);
      FAIL("%zu bytes: an epi.profile_t whose %s", len, why);
    }
    if (version) *version = 3;
    return 0;
  }
  epi_profile_v2_t o;
  if (decode_profile_v2(buf, len, &o, version, err, errlen)) {
    if (len >= 8 && be64(buf) != (int64_t)__epi_profile_v2_t_get_hash() &&
        be64(buf) != (int64_t)__epi_profile_v1_t_get_hash())
      FAIL("%zu bytes that are not a valid epi.profile_t: fingerprint 0x%016llx, expected "
           "0x%016llx (version 3), 0x%016llx (2) or 0x%016llx (1)",
           len, (unsigned long long)be64(buf), (unsigned long long)h3,
           (unsigned long long)__epi_profile_v2_t_get_hash(),
           (unsigned long long)__epi_profile_v1_t_get_hash());
    return -1;
  }
  int rc = epi_profile_msg_from_v2(&o, msg);
  epi_profile_v2_t_decode_cleanup(&o);
  if (rc) FAIL("out of memory converting an epi.profile_t of version 2");
  return 0;
}
