/* run_one.c - one run of a sweep: its configuration, sim_node into a file:// log, then
 * analysis_node on that log, then the marker.
 *
 * DIR/complete is written last (renamed into place), and holds the run's configuration and
 * analysis window: a run counts as complete only when that text matches what the spec asks
 * for now, so an edited spec reruns exactly the runs it changed, and a run killed half-way
 * (no marker) runs again.  A failure leaves DIR/failed with the reason and the log to read.
 */
#include "run_one.h"

#include <errno.h>
#include <fcntl.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "files.h"

extern char **environ;

/* Run argv with stdout and stderr into log; its exit status, or -1 with a message. */
static int spawn_wait(char *const argv[], const char *log, char *err, size_t errlen)
{
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addclose(&fa, 0);
  pid_t pid;
  int rc = posix_spawn(&pid, argv[0], &fa, NULL, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc) {
    snprintf(err, errlen, "cannot start %s: %s", argv[0], strerror(rc));
    return -1;
  }
  int st;
  while (waitpid(pid, &st, 0) < 0)
    if (errno != EINTR) {
      snprintf(err, errlen, "waiting for %s: %s", argv[0], strerror(errno));
      return -1;
    }
  if (WIFSIGNALED(st)) {
    snprintf(err, errlen, "%s was killed by signal %d", argv[0], WTERMSIG(st));
    return -1;
  }
  return WEXITSTATUS(st);
}

/* The marker's text: the configuration and the analysis window. */
static char *marker_text(const epi_config *cfg, long from_cycle, char *err, size_t errlen)
{
  char *yaml = epi_config_to_yaml(cfg, err, errlen);
  if (!yaml) return NULL;
  size_t n = strlen(yaml) + 64;
  char *t = malloc(n);
  if (t) snprintf(t, n, "%s# analysis_node --from-cycle %ld\n", yaml, from_cycle);
  free(yaml);
  return t;
}

int epi_sweep_run_is_complete(const epi_sweep_spec *sp, size_t run, char *err, size_t errlen)
{
  char dir[EPI_SWEEP_PATH_LEN + 32], path[EPI_SWEEP_PATH_LEN + 64];
  epi_sweep_spec_run_dir(sp, run, dir, sizeof dir);
  snprintf(path, sizeof path, "%s/complete", dir);
  epi_config *cfg = malloc(sizeof *cfg);
  if (!cfg || epi_sweep_spec_config(sp, run, cfg, err, errlen)) {
    free(cfg);
    return -1;
  }
  char *want = marker_text(cfg, epi_sweep_spec_from_cycle(sp, cfg), err, errlen);
  free(cfg);
  if (!want) return -1;
  char *have = epi_sweep_read_file(path, NULL);
  int done = have && !strcmp(have, want);
  free(have);
  free(want);
  return done;
}

/* Record the failure in DIR/failed and in err. */
static int failed(const char *dir, const char *prog, int rc, char *err, size_t errlen,
                  const char *log)
{
  char msg[1024], path[EPI_SWEEP_PATH_LEN + 64];
  if (rc < 0) snprintf(msg, sizeof msg, "%s: %s", prog, err);
  else snprintf(msg, sizeof msg, "%s exited with status %d", prog, rc);
  snprintf(err, errlen, "%s; log %s", msg, log);
  snprintf(path, sizeof path, "%s/failed", dir);
  char text[1200];
  snprintf(text, sizeof text, "%s\n", err);
  epi_sweep_write_file(path, text, NULL, 0);
  return 1;
}

int epi_sweep_run_prepare(const epi_sweep_spec *sp, size_t run, int *skipped, char *err,
                          size_t errlen)
{
  char dir[EPI_SWEEP_PATH_LEN + 32], path[EPI_SWEEP_PATH_LEN + 64];
  *skipped = 0;
  if (run >= sp->nruns) {
    snprintf(err, errlen, "run %zu: the spec has runs 0 .. %zu", run, sp->nruns - 1);
    return -1;
  }
  int done = epi_sweep_run_is_complete(sp, run, err, errlen);
  if (done < 0) return -1;
  if (done) {
    *skipped = 1;
    return 0;
  }
  epi_sweep_spec_run_dir(sp, run, dir, sizeof dir);
  if (epi_sweep_mkdirs(dir, err, errlen)) return -1;
  /* a stale result must not survive a rerun that fails */
  static const char *const stale[] = {"complete", "failed", "summary.yaml", "profile.csv", NULL};
  for (int i = 0; stale[i]; i++) {
    snprintf(path, sizeof path, "%s/%s", dir, stale[i]);
    unlink(path);
  }
  epi_config *cfg = malloc(sizeof *cfg);
  if (!cfg || epi_sweep_spec_config(sp, run, cfg, err, errlen)) {
    free(cfg);
    return -1;
  }
  char *yaml = epi_config_to_yaml(cfg, err, errlen);
  char *marker = yaml ? marker_text(cfg, epi_sweep_spec_from_cycle(sp, cfg), err, errlen) : NULL;
  free(cfg);
  int rc = -1;
  snprintf(path, sizeof path, "%s/config.yaml", dir);
  if (marker && !epi_sweep_write_file(path, yaml, err, errlen)) {
    snprintf(path, sizeof path, "%s/pending", dir);
    rc = epi_sweep_write_file(path, marker, err, errlen) ? -1 : 0;
  }
  free(yaml);
  free(marker);
  return rc;
}

