/* test_checkpoint_bus.c - issue 9, item 1: a checkpoint requested over the bus writes only
 * a file name inside the operator's --checkpoint-dir (private network namespace).
 *
 * The reproduction of the hole: `sim_node config/island.yaml --paused`, then a request
 * `checkpoint ~/notes.txt` (HOME is a scratch directory here) overwrote the notes.  Now,
 * with raw control_t messages (so that simctl's own checks are bypassed):
 *   - checkpoint $HOME/notes.txt, ../x, a 200-byte name, "" : refused with a reason;
 *   - a symlink planted at the old temporary name (NAME.tmp.<pid>) and one at the name
 *     itself: the first is not followed (the checkpoint is written beside it), the second is
 *     refused ("exists and is not overwritten");
 *   - a request with an empty run id: refused, naming the run;
 *   - a run started without --checkpoint-dir refuses every checkpoint;
 *   - no file outside the directory changes, no temporary file is left in it, the run goes
 *     on (step 10, paused at cycle 10, `stop` ends it with status 0), and the checkpoint
 *     that was written resumes.
 * With --checkpoint-overwrite the same name may be written twice.
 */
#include <sys/stat.h>

#include "epi_control_t.h"
#include "epi_reply_t.h"
#include "netns_util.h"
#include "testlib.h"
#include "msg_decode.h"

static const char *B, *S;
static char T[256];

typedef struct {
  int64_t want;
  int have;
  int ok;
  int64_t cycle;
  char reason[1300], run_id[130];
} waiter;

static void on_reply(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
  waiter *w = user;
  epi_reply_t r;
  if (epi_msg_decode_reply(rbuf->data, rbuf->data_size, &r, NULL, NULL, 0)) return;
  if (r.request_id == w->want && !w->have) {
    w->have = 1;
    w->ok = r.ok;
    w->cycle = r.cycle;
    snprintf(w->reason, sizeof w->reason, "%s", r.reason);
    snprintf(w->run_id, sizeof w->run_id, "%s", r.run_id);
  }
  epi_reply_t_decode_cleanup(&r);
}

/* Send one request; 1 when a reply came within 5 s (then w holds it). */
static int ask(lcm_t *lcm, waiter *w, const char *run_id, const char *command, const char *path,
               int64_t count)
{
  static int64_t id = 1000;
  epi_control_t q = {0, (char *)run_id, "", 1, ++id, "test_checkpoint_bus", (char *)command, "",
                     "", count, (char *)path};
  memset(w, 0, sizeof *w);
  w->want = id;
  epi_control_t_publish(lcm, "EPI_CONTROL", &q);
  double end = netns_now() + 5;
  while (!w->have && netns_now() < end) lcm_handle_timeout(lcm, 50);
  return w->have;
}

static int wait_up(lcm_t *lcm, waiter *w, const char *run)
{
  for (int i = 0; i < 100; i++) {
    static int64_t id = 1;
    epi_control_t q = {0, (char *)run, "", 1, ++id, "test_checkpoint_bus", "get", "run.id", "", 0,
                       ""};
    memset(w, 0, sizeof *w);
    w->want = id;
    epi_control_t_publish(lcm, "EPI_CONTROL", &q);
    double end = netns_now() + 0.2;
    while (!w->have && netns_now() < end) lcm_handle_timeout(lcm, 20);
    if (w->have) return 1;
  }
  return 0;
}

static char *slurp(const char *path)
{
  static char buf[4096];
  FILE *f = fopen(path, "r");
  if (!f) return strcpy(buf, "(missing)");
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  buf[n] = 0;
  fclose(f);
  return buf;
}

/* Names in dir, sorted, one line each (for "nothing else changed"). */
static void listing(const char *dir, char *out, size_t len)
{
  char cmd[600];
  snprintf(cmd, sizeof cmd, "cd '%s' && ls -lA --time-style=+%%s . | sed 1d | awk '{print $1, $5, $6, $7, $8, $9}' && md5sum * 2>/dev/null", dir);
  netns_run(cmd, out, len);
}

