#include "logscan.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#define LOG_MAGIC 0xEDA1DA01u
#define MAX_CHANNEL 1000 /* LCM's own sanity bound on channel names */

static int read_be(FILE *f, int nbytes, uint64_t *out)
{
  uint8_t b[8];
  if (fread(b, 1, (size_t)nbytes, f) != (size_t)nbytes) return -1;
  uint64_t v = 0;
  for (int i = 0; i < nbytes; i++) v = (v << 8) | b[i];
  *out = v;
  return 0;
}

static void fail(epi_logscan *s, int64_t off, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void fail(epi_logscan *s, int64_t off, const char *fmt, ...)
{
  s->ok = 0;
  s->bad_event = s->events;
  s->bad_offset = off;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(s->reason, sizeof s->reason, fmt, ap);
  va_end(ap);
}

int epi_logscan_file(const char *path, epi_logscan *s)
{
  memset(s, 0, sizeof *s);
  FILE *f = fopen(path, "rb");
  if (!f) {
    snprintf(s->reason, sizeof s->reason, "cannot open: %s", strerror(errno));
    return -1;
  }
  fseeko(f, 0, SEEK_END);
  const int64_t size = ftello(f);
  fseeko(f, 0, SEEK_SET);
  s->ok = 1;
  for (;;) {
    const int64_t off = ftello(f);
    if (off == size) break; /* clean end */
    uint64_t magic, num, ts, clen, dlen;
    if (read_be(f, 4, &magic) || read_be(f, 8, &num) || read_be(f, 8, &ts) ||
        read_be(f, 4, &clen) || read_be(f, 4, &dlen)) {
      fail(s, off, "truncated event header (%lld of 28 bytes present)",
           (long long)(size - off));
      break;
    }
    if ((uint32_t)magic != LOG_MAGIC) {
      fail(s, off, "bad sync word 0x%08llx (expected 0xEDA1DA01)", (unsigned long long)magic);
      break;
    }
    /* the event number is not checked: LCM ignores it, and filtering tools keep the
     * original numbers, so a gap there is not damage */
    (void)num;
    const int32_t cl = (int32_t)(uint32_t)clen, dl = (int32_t)(uint32_t)dlen;
    if (cl <= 0 || cl >= MAX_CHANNEL) {
      fail(s, off, "channel length %d outside 1..%d", cl, MAX_CHANNEL - 1);
      break;
    }
    if (dl < 0) {
      fail(s, off, "negative data length %d", dl);
      break;
    }
    const int64_t need = (int64_t)cl + dl, have = size - ftello(f);
    if (need > have) {
      fail(s, off, "truncated event: needs %lld bytes of channel and data, %lld remain",
           (long long)need, (long long)have);
      break;
    }
    char ch[MAX_CHANNEL];
    if (fread(ch, 1, (size_t)cl, f) != (size_t)cl) {
      fail(s, off, "read error");
      break;
    }
    for (int i = 0; i < cl; i++)
      if ((unsigned char)ch[i] < 0x20 || (unsigned char)ch[i] > 0x7e) {
        fail(s, off, "channel name has a non-printable byte 0x%02x at %d",
             (unsigned)(unsigned char)ch[i], i);
        goto done;
      }
    if (fseeko(f, dl, SEEK_CUR) != 0) {
      fail(s, off, "seek error");
      break;
    }
    s->events++;
    s->bytes = ftello(f);
  }
done:
  fclose(f);
  return 0;
}
