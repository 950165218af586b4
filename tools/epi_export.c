/* epi_export - the states of a log as VTK XML PolyData files for ParaView and other viewers.
 *
 *   epi_export LOG DIR [--run ID] [--every N]
 *
 * For every state of the run (the first run of the log unless --run), two files:
 *   DIR/cells_CYCLE.vtp      the cells as polygons; cell data: id, row (from the free edge,
 *                            0 in a periodic tissue), area, perimeter, aspect (long over short
 *                            axis of the second-moment tensor), sides, pressure, J, K and
 *                            traction (a vector, zero without a substrate layer); point data:
 *                            the mesh's vertex id
 *   DIR/junctions_CYCLE.vtp  the cell-cell junctions as lines; cell data: tension (the
 *                            ablation protocol's T_e, analytic: model/tension.h), length, and
 *                            the two cells
 * and DIR/run.pvd, a time series (timestep = MC cycle) with the two files of a state as
 * parts 0 and 1.  Every cell's points are its own ring, unwrapped (model's
 * epi_mesh_cell_unwrap), so that cells across a periodic boundary are drawn whole; merge
 * the shared vertices with ParaView's Clean filter if needed (the vertex array says which
 * they are).  Rows, shape, tension come from model/ (rows.h, geometry.h, tension.h) on the
 * mesh rebuilt from the message with the parameters of the run's PARAMS (its config_yaml).
 *
 * Pressure is the cell's P = -dE_i/da_i = -2 lambda (a_i - a0), the pressure of the area
 * term of Eq. 7 (positive when the cell is compressed below a0).
 *
 * Format: ascii DataArrays (readable, and checkable by xmllint against
 * tests/vtk/vtk_polydata_subset.xsd).  Exit status: 0, 1 bad or damaged log, 2 usage.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "config.h"
#include "geometry.h"
#include "cli.h"
#include "log_reader.h"
#include "msg_decode.h"
#include "rows.h"
#include "state_msg.h"
#include "tension.h"
#include "version.h"

static void usage(FILE *f)
{
  fprintf(f,
          "usage: epi_export LOG DIR [--run ID] [--every N]\n"
          "  Write every state of LOG as VTK XML PolyData: DIR/cells_CYCLE.vtp (polygons with\n"
          "  row, area, perimeter, aspect, sides, pressure, J, K, traction) and\n"
          "  DIR/junctions_CYCLE.vtp (lines with tension, length, cells), and DIR/run.pvd,\n"
          "  the time series for ParaView.\n"
          "  --run ID    the run to export (default: the first of the log)\n"
          "  --every N   every N-th state only (default 1)\n"
          "  --help, --version\n"
          "exit: 0 ok, 1 bad or damaged log, 2 usage\n");
}

/* One DataArray of n tuples of ncomp values: ints or doubles (%.17g: exact). */
static void array_begin(FILE *f, const char *type, const char *name, int ncomp)
{
  fprintf(f, "        <DataArray type=\"%s\" Name=\"%s\"", type, name);
  if (ncomp > 1) fprintf(f, " NumberOfComponents=\"%d\"", ncomp);
  fprintf(f, " format=\"ascii\">\n");
}
static void array_end(FILE *f) { fprintf(f, "\n        </DataArray>\n"); }
static void put_double(FILE *f, double v, size_t i)
{
  fprintf(f, "%s%.17g", i % 6 ? " " : (i ? "\n          " : "          "), v);
}
static void put_int(FILE *f, long v, size_t i)
{
  fprintf(f, "%s%ld", i % 12 ? " " : (i ? "\n          " : "          "), v);
}

static void file_begin(FILE *f, size_t npoints, size_t nlines, size_t npolys)
{
  fprintf(f, "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
             "header_type=\"UInt64\">\n"
             "  <PolyData>\n"
             "    <Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"0\" NumberOfLines=\"%zu\" "
             "NumberOfStrips=\"0\" NumberOfPolys=\"%zu\">\n",
          npoints, nlines, npolys);
}

