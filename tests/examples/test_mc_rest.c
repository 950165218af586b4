/* test_mc_rest.c - the worked example of docs/contributing.md, "Add a move", built against
 * the model with tests/examples/mc_rest.c registered (CMakeLists.txt, "worked examples"):
 *  - the registry has it: EPI_MOVE_REST after the shipped three, named "rest", at weight 1
 *    in the default table;
 *  - a run of this build's sim_node (sim_node_rest, to a file:// log) draws it at its weight
 *    (a quarter of the attempts, within 5 binomial sd), always valid and accepted; its last
 *    STATE carries its counters by name, equal to the checkpoint's; the shipped build's
 *    epi_loginfo lists them from PARAMS; the Python reader's checkpoint agrees with the last
 *    STATE move by move (tests/py/check_checkpoint.py);
 *  - a checkpoint of the shipped build (no rest) reads here with rest at weight 1 and zero
 *    counts and the other moves' counters as stored, and a run resumed from it draws rest at
 *    its weight;
 *  - a checkpoint of this build is refused by the shipped sim_node, naming the move;
 *  - docs/contributing.md shows this file: every line of its example's code block is a line
 *    of tests/examples/mc_rest.c, in the same order.
 * No network: file:// logs only. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint.h"
#include "epi_state_t.h"
#include "mc.h"
#include "netns_util.h"
#include "state_msg.h"
#include "testlib.h"

static const char *B, *S;
static char T[] = "/tmp/test_mc_rest.XXXXXX";

/* |observed fraction - expected| in binomial standard deviations. */
static double sds(uint64_t k, uint64_t n, double p)
{
  return fabs((double)k / (double)n - p) / sqrt(p * (1.0 - p) / (double)n);
}

static uint64_t attempts(const epi_mc_stats *st)
{
  uint64_t n = 0;
  for (int k = 0; k < EPI_NMOVES; k++) n += st->attempted[k];
  return n;
}

static void on_state(const lcm_eventlog_event_t *ev, void *user)
{
  epi_state_t *last = user, m;
  if (epi_state_t_decode(ev->data, 0, ev->datalen, &m) < 0) return;
  if (last->cycle >= 0) epi_state_t_decode_cleanup(last);
  *last = m;
}

/* The last STATE of NAME.lcmlog in T (decoded, to release when .cycle >= 0; .cycle -1 when
 * there is none); the log's path in path. */
static void last_state(const char *name, char *path, size_t len, epi_state_t *last)
{
  snprintf(path, len, "%s/%s.lcmlog", T, name);
  memset(last, 0, sizeof *last);
  last->cycle = -1;
  netns_log_each(path, "EPI_STATE", on_state, last);
}

/* sim_node (prog) on the island of radius 3 to NAME.lcmlog and NAME.ckpt in T; extra: more
 * options.  Returns its exit status. */
static int run(const char *prog, const char *name, const char *extra, char *out, size_t outlen)
{
  char cmd[1600];
  snprintf(cmd, sizeof cmd,
           "'%s/%s' %s --quiet --lcm-url 'file://%s/%s.lcmlog?mode=w' "
           "--checkpoint-out '%s/%s.ckpt' 2>&1",
           B, prog, extra, T, name, T, name);
  return netns_run(cmd, out, outlen);
}

static int read_ckpt(const char *name, epi_checkpoint *ck)
{
  char p[400], err[600];
  snprintf(p, sizeof p, "%s/%s.ckpt", T, name);
  const int rc = epi_checkpoint_read(p, ck, err, sizeof err);
  CHECK(rc == 0, "%s.ckpt reads: %s", name, err);
  return rc == 0;
}

/* The code block of docs/contributing.md's "Add a move" example (the first ```c block after
 * "1. The file" in that section), line by line against mc_rest.c, ignoring indentation. */