int epi_sweep_run_dir(const char *dir, const char *bindir, char *err, size_t errlen)
{
  char path[EPI_SWEEP_PATH_LEN + 64], url[EPI_SWEEP_PATH_LEN + 96], sim[EPI_SWEEP_PATH_LEN],
      ana[EPI_SWEEP_PATH_LEN], simlog[EPI_SWEEP_PATH_LEN + 64], analog[EPI_SWEEP_PATH_LEN + 64],
      conf[EPI_SWEEP_PATH_LEN + 64], pending[EPI_SWEEP_PATH_LEN + 64], from[32];
  if (strlen(dir) >= EPI_SWEEP_PATH_LEN) {
    snprintf(err, errlen, "run directory '%.64s...' is longer than %d bytes", dir,
             EPI_SWEEP_PATH_LEN - 1);
    return -1;
  }
  /* the window comes from the marker's last line, so the run is what prepare wrote */
  snprintf(pending, sizeof pending, "%s/pending", dir);
  char *marker = epi_sweep_read_file(pending, NULL);
  const char *line = marker ? strstr(marker, "# analysis_node --from-cycle ") : NULL;
  long from_cycle = -1;
  if (!line || sscanf(line, "# analysis_node --from-cycle %ld", &from_cycle) != 1 || from_cycle < 0) {
    snprintf(err, errlen, "%s: %s (epi_sweep prepare writes it)", pending,
             marker ? "no '# analysis_node --from-cycle N' line" : strerror(errno));
    free(marker);
    return -1;
  }
  free(marker);
  snprintf(conf, sizeof conf, "%s/config.yaml", dir);
  snprintf(sim, sizeof sim, "%s/sim_node", bindir);
  snprintf(ana, sizeof ana, "%s/analysis_node", bindir);
  snprintf(simlog, sizeof simlog, "%s/sim.log", dir);
  snprintf(analog, sizeof analog, "%s/analysis.log", dir);
  snprintf(url, sizeof url, "file://%s/run.lcmlog?mode=w", dir);
  char *sim_argv[] = {sim, conf, "--quiet", "--lcm-url", url, NULL};
  int rc = spawn_wait(sim_argv, simlog, err, errlen);
  if (rc) return failed(dir, "sim_node", rc, err, errlen, simlog);
  snprintf(url, sizeof url, "file://%s/run.lcmlog?mode=r&speed=0", dir);
  snprintf(from, sizeof from, "%ld", from_cycle);
  char *ana_argv[] = {ana, "--lcm-url", url, "--out", (char *)dir, "--from-cycle", from, NULL};
  rc = spawn_wait(ana_argv, analog, err, errlen);
  if (rc) return failed(dir, "analysis_node", rc, err, errlen, analog);
  /* the marker, last: a run is complete only once everything else is written */
  snprintf(path, sizeof path, "%s/complete", dir);
  if (rename(pending, path)) {
    snprintf(err, errlen, "cannot rename %s to %s: %s", pending, path, strerror(errno));
    return -1;
  }
  return 0;
}

int epi_sweep_run_one(const epi_sweep_spec *sp, size_t run, const char *bindir, int *skipped,
                      char *err, size_t errlen)
{
  int rc = epi_sweep_run_prepare(sp, run, skipped, err, errlen);
  if (rc || *skipped) return rc;
  char dir[EPI_SWEEP_PATH_LEN + 32];
  epi_sweep_spec_run_dir(sp, run, dir, sizeof dir);
  return epi_sweep_run_dir(dir, bindir, err, errlen);
}
