/* netns_util.h - helpers for the multi-process LCM tests (control, isolation, fuzz):
 * a private network namespace, child processes with time limits, and reading logs.
 *
 * Networking rule of the project: processes talk over UDP multicast only inside a network
 * namespace the test creates itself.  netns_enter() re-executes the test under
 * `unshare -n` and brings up lo with the multicast route, so nothing leaves the test.
 */
#ifndef EPI_NETNS_UTIL_H
#define EPI_NETNS_UTIL_H

#include <errno.h>
#include <lcm/eventlog.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define NETNS_URL "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304"

/* Re-exec under `unshare -n` (once), then set up lo.  Exits 1 when impossible. */
static __attribute__((unused)) void netns_enter(int argc, char **argv)
{
  (void)argc;
  if (!getenv("EPI_TEST_IN_NETNS")) {
    setenv("EPI_TEST_IN_NETNS", "1", 1);
    char **a = calloc((size_t)argc + 3, sizeof *a);
    a[0] = "unshare";
    a[1] = "-n";
    for (int i = 0; i < argc; i++) a[i + 2] = argv[i];
    execvp("unshare", a);
    fprintf(stderr, "FAIL: cannot exec unshare -n: %s\n", strerror(errno));
    exit(1);
  }
  if (system("ip link set lo up && ip link set lo multicast on && "
             "ip route add 224.0.0.0/4 dev lo") != 0) {
    fprintf(stderr, "FAIL: cannot set up lo in the private network namespace\n");
    exit(1);
  }
  setenv("LCM_DEFAULT_URL", NETNS_URL, 1);
}

static __attribute__((unused)) double netns_now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Start argv[0] (NULL-terminated argv) with stdout/stderr to the file `log` (NULL: inherit). */
static __attribute__((unused)) pid_t netns_spawn(char *const *argv, const char *log)
{
  pid_t p = fork();
  if (p == 0) {
    if (log) {
      FILE *f = fopen(log, "w");
      if (f) {
        dup2(fileno(f), 1);
        dup2(fileno(f), 2);
      }
    }
    execvp(argv[0], argv);
    _exit(127);
  }
  return p;
}

/* Wait for pid at most `seconds`; returns its exit status, or -1 after killing it when it
 * did not finish (or died of a signal: -2 - signal number). */
static __attribute__((unused)) int netns_wait(pid_t pid, double seconds)
{
  double t_end = netns_now() + seconds;
  int st;
  for (;;) {
    pid_t r = waitpid(pid, &st, WNOHANG);
    if (r == pid) return WIFEXITED(st) ? WEXITSTATUS(st) : -2 - WTERMSIG(st);
    if (r < 0) return -1;
    if (netns_now() > t_end) {
      kill(pid, SIGKILL);
      waitpid(pid, &st, 0);
      return -1;
    }
    usleep(10000);
  }
}

/* Wait until file `path` contains `text` (at most `seconds`); 1 if it did. */
static __attribute__((unused)) int netns_wait_text(const char *path, const char *text, double seconds)
{
  double t_end = netns_now() + seconds;
  while (netns_now() < t_end) {
    FILE *f = fopen(path, "r");
    if (f) {
      char buf[8192];
      size_t n = fread(buf, 1, sizeof buf - 1, f);
      fclose(f);
      buf[n] = 0;
      if (strstr(buf, text)) return 1;
    }
    usleep(20000);
  }
  return 0;
}

/* Run a shell command, capturing its stdout+stderr into out (may be NULL); returns the exit
 * status. */
