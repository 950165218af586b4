/* test_log_writer.c - issue 9, item 2: the checked event-log writer (io/log_writer.h).
 *
 * 1. The same 50 events (STATE-sized and small, two channels) written through LCM's own
 *    file:// provider (lcm_publish on file://PATH?mode=w) and through epi_log_writer give the
 *    same file byte for byte except the 8-byte receive timestamps (each is the wall clock of
 *    its writer), and lcm_eventlog_read_next_event reads the new one back exactly.
 * 2. On /dev/full (every write fails with ENOSPC) the first event is refused with the path
 *    and "No space left on device", and later events are refused too.
 * 3. epi_log_writer_url_path picks file://PATH?mode=w only (mode=r, no mode, udpm: NULL).
 */
#include <errno.h>
#include <lcm/eventlog.h>
#include <lcm/lcm.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "log_writer.h"
#include "testlib.h"

static unsigned char *slurp(const char *path, size_t *n)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long len = ftell(f);
  fseek(f, 0, SEEK_SET);
  unsigned char *p = malloc((size_t)len + 1);
  *n = fread(p, 1, (size_t)len, f);
  fclose(f);
  return p;
}

static uint32_t be32(const unsigned char *p)
{
  return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

int main(void)
{
  char dir[] = "/tmp/test_log_writer.XXXXXX";
  if (!CHECK(mkdtemp(dir) != NULL, "scratch directory")) return testlib_summary();
  char old_path[300], new_path[300], url[400], err[1200];
  snprintf(old_path, sizeof old_path, "%s/old.lcmlog", dir);
  snprintf(new_path, sizeof new_path, "%s/new.lcmlog", dir);
  snprintf(url, sizeof url, "file://%s?mode=w", old_path);

  enum { NEV = 50 };
  size_t len[NEV];
  unsigned char *data[NEV];
  const char *chan[NEV];
  for (int i = 0; i < NEV; i++) {
    len[i] = i % 5 == 0 ? 200000 + (size_t)i : 17 + (size_t)(i * 31 % 700);
    data[i] = malloc(len[i]);
    for (size_t k = 0; k < len[i]; k++) data[i][k] = (unsigned char)(k * 7 + (size_t)i);
    chan[i] = i % 3 ? "EPI_STATE" : "EPI_PARAMS";
  }
  lcm_t *lcm = lcm_create(url);
  if (!CHECK(lcm != NULL, "LCM file provider for writing")) return testlib_summary();
  for (int i = 0; i < NEV; i++) lcm_publish(lcm, chan[i], data[i], (unsigned)len[i]);
  lcm_destroy(lcm);

  char *p = epi_log_writer_url_path(url);
  CHECK(p && !strcmp(p, old_path), "url path: %s", p ? p : "(null)");
  free(p);
  epi_log_writer *w = epi_log_writer_open(new_path, err, sizeof err);
  if (!CHECK(w != NULL, "writer open: %s", err)) return testlib_summary();
  int bad = 0;
  for (int i = 0; i < NEV; i++)
    bad += epi_log_writer_write(w, chan[i], data[i], len[i], 1700000000000000LL + i, err, sizeof err) != 0;
  CHECK_EQ_INT(bad, 0, "writes refused");
  CHECK_EQ_INT(epi_log_writer_events(w), NEV, "events written");
  CHECK(epi_log_writer_close(w, err, sizeof err) == 0, "close: %s", err);

  size_t no, nn;
  unsigned char *o = slurp(old_path, &no), *n = slurp(new_path, &nn);
  CHECK(o && n && no == nn, "same size: LCM's %zu bytes, ours %zu", no, nn);
  if (o && n && no == nn) {
    /* event: u32 sync, i64 eventnum, i64 timestamp, i32 channellen, i32 datalen, ... */
    size_t pos = 0, events = 0, diff = 0;
    while (pos + 28 <= no) {
      memset(o + pos + 12, 0, 8);
      memset(n + pos + 12, 0, 8);
      pos += 28 + be32(o + pos + 20) + be32(o + pos + 24);
      events++;
    }
    for (size_t k = 0; k < no; k++) diff += o[k] != n[k];
    CHECK_EQ_INT(events, NEV, "events parsed in LCM's log");
    CHECK_EQ_INT(pos, no, "events end at the end of the file");
    CHECK_EQ_INT(diff, 0, "bytes that differ outside the timestamps");
  }
  free(o);
  free(n);

  lcm_eventlog_t *log = lcm_eventlog_create(new_path, "r");
  int same = 0, count = 0;
  lcm_eventlog_event_t *ev;
  while (log && (ev = lcm_eventlog_read_next_event(log))) {
    int i = count++;
    same += i < NEV && ev->eventnum == i && ev->timestamp == 1700000000000000LL + i &&
            !strcmp(ev->channel, chan[i]) && (size_t)ev->datalen == len[i] &&
            !memcmp(ev->data, data[i], len[i]);
    lcm_eventlog_free_event(ev);
  }
  if (log) lcm_eventlog_destroy(log);
  CHECK(count == NEV && same == NEV, "LCM reads our log back: %d events, %d identical", count, same);

  /* /dev/full: ENOSPC on every write */
  w = epi_log_writer_open("/dev/full", err, sizeof err);
  if (CHECK(w != NULL, "open /dev/full: %s", err)) {
    int rc = epi_log_writer_write(w, "EPI_STATE", data[1], len[1], 1, err, sizeof err);
    CHECK(rc != 0, "a write to /dev/full is an error");
    CHECK_STR(err, "/dev/full", "the message names the file");
    CHECK_STR(err, strerror(ENOSPC), "the message has the errno text");
    CHECK_STR(err, "0 complete events", "the message says how many events the log holds");
    CHECK(epi_log_writer_write(w, "EPI_STATE", data[2], len[2], 2, err, sizeof err) != 0,
          "no event after a failure");
    CHECK_EQ_INT(epi_log_writer_events(w), 0, "complete events on /dev/full");
    epi_log_writer_close(w, err, sizeof err);
  }

  static const struct {
    const char *url;
    int write;
  } urls[] = {{"file:///x/y.lcmlog?mode=w", 1}, {"file://rel.lcmlog?speed=0&mode=w", 1},
              {"file:///x?mode=r", 0},         {"file:///x", 0},
              {"file:///x?mode=w&mode=r", 0},  {"udpm://239.255.76.67:7667?ttl=0", 0},
              {"file:///x?mode=wx", 0}};
  for (size_t i = 0; i < sizeof urls / sizeof *urls; i++) {
    char *q = epi_log_writer_url_path(urls[i].url);
    CHECK(!!q == urls[i].write, "%s: %s", urls[i].url, q ? q : "not a log for writing");
    free(q);
  }
  for (int i = 0; i < NEV; i++) free(data[i]);
  unlink(old_path);
  unlink(new_path);
  testlib_scratch_done(dir);
  return testlib_summary();
}
