/* epi_render - draw a tissue state from a log as a PNG (cairo), like Suppl. Movie 1:
 * apical cells (red, shaded by row from the edge or by aspect ratio, or coloured by their
 * number of sides), long axes (green),
 * basal protrusion contours when the log has them (blue), traction vectors (black).
 *
 *   epi_render LOG OUT.png [--cycle N] [--prefix P] [--size PIXELS] [--color row|aspect|sides]
 *
 * LOG is a file written by sim_node --lcm-url 'file://LOG?mode=w' or lcm-logger.  Without
 * --cycle the last state is drawn; with it, the first state at or after cycle N. */
#include <cairo.h>
#include <lcm/eventlog.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "epi_state_t.h"
#include "geometry.h"
#include "msg_decode.h"
#include "rows.h"
#include "state_msg.h"

/* --color sides, as in Fig. 2b: hexagons pale grey, fewer sides in blues, more in reds. */
static void sides_color(int n, double rgb[3])
{
  static const double tab[][3] = {
      {0.20, 0.30, 0.80}, /* <= 4 */
      {0.45, 0.65, 0.95}, /* 5 */
      {0.88, 0.88, 0.88}, /* 6 */
      {0.95, 0.55, 0.45}, /* 7 */
      {0.80, 0.15, 0.15}, /* >= 8 */
  };
  int k = n <= 4 ? 0 : n >= 8 ? 4 : n - 4;
  for (int i = 0; i < 3; i++) rgb[i] = tab[k][i];
}

static void usage(void)
{
  fprintf(stderr, "usage: epi_render LOG OUT.png [--cycle N] [--prefix P] [--size PIXELS] "
                  "[--color row|aspect|sides]\n");
}

/* Read the log and keep the wanted state (decoded). Returns 0, or 1 with a message. */
static int read_state(const char *path, const char *channel, long want_cycle, epi_state_t *out)
{
  lcm_eventlog_t *log = lcm_eventlog_create(path, "r");
  if (!log) {
    fprintf(stderr, "epi_render: %s: cannot open log\n", path);
    return 1;
  }
  int have = 0;
  lcm_eventlog_event_t *ev;
  long index = 0;
  while ((ev = lcm_eventlog_read_next_event(log)) != NULL) {
    if (strcmp(ev->channel, channel) == 0) {
      epi_state_t s;
      char why[300];
      /* checked structurally; a log from before types v2 reads too (io/msg_decode.h) */
      if (epi_msg_decode_state(ev->data, (size_t)ev->datalen, &s, NULL, why, sizeof why)) {
        fprintf(stderr, "epi_render: %s: event %ld on %s: %s\n", path, index, channel, why);
      } else if (want_cycle < 0 || (!have && s.cycle >= want_cycle)) {
        if (have) epi_state_t_decode_cleanup(out);
        *out = s;
        have = 1;
      } else {
        epi_state_t_decode_cleanup(&s);
      }
    }
    lcm_eventlog_free_event(ev);
    index++;
  }
  lcm_eventlog_destroy(log);
  if (!have) {
    fprintf(stderr, "epi_render: %s: no %s state%s\n", path, channel,
            want_cycle >= 0 ? " at or after the requested cycle" : "");
    return 1;
  }
  return 0;
}