static void points(FILE *f, const double *xy, size_t n)
{
  fprintf(f, "      <Points>\n");
  array_begin(f, "Float64", "Points", 3);
  for (size_t i = 0; i < n; i++) {
    put_double(f, xy[2 * i], 3 * i);
    put_double(f, xy[2 * i + 1], 3 * i + 1);
    put_double(f, 0.0, 3 * i + 2);
  }
  array_end(f);
  fprintf(f, "      </Points>\n");
}

/* Lines or Polys: connectivity 0 .. total-1 in order, and the running offsets. */
static void topology(FILE *f, const char *what, const int *len, size_t n)
{
  fprintf(f, "      <%s>\n", what);
  array_begin(f, "Int64", "connectivity", 1);
  size_t k = 0;
  for (size_t c = 0; c < n; c++)
    for (int j = 0; j < len[c]; j++, k++) put_int(f, (long)k, k);
  array_end(f);
  array_begin(f, "Int64", "offsets", 1);
  long off = 0;
  for (size_t c = 0; c < n; c++) put_int(f, off += len[c], c);
  array_end(f);
  fprintf(f, "      </%s>\n", what);
}

static int write_cells(const char *path, const epi_mesh *m, const epi_rows *rows,
                       const epi_params *p, const epi_state_t *s, char *err, size_t errlen)
{
  FILE *f = fopen(path, "w");
  if (!f) return snprintf(err, errlen, "%s: %s", path, strerror(errno)), -1;
  const size_t nc = m->nc;
  size_t np = 0;
  for (size_t c = 0; c < nc; c++) np += (size_t)m->cell[c].n;
  double *xy = malloc(2 * (np ? np : 1) * sizeof *xy);
  double *aspect = malloc((nc ? nc : 1) * sizeof *aspect);
  int *len = malloc((nc ? nc : 1) * sizeof *len);
  if (!xy || !aspect || !len) {
    free(xy), free(aspect), free(len), fclose(f);
    return snprintf(err, errlen, "out of memory"), -1;
  }
  size_t k = 0;
  for (size_t c = 0; c < nc; c++) {
    double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
    int n = epi_mesh_cell_unwrap(m, c, x, y);
    len[c] = n;
    for (int j = 0; j < n; j++, k++) xy[2 * k] = x[j], xy[2 * k + 1] = y[j];
    epi_polygon_long_axis(x, y, n, &aspect[c]);
  }
  file_begin(f, np, 0, nc);
  fprintf(f, "      <PointData Scalars=\"vertex\">\n");
  array_begin(f, "Int32", "vertex", 1);
  k = 0;
  for (size_t c = 0; c < nc; c++) {
    const epi_ring_slot *r = epi_mesh_ring(m, c);
    for (int j = 0; j < len[c]; j++, k++) put_int(f, r[j].v, k);
  }
  array_end(f);
  fprintf(f, "      </PointData>\n      <CellData Scalars=\"row\" Vectors=\"traction\">\n");
  array_begin(f, "Int32", "id", 1);
  for (size_t c = 0; c < nc; c++) put_int(f, (long)c, c);
  array_end(f);
  array_begin(f, "Int32", "row", 1);
  for (size_t c = 0; c < nc; c++) put_int(f, rows->row[c], c);
  array_end(f);
  array_begin(f, "Int32", "sides", 1);
  for (size_t c = 0; c < nc; c++) put_int(f, len[c], c);
  array_end(f);
  struct { const char *name; int what; } dbl[] = {{"area", 0}, {"perimeter", 1}, {"aspect", 2},
                                                  {"pressure", 3}, {"J", 4}, {"K", 5}};
  for (size_t q = 0; q < sizeof dbl / sizeof dbl[0]; q++) {
    array_begin(f, "Float64", dbl[q].name, 1);
    for (size_t c = 0; c < nc; c++) {
      const epi_cell *cl = &m->cell[c];
      double v = dbl[q].what == 0   ? cl->area
                 : dbl[q].what == 1 ? cl->perim
                 : dbl[q].what == 2 ? aspect[c]
                 : dbl[q].what == 3 ? -2.0 * p->lambda * (cl->area - p->a0)
                 : dbl[q].what == 4 ? cl->J
                                    : cl->K;
      put_double(f, v, c);
    }
    array_end(f);
  }
  array_begin(f, "Float64", "traction", 3);
  const int has_tr = s->nb == s->nc && s->nb > 0;
  for (size_t c = 0; c < nc; c++) {
    put_double(f, has_tr ? s->traction_x[c] : 0.0, 3 * c);
    put_double(f, has_tr ? s->traction_y[c] : 0.0, 3 * c + 1);
    put_double(f, 0.0, 3 * c + 2);
  }
  array_end(f);
  fprintf(f, "      </CellData>\n");
  points(f, xy, np);
  topology(f, "Polys", len, nc);
  fprintf(f, "    </Piece>\n  </PolyData>\n</VTKFile>\n");
  free(xy), free(aspect), free(len);
  if (fclose(f)) return snprintf(err, errlen, "%s: %s", path, strerror(errno)), -1;
  return 0;
}