static void docs_show_the_file(void)
{
  char path[400];
  static char docs[1 << 17], src[1 << 14];
  const char *names[2] = {"docs/contributing.md", "tests/examples/mc_rest.c"};
  char *text[2] = {docs, src};
  const size_t cap[2] = {sizeof docs, sizeof src};
  for (int i = 0; i < 2; i++) {
    snprintf(path, sizeof path, "%s/%s", S, names[i]);
    FILE *f = fopen(path, "r");
    const size_t n = f ? fread(text[i], 1, cap[i] - 1, f) : 0;
    text[i][n] = 0;
    if (f) fclose(f);
    if (!CHECK(n > 0, "read %s", path)) return;
  }
  const char *sec = strstr(docs, "## Add a move");
  const char *start = sec ? strstr(sec, "1. The file") : NULL;
  start = start ? strstr(start, "```c\n") : NULL;
  const char *end = start ? strstr(start + 5, "```") : NULL;
  if (!CHECK(end != NULL, "docs/contributing.md: the example's code block")) return;
  int lines = 0, found = 0;
  const char *at = src; /* the lines must come in the file's order */
  for (const char *l = start + 5; l < end;) {
    const char *nl = memchr(l, '\n', (size_t)(end - l));
    if (!nl) break;
    while (l < nl && *l == ' ') l++;
    char line[200];
    snprintf(line, sizeof line, "%.*s", (int)(nl - l), l);
    l = nl + 1;
    if (!*line) continue;
    lines++;
    const char *hit = strstr(at, line);
    if (CHECK(hit != NULL, "docs' line '%s' is in mc_rest.c (after the previous one)", line))
      found++, at = hit + strlen(line);
  }
  CHECK(lines >= 10 && found == lines, "the docs' example is the file: %d of %d lines", found,
        lines);
}