static __attribute__((unused)) int netns_run(const char *cmd, char *out, size_t outlen)
{
  FILE *p = popen(cmd, "r");
  if (!p) return -1;
  size_t n = 0;
  char buf[4096];
  size_t r;
  while ((r = fread(buf, 1, sizeof buf, p)) > 0)
    if (out && n + 1 < outlen) {
      size_t k = r < outlen - 1 - n ? r : outlen - 1 - n;
      memcpy(out + n, buf, k);
      n += k;
    }
  if (out && outlen) out[n] = 0;
  int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* Call fn for every event of a log whose channel equals `channel` (NULL: all). */
typedef void (*netns_event_fn)(const lcm_eventlog_event_t *ev, void *user);
static __attribute__((unused)) long netns_log_each(const char *path, const char *channel, netns_event_fn fn, void *user)
{
  lcm_eventlog_t *log = lcm_eventlog_create(path, "r");
  if (!log) return -1;
  long n = 0;
  lcm_eventlog_event_t *ev;
  while ((ev = lcm_eventlog_read_next_event(log))) {
    if (!channel || !strcmp(ev->channel, channel)) {
      fn(ev, user);
      n++;
    }
    lcm_eventlog_free_event(ev);
  }
  lcm_eventlog_destroy(log);
  return n;
}

/* A log's events kept in memory (netns_log_each with netns_events_keep), to write edited
 * copies of it; at most NETNS_EVENTS_MAX. */
#define NETNS_EVENTS_MAX 512
typedef struct {
  int n;
  lcm_eventlog_event_t *ev[NETNS_EVENTS_MAX];
} netns_events;

static __attribute__((unused)) void netns_events_keep(const lcm_eventlog_event_t *ev, void *user)
{
  netns_events *e = user;
  if (e->n >= NETNS_EVENTS_MAX) return;
  lcm_eventlog_event_t *c = malloc(sizeof *c);
  *c = *ev;
  c->channel = strdup(ev->channel);
  c->data = malloc((size_t)ev->datalen);
  memcpy(c->data, ev->data, (size_t)ev->datalen);
  e->ev[e->n++] = c;
}

static __attribute__((unused)) void netns_events_free(netns_events *e)
{
  for (int i = 0; i < e->n; i++) {
    free(e->ev[i]->channel);
    free(e->ev[i]->data);
    free(e->ev[i]);
  }
  e->n = 0;
}

/* A batch run of an island of radius 4 (run id R, a STATE every 5 cycles, PARAMS only at
 * the start and the end, no annealing) into the log `path`: sim_node's exit status, its
 * output in out. */
static __attribute__((unused)) int netns_island_log(const char *B, const char *S, const char *path,
                                                    int cycles, char *out, size_t outlen)
{
  char cmd[1400];
  snprintf(cmd, sizeof cmd, "'%s/sim_node' '%s/config/island.yaml' --set scene.radius=4 --cycles %d "
           "--set run.publish_every=5 --set run.params_every=0 --set run.id=R --quiet "
           "--set run.anneal_cycles=0 --set run.sample_from=0 "
           "--lcm-url 'file://%s?mode=w' 2>&1", B, S, cycles, path);
  return netns_run(cmd, out, outlen);
}

/* The start of a test that edits a batch island log: EPI_BUILD_DIR and EPI_SOURCE_DIR into B
 * and S, and the scratch directory T (a mkdtemp template).  0, or -1 said on stderr. */
static __attribute__((unused)) int netns_test_dirs(const char **B, const char **S, char *T)
{
  *B = getenv("EPI_BUILD_DIR");
  *S = getenv("EPI_SOURCE_DIR");
  if (!*B || !*S) return fprintf(stderr, "FAIL: EPI_BUILD_DIR / EPI_SOURCE_DIR not set\n"), -1;
  if (!mkdtemp(T)) return perror(T), -1;
  return 0;
}

/* netns_island_log into T/base.lcmlog (its path in base), and its events read into E:
 * sim_node's exit status, its output in out. */
static __attribute__((unused)) int netns_island_events(const char *B, const char *S, const char *T,
                                                       int cycles, char *base, size_t nbase,
                                                       netns_events *E, char *out, size_t outlen)
{
  snprintf(base, nbase, "%s/base.lcmlog", T);
  int rc = netns_island_log(B, S, base, cycles, out, outlen);
  if (rc == 0) netns_log_each(base, NULL, netns_events_keep, E);
  return rc;
}

/* analysis_node of build B started on the log file `log`, outputs into dir, its stderr in
 * dir.err: its pid (netns_wait it). */
static __attribute__((unused)) pid_t netns_spawn_analysis(const char *B, const char *log, const char *dir)
{
  char an[300], url[400], errf[400];
  snprintf(an, sizeof an, "%s/analysis_node", B);
  snprintf(url, sizeof url, "file://%s?mode=r&speed=0", log);
  snprintf(errf, sizeof errf, "%s.err", dir);
  char *argv[] = {an, "--lcm-url", url, "--out", (char *)dir, NULL};
  return netns_spawn(argv, errf);
}

#endif