static int write_junctions(const char *path, const epi_mesh *m, const epi_params *p,
                           size_t *count, char *err, size_t errlen)
{
  size_t nj = epi_mesh_junctions(m, NULL, 0);
  epi_junction *js = malloc((nj ? nj : 1) * sizeof *js);
  double *xy = malloc(4 * (nj ? nj : 1) * sizeof *xy);
  double *T = malloc((nj ? nj : 1) * sizeof *T);
  int *len = malloc((nj ? nj : 1) * sizeof *len);
  FILE *f = NULL;
  int rc = -1;
  if (!js || !xy || !T || !len) {
    snprintf(err, errlen, "out of memory");
    goto out;
  }
  epi_mesh_junctions(m, js, nj);
  for (size_t i = 0; i < nj; i++) {
    /* the junction's end points as cell c1's unwrapped ring has them (slot k1 -> k1+1) */
    double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
    int n = epi_mesh_cell_unwrap(m, (size_t)js[i].c1, x, y);
    int k1 = js[i].k1, k2 = (k1 + 1) % n;
    xy[4 * i] = x[k1], xy[4 * i + 1] = y[k1], xy[4 * i + 2] = x[k2], xy[4 * i + 3] = y[k2];
    len[i] = 2;
    if (epi_tension_analytic(m, p, &js[i], &T[i], NULL)) {
      snprintf(err, errlen, "tension of junction %zu (cells %d, %d) failed", i, js[i].c1,
               js[i].c2);
      goto out;
    }
  }
  if (!(f = fopen(path, "w"))) {
    snprintf(err, errlen, "%s: %s", path, strerror(errno));
    goto out;
  }
  file_begin(f, 2 * nj, nj, 0);
  fprintf(f, "      <CellData Scalars=\"tension\">\n");
  array_begin(f, "Float64", "tension", 1);
  for (size_t i = 0; i < nj; i++) put_double(f, T[i], i);
  array_end(f);
  array_begin(f, "Float64", "length", 1);
  for (size_t i = 0; i < nj; i++) put_double(f, epi_junction_length(m, &js[i]), i);
  array_end(f);
  array_begin(f, "Int32", "cells", 2);
  for (size_t i = 0; i < nj; i++) put_int(f, js[i].c1, 2 * i), put_int(f, js[i].c2, 2 * i + 1);
  array_end(f);
  fprintf(f, "      </CellData>\n");
  points(f, xy, 2 * nj);
  topology(f, "Lines", len, nj);
  fprintf(f, "    </Piece>\n  </PolyData>\n</VTKFile>\n");
  rc = 0;
out:
  if (f && fclose(f) && !rc) rc = -1, snprintf(err, errlen, "%s: %s", path, strerror(errno));
  free(js), free(xy), free(T), free(len);
  *count = nj;
  return rc;
}

typedef struct {
  int64_t cycle;
  char cells[64], junctions[64];
} pvd_entry;