int main(void)
{
  B = getenv("EPI_BUILD_DIR");
  S = getenv("EPI_SOURCE_DIR");
  const char *py = getenv("EPI_PYTHON");
  if (!B || !S || !mkdtemp(T))
    return fprintf(stderr, "FAIL: EPI_BUILD_DIR / EPI_SOURCE_DIR not set\n"), 1;

  docs_show_the_file();

  /* the registry */
  CHECK_EQ_INT(EPI_NMOVES, 4, "the shipped three and the example");
  CHECK_STR(epi_move_name(EPI_MOVE_REST), "rest", "registered move %d", EPI_MOVE_REST);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  CHECK(o.move[EPI_MOVE_REST] == &epi_move_rest && o.weight[EPI_MOVE_REST] == 1.0,
        "in the default table at weight 1");

  /* a run of this build */
  char island[600], out[4096];
  snprintf(island, sizeof island,
           "'%s/config/island.yaml' --set scene.radius=3 --set run.anneal_cycles=0 "
           "--set run.sample_from=0 --set run.publish_every=50 --seed 7",
           S);
  char opts[800];
  snprintf(opts, sizeof opts, "%s --cycles 300", island);
  int rc = run(TESTLIB_SIM_NODE, "rest", opts, out, sizeof out);
  if (!CHECK(rc == 0, "sim_node_rest ran (%d): %s", rc, out)) return testlib_summary();
  epi_checkpoint ck;
  if (read_ckpt("rest", &ck)) {
    const uint64_t n = attempts(&ck.stats), r = ck.stats.attempted[EPI_MOVE_REST];
    const double z = sds(r, n, 0.25);
    testlib_note("rest: %llu of %llu attempts (%.1f sd from a quarter)", (unsigned long long)r,
                 (unsigned long long)n, z);
    CHECK(n > 10000 && z < 5.0, "rest drawn %.4f of %llu attempts, weight says 0.25 (%.1f sd)",
          (double)r / (double)n, (unsigned long long)n, z);
    CHECK(ck.stats.accepted[EPI_MOVE_REST] == r && ck.stats.invalid[EPI_MOVE_REST] == 0,
          "always valid and accepted (%llu of %llu)",
          (unsigned long long)ck.stats.accepted[EPI_MOVE_REST], (unsigned long long)r);
    CHECK(ck.stats.accepted[EPI_MOVE_DISPLACE] > 0, "the shipped moves still run");

    char p[400];
    epi_state_t last;
    last_state("rest", p, sizeof p, &last);
    int64_t v = -1;
    CHECK(last.cycle == 300 && epi_state_msg_counter(&last, "mc.attempted.rest", &v) == 0 &&
              (uint64_t)v == r,
          "the last STATE (cycle %lld) has mc.attempted.rest = %lld, the checkpoint's %llu",
          (long long)last.cycle, (long long)v, (unsigned long long)r);
    if (last.cycle >= 0) epi_state_t_decode_cleanup(&last);

    /* the shipped build's epi_loginfo lists it from the end-of-run PARAMS */
    char cmd[1200], want[200];
    static char info[1 << 16];
    snprintf(cmd, sizeof cmd, "'%s/epi_loginfo' '%s' 2>&1", B, p);
    rc = netns_run(cmd, info, sizeof info);
    snprintf(want, sizeof want, "      mc.accepted.rest: %llu\n",
             (unsigned long long)ck.stats.accepted[EPI_MOVE_REST]);
    CHECK(rc == 0 && strstr(info, want), "epi_loginfo (exit %d) lists %s", rc, want);
    CHECK(!strstr(info, "changed:"), "no counter taken for a parameter change");

    /* the Python reader: every move by name, the checkpoint's counters the STATE's */
    snprintf(cmd, sizeof cmd, "PYTHONPATH='%s/python' '%s' '%s/tests/py/check_checkpoint.py' "
             "'%s/rest.ckpt' '%s' 2>&1", B, py ? py : "python3", S, T, p);
    rc = netns_run(cmd, info, sizeof info);
    CHECK(rc == 0 && strstr(info, "ok: mc.accepted.rest = "),
          "the Python reader carries it (exit %d):\n%s", rc, info);
    epi_checkpoint_release(&ck);
  }

  /* a checkpoint of the shipped build, without the move */
  snprintf(opts, sizeof opts, "%s --cycles 100", island);
  rc = run("sim_node", "plain", opts, out, sizeof out);
  CHECK(rc == 0, "the shipped sim_node ran (%d): %s", rc, out);
  epi_checkpoint old;
  if (rc == 0 && read_ckpt("plain", &old)) {
    char p[400];
    epi_state_t last;
    last_state("plain", p, sizeof p, &last);
    CHECK(old.mc_opts.nmoves == 4 && old.mc_opts.weight[EPI_MOVE_REST] == 1.0 &&
              old.stats.attempted[EPI_MOVE_REST] == 0 && old.stats.invalid[EPI_MOVE_REST] == 0 &&
              old.stats.accepted[EPI_MOVE_REST] == 0,
          "read here: rest at weight %g, %llu attempted", old.mc_opts.weight[EPI_MOVE_REST],
          (unsigned long long)old.stats.attempted[EPI_MOVE_REST]);
    for (int k = 0; k < EPI_MOVE_REST; k++) {
      char name[64];
      int64_t v = -1;
      snprintf(name, sizeof name, "mc.attempted.%s", epi_move_name((epi_move_kind)k));
      CHECK(last.cycle == 100 && epi_state_msg_counter(&last, name, &v) == 0 &&
                (uint64_t)v == old.stats.attempted[k] && v > 0 && old.mc_opts.weight[k] == 1.0,
            "%s as stored: %llu, the run's last STATE %lld", name,
            (unsigned long long)old.stats.attempted[k], (long long)v);
    }
    if (last.cycle >= 0) epi_state_t_decode_cleanup(&last);

    char res[600];
    snprintf(res, sizeof res, "--resume '%s/plain.ckpt' --cycles 200", T);
    rc = run(TESTLIB_SIM_NODE, "resumed", res, out, sizeof out);
    epi_checkpoint ck2;
    if (CHECK(rc == 0, "resumed here from it (%d): %s", rc, out) && read_ckpt("resumed", &ck2)) {
      const uint64_t n = attempts(&ck2.stats) - attempts(&old.stats);
      const uint64_t r = ck2.stats.attempted[EPI_MOVE_REST];
      const double z = sds(r, n, 0.25);
      CHECK(ck2.cycle == 200 && z < 5.0,
            "after the resume rest drawn %.4f of %llu attempts, weight says 0.25 (%.1f sd)",
            (double)r / (double)n, (unsigned long long)n, z);
      epi_checkpoint_release(&ck2);
    }
    epi_checkpoint_release(&old);
  }

  /* ... and the other way: the shipped sim_node does not know the move */
  char cmd[1200];
  snprintf(cmd, sizeof cmd, "'%s/sim_node' --resume '%s/rest.ckpt' --cycles 400 --quiet "
           "--lcm-url 'file://%s/x.lcmlog?mode=w' 2>&1", B, T, T);
  rc = netns_run(cmd, out, sizeof out);
  CHECK(rc == 2 && strstr(out, "rest.ckpt") && strstr(out, "move 'rest' is not one this program has"),
        "the shipped sim_node refuses this build's checkpoint, naming the file and the move "
        "(exit %d): %s", rc, out);

  testlib_scratch_done(T);
  return testlib_summary();
}
