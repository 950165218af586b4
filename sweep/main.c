/* epi_sweep - a sweep of batch runs from one spec (sweep/spec.h), in three steps that any
 * executor can drive (scripts/sweep-run: GNU parallel, ssh hosts, Slurm arrays):
 *
 *   epi_sweep plan SPEC [--out DIR] [--yaml | --count]
 *   epi_sweep run-one SPEC INDEX [--out DIR] [--bin DIR]
 *   epi_sweep prepare SPEC INDEX [--out DIR]
 *   epi_sweep run-dir RUNDIR [--bin DIR]
 *   epi_sweep collect SPEC [--out DIR]
 *   epi_sweep get SPEC name|title|out|plot|runs|points|seeds|keys|pictures|movie [--out DIR]
 *
 * plan lists the runs (index, key=value, seed, output directory); run-one runs one (sim_node
 * into DIR/runs/NNNN/run.lcmlog, then analysis_node; skipped when its marker says it is
 * complete); prepare and run-dir are run-one's two halves, for hosts without shared storage
 * (prepare writes RUNDIR/config.yaml and RUNDIR/pending where the spec is, run-dir runs what
 * they say wherever RUNDIR was copied to); collect writes DIR/runs.csv, points.csv, profiles.csv (collect.h).  --bin is
 * where sim_node and analysis_node are (default $EPI_BUILD_DIR, else epi_sweep's own
 * directory).  Exit status: 0 fine, 1 a run failed or (collect) runs are missing, 2 usage
 * or a bad spec.
 */
#include <getopt.h>
#include <libgen.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "collect.h"
#include "plan.h"
#include "run_one.h"
#include "spec.h"

static void usage(FILE *f)
{
  fputs("usage: epi_sweep plan SPEC [--out DIR] [--yaml | --count]\n"
        "       epi_sweep run-one SPEC INDEX [--out DIR] [--bin DIR]\n"
        "       epi_sweep prepare SPEC INDEX [--out DIR]\n"
        "       epi_sweep run-dir RUNDIR [--bin DIR]\n"
        "       epi_sweep collect SPEC [--out DIR]\n"
        "       epi_sweep get SPEC name|title|out|plot|runs|points|seeds|keys|pictures|movie\n"
        "SPEC is a sweep spec (config/paper/FIG.yaml; docs/figures.md has the format).\n",
        f);
}

static void default_bindir(char *buf, size_t len)
{
  const char *env = getenv("EPI_BUILD_DIR");
  if (env && *env) {
    snprintf(buf, len, "%s", env);
    return;
  }
  char self[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) {
    snprintf(buf, len, ".");
    return;
  }
  self[n] = 0;
  snprintf(buf, len, "%s", dirname(self));
}

static int get_field(const epi_sweep_spec *sp, const char *field)
{
  if (!strcmp(field, "name")) printf("%s\n", sp->name);
  else if (!strcmp(field, "title")) printf("%s\n", sp->title);
  else if (!strcmp(field, "out")) printf("%s\n", sp->out);
  else if (!strcmp(field, "plot")) printf("%s\n", sp->plot);
  else if (!strcmp(field, "runs")) printf("%zu\n", sp->nruns);
  else if (!strcmp(field, "points")) printf("%zu\n", sp->npoints);
  else if (!strcmp(field, "seeds")) printf("%zu\n", sp->nseeds);
  else if (!strcmp(field, "keys")) /* the varied keys, one a line */
    for (size_t a = 0; a < sp->naxes; a++) printf("%s\n", sp->axis[a].key);
  else if (!strcmp(field, "pictures")) { /* RUN CYCLE|last COLOR */
    for (size_t i = 0; i < sp->npictures; i++) {
      const epi_sweep_picture *p = &sp->picture[i];
      if (p->cycle < 0) printf("%ld last %s\n", p->run, p->color);
      else printf("%ld %ld %s\n", p->run, p->cycle, p->color);
    }
  } else if (!strcmp(field, "movie")) { /* RUN EVERY COLOR */
    if (sp->has_movie) printf("%ld %ld %s\n", sp->movie.run, sp->movie.cycle, sp->movie.color);
  } else {
    fprintf(stderr, "epi_sweep get: unknown field '%s', allowed name, title, out, plot, runs, "
            "points, seeds, keys, pictures, movie\n", field);
    return 2;
  }
  return 0;
}