static int write_pvd(const char *dir, const pvd_entry *e, size_t n, char *err, size_t errlen)
{
  char path[4096];
  snprintf(path, sizeof path, "%s/run.pvd", dir);
  FILE *f = fopen(path, "w");
  if (!f) return snprintf(err, errlen, "%s: %s", path, strerror(errno)), -1;
  fprintf(f, "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
             "  <Collection>\n");
  for (size_t i = 0; i < n; i++) {
    fprintf(f, "    <DataSet timestep=\"%lld\" part=\"0\" file=\"%s\"/>\n", (long long)e[i].cycle,
            e[i].cells);
    fprintf(f, "    <DataSet timestep=\"%lld\" part=\"1\" file=\"%s\"/>\n", (long long)e[i].cycle,
            e[i].junctions);
  }
  fprintf(f, "  </Collection>\n</VTKFile>\n");
  if (fclose(f)) return snprintf(err, errlen, "%s: %s", path, strerror(errno)), -1;
  return 0;
}

int main(int argc, char **argv)
{
  static const struct option opts[] = {{"run", required_argument, NULL, 'r'},
                                       {"every", required_argument, NULL, 'e'},
                                       {"help", no_argument, NULL, 'h'},
                                       {"version", no_argument, NULL, 'V'},
                                       {NULL, 0, NULL, 0}};
  const char *want_run = NULL;
  long every = 1;
  char err[8192]; /* room for a path of PATH_MAX and its reason */
  int o;
  opterr = 0;
  while ((o = getopt_long(argc, argv, ":h", opts, NULL)) != -1) {
    switch (o) {
    case 'r': want_run = optarg; break;
    case 'e': {
      char *end;
      errno = 0;
      every = strtol(optarg, &end, 10);
      if (end == optarg || *end || errno || every < 1) {
        fprintf(stderr, "epi_export: --every %s: allowed a whole number >= 1\n", optarg);
        return 2;
      }
      break;
    }
    case 'h': usage(stdout); return 0;
    case 'V': epi_version_print(stdout, "epi_export"); return 0;
    default: epi_cli_getopt_report("epi_export", o, opts, argv); usage(stderr); return 2;
    }
  }
  if (argc - optind != 2) {
    fprintf(stderr, "epi_export: %s\n", argc - optind < 2 ? "needs LOG and DIR" : "too many arguments");
    usage(stderr);
    return 2;
  }
  const char *path = argv[optind], *dir = argv[optind + 1];
  if (mkdir(dir, 0777) && errno != EEXIST) {
    fprintf(stderr, "epi_export: cannot create %s: %s\n", dir, strerror(errno));
    return 2;
  }
  epi_log_reader *lr = epi_log_reader_open(path, err, sizeof err);
  if (!lr) return fprintf(stderr, "epi_export: %s\n", err), 1;

  char run[256] = "";
  if (want_run) snprintf(run, sizeof run, "%s", want_run);
  epi_config *cfg = malloc(sizeof *cfg);
  epi_rows *rows = epi_rows_alloc(64);
  pvd_entry *pvd = NULL;
  size_t npvd = 0, cap = 0, seen = 0;
  int have_params = 0, rc = 0, r;
  int64_t other_runs = 0;
  const lcm_eventlog_event_t *ev;
  if (!cfg || !rows) {
    fprintf(stderr, "epi_export: out of memory\n");
    rc = 1;
    goto done;
  }
  while ((r = epi_log_reader_next(lr, &ev, err, sizeof err)) == 1) {
    epi_msg_kind kind = epi_msg_kind_of(ev->data, (size_t)ev->datalen, NULL);
    if (kind == EPI_MSG_PARAMS) {
      epi_params_t p;
      if (epi_msg_decode_params(ev->data, (size_t)ev->datalen, &p, NULL, err, sizeof err)) {
        fprintf(stderr, "epi_export: %s: event %lld: %s\n", path,
                (long long)epi_log_reader_events(lr) - 1, err);
        rc = 1;
        break;
      }
      if (!run[0]) snprintf(run, sizeof run, "%s", p.run_id);
      if (!strcmp(p.run_id, run)) {
        char e[1024];
        epi_config_init(cfg);
        if (epi_config_load_string(cfg, p.config_yaml, "PARAMS.config_yaml", e, sizeof e) ||
            epi_config_finalize(cfg, e, sizeof e)) {
          fprintf(stderr, "epi_export: %s: PARAMS revision %d: %s\n", path, p.revision, e);
          rc = 1;
        }
        have_params = 1;
      }
      epi_params_t_decode_cleanup(&p);
      if (rc) break;
      continue;
    }
    if (kind != EPI_MSG_STATE) continue;
    epi_state_t s;
    if (epi_msg_decode_state(ev->data, (size_t)ev->datalen, &s, NULL, err, sizeof err)) {
      fprintf(stderr, "epi_export: %s: event %lld on %s: %s\n", path,
              (long long)epi_log_reader_events(lr) - 1, ev->channel, err);
      rc = 1;
      break;
    }
    if (!run[0]) snprintf(run, sizeof run, "%s", s.run_id);
    if (strcmp(s.run_id, run)) {
      other_runs++;
      epi_state_t_decode_cleanup(&s);
      continue;
    }
    if (!have_params) {
      fprintf(stderr, "epi_export: %s: the state of cycle %lld comes before any PARAMS of run "
              "%s: the parameters (for pressure and tension) are unknown\n", path,
              (long long)s.cycle, run);
      epi_state_t_decode_cleanup(&s);
      rc = 1;
      break;
    }
    if (seen++ % (size_t)every) {
      epi_state_t_decode_cleanup(&s);
      continue;
    }
    epi_mesh *m = epi_state_msg_to_mesh(&s, &cfg->params, err, sizeof err);
    if (!m || epi_rows_compute(rows, m)) {
      fprintf(stderr, "epi_export: %s: state of cycle %lld: %s\n", path, (long long)s.cycle,
              m ? "out of memory" : err);
      epi_mesh_free(m);
      epi_state_t_decode_cleanup(&s);
      rc = 1;
      break;
    }
    if (npvd == cap) {
      cap = cap ? 2 * cap : 64;
      pvd_entry *np = realloc(pvd, cap * sizeof *np);
      if (!np) {
        fprintf(stderr, "epi_export: out of memory\n");
        epi_mesh_free(m);
        epi_state_t_decode_cleanup(&s);
        rc = 1;
        break;
      }
      pvd = np;
    }
    pvd_entry *e = &pvd[npvd];
    e->cycle = s.cycle;
    snprintf(e->cells, sizeof e->cells, "cells_%08lld.vtp", (long long)s.cycle);
    snprintf(e->junctions, sizeof e->junctions, "junctions_%08lld.vtp", (long long)s.cycle);
    char fc[4096], fj[4096];
    snprintf(fc, sizeof fc, "%s/%s", dir, e->cells);
    snprintf(fj, sizeof fj, "%s/%s", dir, e->junctions);
    size_t nj = 0;
    if (write_cells(fc, m, rows, &cfg->params, &s, err, sizeof err) ||
        write_junctions(fj, m, &cfg->params, &nj, err, sizeof err)) {
      fprintf(stderr, "epi_export: %s\n", err);
      rc = 1;
    } else {
      npvd++;
    }
    epi_mesh_free(m);
    epi_state_t_decode_cleanup(&s);
    if (rc) break;
  }
  if (r < 0 && !rc) {
    fprintf(stderr, "epi_export: %s: damaged log at %s (the states before it are exported)\n",
            path, err);
    rc = 1;
  }
  if (npvd && write_pvd(dir, pvd, npvd, err, sizeof err)) {
    fprintf(stderr, "epi_export: %s\n", err);
    rc = 1;
  }
  if (!npvd && !rc) {
    fprintf(stderr, "epi_export: %s: no state%s%s\n", path, want_run ? " of run " : "",
            want_run ? want_run : "");
    rc = 1;
  }
  if (npvd)
    fprintf(stderr, "epi_export: %zu states of run %s to %s/run.pvd%s\n", npvd, run, dir,
            other_runs ? " (states of other runs skipped)" : "");
done:
  free(pvd);
  epi_rows_free(rows);
  free(cfg);
  epi_log_reader_close(lr);
  return rc;
}