int main(int argc, char **argv)
{
  const char *log = NULL, *png = NULL, *prefix = "EPI_", *color = "row";
  long cycle = -1, size = 900;
  for (int i = 1; i < argc; i++) {
    const char *val;
    char err[256];
    int r;
    if ((r = epi_cli_option(argc, argv, &i, "--cycle", &val, err, sizeof err))) {
      if (r < 0 || epi_cli_parse_long("--cycle", val, 0, 1L << 60, &cycle, err, sizeof err)) {
        fprintf(stderr, "epi_render: --cycle: %s\n", err);
        return 2;
      }
    } else if ((r = epi_cli_option(argc, argv, &i, "--size", &val, err, sizeof err))) {
      if (r < 0 || epi_cli_parse_long("--size", val, 64, 8192, &size, err, sizeof err)) {
        fprintf(stderr, "epi_render: --size: %s\n", err);
        return 2;
      }
    } else if ((r = epi_cli_option(argc, argv, &i, "--prefix", &val, err, sizeof err))) {
      prefix = val;
    } else if ((r = epi_cli_option(argc, argv, &i, "--color", &val, err, sizeof err))) {
      color = val;
      if (strcmp(color, "row") && strcmp(color, "aspect") && strcmp(color, "sides")) {
        fprintf(stderr, "epi_render: --color: '%s' is not one of row, aspect, sides\n", color);
        return 2;
      }
    } else if (argv[i][0] == '-') {
      fprintf(stderr, "epi_render: unknown option '%s'\n", argv[i]);
      usage();
      return 2;
    } else if (!log) {
      log = argv[i];
    } else if (!png) {
      png = argv[i];
    } else {
      usage();
      return 2;
    }
  }
  if (!log || !png) {
    usage();
    return 2;
  }
  char channel[128];
  snprintf(channel, sizeof channel, "%sSTATE", prefix);
  epi_state_t s;
  if (read_state(log, channel, cycle, &s)) return 1;
  epi_params p;
  epi_params_set_defaults(&p);
  char err[256];
  epi_mesh *m = epi_state_msg_to_mesh(&s, &p, err, sizeof err);
  if (!m) {
    fprintf(stderr, "epi_render: %s: %s\n", log, err);
    return 1;
  }
  epi_rows *rows = epi_rows_alloc(m->nc);
  epi_rows_compute(rows, m);

  /* extent: the vertices (open) or the box (periodic directions) */
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (size_t v = 0; v < m->nv; v++) {
    x0 = fmin(x0, m->vxy[2 * v]);
    x1 = fmax(x1, m->vxy[2 * v]);
    y0 = fmin(y0, m->vxy[2 * v + 1]);
    y1 = fmax(y1, m->vxy[2 * v + 1]);
  }
  double margin = 1.5;
  x0 -= margin, y0 -= margin, x1 += margin, y1 += margin;
  double scale = (double)size / fmax(x1 - x0, y1 - y0);
  int w = (int)ceil((x1 - x0) * scale), h = (int)ceil((y1 - y0) * scale);
  cairo_surface_t *surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t *cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  /* tissue coordinates, y up */
  cairo_translate(cr, 0, h);
  cairo_scale(cr, scale, -scale);
  cairo_translate(cr, -x0, -y0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

  const int m_rays = s.ncontour > 0 ? s.m : 0;
  double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
  for (size_t c = 0; c < m->nc; c++) {
    if (m_rays) { /* basal contour under the apical polygon */
      for (int j = 0; j < m_rays; j++) {
        double phi = 2 * M_PI * j / m_rays, P = s.contour[c * m_rays + j];
        double px = m->bx[c] + P * cos(phi), py = m->by[c] + P * sin(phi);
        if (j == 0) cairo_move_to(cr, px, py);
        else cairo_line_to(cr, px, py);
      }
      cairo_close_path(cr);
      cairo_set_source_rgba(cr, 0.2, 0.4, 1.0, 0.12);
      cairo_fill(cr);
    }
  }
  for (size_t c = 0; c < m->nc; c++) {
    int n = epi_mesh_cell_unwrap(m, c, x, y);
    double aspect = 1.0;
    double axis = epi_polygon_long_axis(x, y, n, &aspect);
    for (int k = 0; k < n; k++) {
      if (k == 0) cairo_move_to(cr, x[k], y[k]);
      else cairo_line_to(cr, x[k], y[k]);
    }
    cairo_close_path(cr);
    if (strcmp(color, "sides") == 0) {
      double rgb[3];
      sides_color(n, rgb);
      cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    } else {
      double shade;
      if (strcmp(color, "aspect") == 0) shade = fmin(1.0, (aspect - 1.0) / 1.5);
      else shade = rows->nrows > 0 && rows->row[c] > 0 ? 1.0 - (rows->row[c] - 1.0) / rows->nrows : 0.3;
      cairo_set_source_rgb(cr, 1.0, 0.85 - 0.55 * shade, 0.85 - 0.55 * shade);
    }
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.55, 0.0, 0.0);
    cairo_set_line_width(cr, 1.2 / scale);
    cairo_stroke(cr);
    /* long axis, length by elongation */
    double cxx, cyy;
    epi_polygon_centroid(x, y, n, &cxx, &cyy);
    double L = 0.25 * fmin(aspect - 1.0, 2.0) + 0.05;
    cairo_move_to(cr, cxx - L * cos(axis), cyy - L * sin(axis));
    cairo_line_to(cr, cxx + L * cos(axis), cyy + L * sin(axis));
    cairo_set_source_rgb(cr, 0.0, 0.6, 0.0);
    cairo_set_line_width(cr, 2.0 / scale);
    cairo_stroke(cr);
    if (s.nb == s.nc) { /* traction, scaled so that 0.01 is one cell diameter */
      double fx = s.traction_x[c] * 100.0, fy = s.traction_y[c] * 100.0;
      double bx = cxx + (m->bx[c] - m->cell[c].ax), by = cyy + (m->by[c] - m->cell[c].ay);
      cairo_arc(cr, bx, by, 2.5 / scale, 0, 2 * M_PI);
      cairo_set_source_rgb(cr, 0.1, 0.2, 0.9);
      cairo_fill(cr);
      cairo_move_to(cr, bx, by);
      cairo_line_to(cr, bx + fx, by + fy);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 1.5 / scale);
      cairo_stroke(cr);
    }
  }
  cairo_identity_matrix(cr);
  char label[160];
  snprintf(label, sizeof label, "cycle %lld   %d cells   E = %.4g", (long long)s.cycle, s.nc, s.energy);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 16);
  cairo_move_to(cr, 10, 22);
  cairo_show_text(cr, label);
  cairo_status_t st = cairo_surface_write_to_png(surf, png);
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
  epi_rows_free(rows);
  epi_mesh_free(m);
  epi_state_t_decode_cleanup(&s);
  if (st != CAIRO_STATUS_SUCCESS) {
    fprintf(stderr, "epi_render: %s: %s\n", png, cairo_status_to_string(st));
    return 1;
  }
  return 0;
}