int main(int argc, char **argv)
{
  static const struct option opts[] = {{"out", required_argument, NULL, 'o'},
                                       {"bin", required_argument, NULL, 'b'},
                                       {"yaml", no_argument, NULL, 'y'},
                                       {"count", no_argument, NULL, 'c'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *out = NULL;
  char bindir[PATH_MAX];
  int yaml = 0, count = 0, c;
  default_bindir(bindir, sizeof bindir);
  while ((c = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
    switch (c) {
    case 'o': out = optarg; break;
    case 'b': snprintf(bindir, sizeof bindir, "%s", optarg); break;
    case 'y': yaml = 1; break;
    case 'c': count = 1; break;
    case 'h': usage(stdout); return 0;
    default: usage(stderr); return 2;
    }
  }
  int nargs = argc - optind;
  char **args = argv + optind;
  if (nargs < 2) {
    usage(stderr);
    return 2;
  }
  const char *cmd = args[0], *spec_path = args[1];
  int want = !strcmp(cmd, "run-one") || !strcmp(cmd, "get") || !strcmp(cmd, "prepare") ? 3 : 2;
  if (strcmp(cmd, "plan") && strcmp(cmd, "run-one") && strcmp(cmd, "collect") &&
      strcmp(cmd, "get") && strcmp(cmd, "prepare") && strcmp(cmd, "run-dir")) {
    fprintf(stderr, "epi_sweep: unknown command '%s', allowed plan, run-one, prepare, run-dir, "
            "collect, get\n", cmd);
    return 2;
  }
  if (nargs != want) {
    fprintf(stderr, "epi_sweep %s: expected %d argument%s after the command, got %d\n", cmd,
            want - 1, want > 2 ? "s" : "", nargs - 1);
    usage(stderr);
    return 2;
  }
  char err[2048];
  if (!strcmp(cmd, "run-dir")) { /* no spec: the directory holds the run */
    int r = epi_sweep_run_dir(args[1], bindir, err, sizeof err);
    if (r) fprintf(stderr, "epi_sweep: run %s failed: %s\n", args[1], err);
    else printf("epi_sweep: run %s done\n", args[1]);
    return r ? 1 : 0;
  }
  static epi_sweep_spec sp; /* large: not on the stack */
  if (epi_sweep_spec_load(&sp, spec_path, out, err, sizeof err)) {
    fprintf(stderr, "epi_sweep: %s\n", err);
    return 2;
  }
  int rc = 0;
  if (!strcmp(cmd, "plan")) {
    if (count) printf("%zu\n", sp.nruns);
    else if (yaml) rc = epi_sweep_plan_yaml(&sp, stdout, err, sizeof err) ? 1 : 0;
    else epi_sweep_plan_print(&sp, stdout);
    if (rc) fprintf(stderr, "epi_sweep plan: %s\n", err);
  } else if (!strcmp(cmd, "get")) {
    rc = get_field(&sp, args[2]);
  } else if (!strcmp(cmd, "run-one") || !strcmp(cmd, "prepare")) {
    const int prep = !strcmp(cmd, "prepare");
    long index;
    if (epi_cli_parse_long("INDEX", args[2], 0, (long)sp.nruns - 1, &index, err, sizeof err)) {
      fprintf(stderr, "epi_sweep %s: %s (%s has %zu runs)\n", cmd, err, spec_path, sp.nruns);
      rc = 2;
    } else {
      int skipped;
      int r = prep ? epi_sweep_run_prepare(&sp, (size_t)index, &skipped, err, sizeof err)
                   : epi_sweep_run_one(&sp, (size_t)index, bindir, &skipped, err, sizeof err);
      char dir[EPI_SWEEP_PATH_LEN + 32];
      epi_sweep_spec_run_dir(&sp, (size_t)index, dir, sizeof dir);
      if (r) fprintf(stderr, "epi_sweep: run %ld failed: %s\n", index, err);
      else printf("epi_sweep: run %ld %s: %s\n", index,
                  skipped ? "already complete" : prep ? "prepared" : "done", dir);
      rc = r ? 1 : 0;
    }
  } else {
    int r = epi_sweep_collect(&sp, stderr, err, sizeof err);
    if (r < 0) fprintf(stderr, "epi_sweep collect: %s\n", err);
    rc = r ? 1 : 0;
  }
  epi_sweep_spec_free(&sp);
  return rc;
}