int main(int argc, char **argv)
{
  B = getenv("EPI_BUILD_DIR");
  S = getenv("EPI_SOURCE_DIR");
  if (!B || !S) return fprintf(stderr, "FAIL: EPI_BUILD_DIR / EPI_SOURCE_DIR not set\n"), 1;
  netns_enter(argc, argv);
  snprintf(T, sizeof T, "/tmp/test_checkpoint_bus.%d", (int)getpid());
  char home[300], ckdir[300], notes[400], cfg[300], sim[300], err[300], err2[300];
  snprintf(home, sizeof home, "%s/home", T);
  snprintf(ckdir, sizeof ckdir, "%s/ck", T);
  mkdir(T, 0777);
  mkdir(home, 0777);
  mkdir(ckdir, 0777);
  snprintf(notes, sizeof notes, "%s/notes.txt", home);
  FILE *f = fopen(notes, "w");
  fputs("my notes, not a checkpoint\n", f);
  fclose(f);
  setenv("HOME", home, 1);
  snprintf(cfg, sizeof cfg, "%s/config/island.yaml", S);
  snprintf(sim, sizeof sim, "%s/sim_node", B);
  snprintf(err, sizeof err, "%s/sim.err", T);
  snprintf(err2, sizeof err2, "%s/sim2.err", T);

  char *sargv[] = {sim, cfg, "--paused", "--set", "run.id=BUS", "--checkpoint-dir", ckdir,
                   "--set", "run.progress_every=0", NULL};
  pid_t simp = netns_spawn(sargv, err);
  lcm_t *lcm = lcm_create(NETNS_URL);
  if (!CHECK(lcm != NULL, "lcm_create")) return testlib_summary();
  waiter w;
  lcm_subscription_t *sub = lcm_subscribe(lcm, "EPI_REPLY", on_reply, &w);
  lcm_subscription_set_queue_capacity(sub, 1000);
  if (!CHECK(wait_up(lcm, &w, "BUS"), "the run answers")) return testlib_summary();

  /* the symlinks: at the old predictable temporary name, and at a name */
  char planted[600], taken[600];
  snprintf(planted, sizeof planted, "%s/good.ckpt.tmp.%d", ckdir, (int)simp);
  snprintf(taken, sizeof taken, "%s/taken.ckpt", ckdir);
  CHECK(symlink(notes, planted) == 0 && symlink(notes, taken) == 0, "symlinks planted");
  char home_before[4096];
  listing(home, home_before, sizeof home_before);

  char far[260];
  memset(far, 'a', 200);
  far[200] = 0;
  static const struct {
    const char *run, *path, *reason;
  } bad[] = {
      {"BUS", NULL /* $HOME/notes.txt */, "not a file name"},
      {"BUS", "../x", "not a file name"},
      {"BUS", "..", "not a file name"},
      {"BUS", "", "needs a NAME"},
      {"BUS", NULL /* 200 bytes */, "longer than 128"},
      {"BUS", "a\nb", "character other than"},
      {"BUS", "taken.ckpt", "exists and is not overwritten"},
      {"", "fine.ckpt", "without a run id"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
    const char *p = bad[i].path ? bad[i].path : i == 0 ? notes : far;
    int got = ask(lcm, &w, bad[i].run, "checkpoint", p, 0);
    CHECK(got && !w.ok && strstr(w.reason, bad[i].reason),
          "checkpoint '%.40s' (run id '%s') refused with '%s': %s", p, bad[i].run,
          bad[i].reason, got ? w.reason : "(no reply)");
  }
  CHECK(ask(lcm, &w, "", "stop", "", 0) && !w.ok && strstr(w.reason, "'BUS'"),
        "stop without a run id refused, naming the run: %s", w.reason);
  CHECK(ask(lcm, &w, "", "get", "", 0) && !w.ok, "get without a run id refused too: %s", w.reason);

  /* the one that is fine, beside the planted symlink */
  CHECK(ask(lcm, &w, "BUS", "checkpoint", "good.ckpt", 0) && w.ok &&
            strstr(w.reason, "written to"), "checkpoint good.ckpt written: %s", w.reason);
  char home_after[4096];
  listing(home, home_after, sizeof home_after);
  CHECK(!strcmp(home_before, home_after), "nothing in HOME changed");
  CHECK_STR(slurp(notes), "my notes, not a checkpoint", "notes.txt intact");
  struct stat st;
  CHECK(lstat(planted, &st) == 0 && S_ISLNK(st.st_mode), "the planted symlink is still a symlink");
  CHECK(lstat(taken, &st) == 0 && S_ISLNK(st.st_mode), "the symlink at taken.ckpt is untouched");
  char good[600];
  snprintf(good, sizeof good, "%s/good.ckpt", ckdir);
  CHECK(lstat(good, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 1000,
        "good.ckpt is a regular file of %lld bytes", (long long)st.st_size);
  char cmd[2400], out[8192];
  snprintf(cmd, sizeof cmd, "ls -A '%s' | grep -v -e '^good.ckpt$' -e '^taken.ckpt$' -e '^good.ckpt.tmp.%d$'",
           ckdir, (int)simp);
  CHECK(netns_run(cmd, out, sizeof out) == 1, "no other file in the directory (no temporary left): %s", out);
  CHECK(ask(lcm, &w, "BUS", "checkpoint", "good.ckpt", 0) && !w.ok &&
            strstr(w.reason, "not overwritten"), "a second good.ckpt is refused: %s", w.reason);

  /* the run goes on */
  CHECK(ask(lcm, &w, "BUS", "step", "", 10) && w.ok, "step 10: %s", w.reason);
  int at10 = 0;
  for (int i = 0; i < 100 && !at10; i++) {
    at10 = ask(lcm, &w, "BUS", "get", "", 0) && w.ok && w.cycle == 10;
    if (!at10) usleep(50000);
  }
  CHECK(at10, "the run stepped to cycle 10 (%lld)", (long long)w.cycle);
  CHECK(ask(lcm, &w, "BUS", "stop", "", 0) && w.ok, "stop: %s", w.reason);
  CHECK_EQ_INT(netns_wait(simp, 30), 0, "sim_node exit status");
  CHECK_STR(slurp(err), "11 refused", "sim_node counted the refusals: %s", slurp(err));

  /* the checkpoint is a good one */
  snprintf(cmd, sizeof cmd, "'%s' --resume '%s' --cycles 20 --quiet --lcm-url 'file://%s/r.lcmlog?mode=w' 2>&1",
           sim, good, T);
  CHECK(netns_run(cmd, out, sizeof out) == 0, "sim_node --resume good.ckpt: %s", out);

  /* no --checkpoint-dir: every checkpoint refused */
  char *s2argv[] = {sim, cfg, "--paused", "--set", "run.id=BARE", NULL};
  pid_t s2 = netns_spawn(s2argv, err2);
  CHECK(wait_up(lcm, &w, "BARE"), "the bare run answers");
  CHECK(ask(lcm, &w, "BARE", "checkpoint", "x.ckpt", 0) && !w.ok &&
            strstr(w.reason, "no checkpoint directory"), "bare run refuses: %s", w.reason);
  ask(lcm, &w, "BARE", "stop", "", 0);
  CHECK_EQ_INT(netns_wait(s2, 30), 0, "bare sim_node exit status");

  /* --checkpoint-overwrite: the operator allows replacing */
  char *s3argv[] = {sim, cfg, "--paused", "--set", "run.id=OVR", "--checkpoint-dir", ckdir,
                    "--checkpoint-overwrite", NULL};
  pid_t s3 = netns_spawn(s3argv, err2);
  CHECK(wait_up(lcm, &w, "OVR"), "the overwriting run answers");
  CHECK(ask(lcm, &w, "OVR", "checkpoint", "good.ckpt", 0) && w.ok, "good.ckpt replaced: %s",
        w.reason);
  CHECK(ask(lcm, &w, "OVR", "checkpoint", "taken.ckpt", 0) && w.ok, "taken.ckpt replaced: %s",
        w.reason);
  CHECK(lstat(taken, &st) == 0 && S_ISREG(st.st_mode), "the symlink was replaced by a file, not followed");
  CHECK_STR(slurp(notes), "my notes, not a checkpoint", "notes.txt still intact");
  ask(lcm, &w, "OVR", "stop", "", 0);
  CHECK_EQ_INT(netns_wait(s3, 30), 0, "overwriting sim_node exit status");

  /* simctl's own check (client side) */
  snprintf(cmd, sizeof cmd, "'%s/simctl' --run-id BUS --timeout 0.5 checkpoint '%s' 2>&1", B, notes);
  CHECK(netns_run(cmd, out, sizeof out) == 2 && strstr(out, "not a file name"),
        "simctl refuses a path itself: %s", out);
  lcm_destroy(lcm);
  testlib_scratch_done(T);
  return testlib_summary();
}
