/* draw.c - one state as a picture: basal contours, apical cells coloured by the mode, long
 * axes, traction vectors; in --color tension the junctions coloured by their tension.
 *
 * Periodic directions: every cell is drawn at its unwrapped position and shifted by one
 * period each way, and the drawing is clipped to the box, so the seam shows the cells that
 * cross it cut cleanly at the box edge, as the periodic tissue really is, and nothing
 * sticks out. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "geometry.h"
#include "render.h"
#include "rows.h"
#include "state_msg.h"
#include "tension.h"

int epi_render_color_parse(const char *name)
{
  static const char *const names[] = {"row", "aspect", "sides", "tension"};
  for (int i = 0; i < 4; i++)
    if (!strcmp(name, names[i])) return i;
  return -1;
}

const char *epi_render_color_name(int c)
{
  static const char *const names[] = {"row", "aspect", "sides", "tension"};
  return c >= 0 && c < 4 ? names[c] : "?";
}

int epi_render_frame_init(epi_render_frame *f, const epi_state_t *s, const epi_params *p,
                          int want_tension, char *err, size_t errlen)
{
  memset(f, 0, sizeof *f);
  f->msg = s;
  f->params = *p;
  f->mesh = epi_state_msg_to_mesh(s, p, err, errlen);
  if (!f->mesh) return 1;
  if (want_tension) {
    f->njunctions = epi_mesh_junctions(f->mesh, NULL, 0);
    epi_junction *js = malloc((f->njunctions + 1) * sizeof *js);
    f->tension = malloc((f->njunctions + 1) * sizeof *f->tension);
    if (!js || !f->tension) {
      free(js);
      snprintf(err, errlen, "out of memory");
      return 1;
    }
    epi_mesh_junctions(f->mesh, js, f->njunctions);
    for (size_t i = 0; i < f->njunctions; i++)
      if (epi_tension_analytic(f->mesh, &f->params, &js[i], &f->tension[i], NULL))
        f->tension[i] = NAN;
    free(js);
  }
  return 0;
}

void epi_render_frame_free(epi_render_frame *f)
{
  epi_mesh_free(f->mesh);
  free(f->tension);
  memset(f, 0, sizeof *f);
}

double epi_render_tension_max(const epi_render_frame *f)
{
  double t = 0;
  for (size_t i = 0; i < f->njunctions; i++)
    if (isfinite(f->tension[i])) t = fmax(t, fabs(f->tension[i]));
  return t;
}

void epi_render_extent_add(const epi_render_frame *f, epi_render_extent *e)
{
  const epi_mesh *m = f->mesh;
  const double margin = 1.5;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (size_t v = 0; v < m->nv; v++) {
    x0 = fmin(x0, m->vxy[2 * v]), x1 = fmax(x1, m->vxy[2 * v]);
    y0 = fmin(y0, m->vxy[2 * v + 1]), y1 = fmax(y1, m->vxy[2 * v + 1]);
  }
  const epi_state_t *s = f->msg;
  const int m_rays = s->ncontour > 0 && m->bx ? s->m : 0;
  for (size_t c = 0; c < m->nc; c++) /* the basal contours reach further than the cells */
    for (int j = 0; j < m_rays; j++) {
      double phi = 2 * M_PI * j / m_rays, P = s->contour[c * m_rays + j];
      double px = m->bx[c] + P * cos(phi), py = m->by[c] + P * sin(phi);
      x0 = fmin(x0, px), x1 = fmax(x1, px), y0 = fmin(y0, py), y1 = fmax(y1, py);
    }
  x0 -= margin, y0 -= margin, x1 += margin, y1 += margin;
  if (epi_box_wraps_x(&m->box)) x0 = 0, x1 = m->box.lx;
  if (epi_box_wraps_y(&m->box)) y0 = 0, y1 = m->box.ly;
  e->x0 = fmin(e->x0, x0), e->y0 = fmin(e->y0, y0);
  e->x1 = fmax(e->x1, x1), e->y1 = fmax(e->y1, y1);
}

/* The periodic images to draw: shifts by -1, 0, +1 periods where the box wraps. */
static int images(const epi_box *b, double dx[9], double dy[9])
{
  int n = 0;
  int kx = epi_box_wraps_x(b), ky = epi_box_wraps_y(b);
  for (int i = -kx; i <= kx; i++)
    for (int j = -ky; j <= ky; j++) dx[n] = i * b->lx, dy[n++] = j * b->ly;
  return n;
}

static void ring_path(cairo_t *cr, const double *x, const double *y, int n, double ox, double oy)
{
  for (int k = 0; k < n; k++) {
    if (k == 0) cairo_move_to(cr, x[k] + ox, y[k] + oy);
    else cairo_line_to(cr, x[k] + ox, y[k] + oy);
  }
  cairo_close_path(cr);
}

static void cell_rgb(const epi_render_frame *f, const epi_rows *rows, size_t c, int n,
                     double aspect, epi_render_color mode, double rgb[3])
{
  if (mode == EPI_RENDER_SIDES) {
    epi_render_sides_rgb(n, rgb);
  } else if (mode == EPI_RENDER_TENSION) {
    rgb[0] = rgb[1] = rgb[2] = 0.93;
  } else {
    double shade;
    if (mode == EPI_RENDER_ASPECT) shade = fmin(1.0, (aspect - 1.0) / 1.5);
    else shade = rows->nrows > 0 && rows->row[c] > 0 ? 1.0 - (rows->row[c] - 1.0) / rows->nrows : 0.3;
    epi_render_shade_rgb(shade, rgb);
  }
}

/* Cells, axes, traction, junction tension, with the cairo matrix in tissue units. */
static void draw_tissue(cairo_t *cr, const epi_render_frame *f, const epi_rows *rows,
                        const epi_render_opts *o, double scale, double tscale)
{
  const epi_mesh *m = f->mesh;
  const epi_state_t *s = f->msg;
  double dx[9], dy[9], x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
  int nimg = images(&m->box, dx, dy);
  const int m_rays = s->ncontour > 0 ? s->m : 0;
  for (size_t c = 0; m_rays && c < m->nc; c++) /* basal contours under the apical polygons */
    for (int im = 0; im < nimg; im++) {
      for (int j = 0; j < m_rays; j++) {
        double phi = 2 * M_PI * j / m_rays, P = s->contour[c * m_rays + j];
        double px = m->bx[c] + P * cos(phi) + dx[im], py = m->by[c] + P * sin(phi) + dy[im];
        if (j == 0) cairo_move_to(cr, px, py);
        else cairo_line_to(cr, px, py);
      }
      cairo_close_path(cr);
      cairo_set_source_rgba(cr, 0.2, 0.4, 1.0, 0.12);
      cairo_fill(cr);
    }
  for (size_t c = 0; c < m->nc; c++) {
    int n = epi_mesh_cell_unwrap(m, c, x, y);
    double aspect = 1.0, rgb[3], cxx, cyy;
    double axis = epi_polygon_long_axis(x, y, n, &aspect);
    epi_polygon_centroid(x, y, n, &cxx, &cyy);
    cell_rgb(f, rows, c, n, aspect, o->color, rgb);
    for (int im = 0; im < nimg; im++) {
      ring_path(cr, x, y, n, dx[im], dy[im]);
      cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
      cairo_fill_preserve(cr);
      if (o->color == EPI_RENDER_TENSION) cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
      else cairo_set_source_rgb(cr, 0.55, 0.0, 0.0);
      cairo_set_line_width(cr, 1.2 / scale);
      cairo_stroke(cr);
      if (o->color != EPI_RENDER_TENSION) { /* long axis, length by elongation */
        double L = 0.25 * fmin(aspect - 1.0, 2.0) + 0.05;
        double ux = cxx + dx[im], uy = cyy + dy[im];
        cairo_move_to(cr, ux - L * cos(axis), uy - L * sin(axis));
        cairo_line_to(cr, ux + L * cos(axis), uy + L * sin(axis));
        cairo_set_source_rgb(cr, 0.0, 0.6, 0.0);
        cairo_set_line_width(cr, 2.0 / scale);
        cairo_stroke(cr);
      }
      if (s->nb == s->nc && m->bx) { /* traction, scaled so that 0.01 is one length unit */
        double fx = s->traction_x[c] * 100.0, fy = s->traction_y[c] * 100.0;
        double bx = cxx + (m->bx[c] - m->cell[c].ax) + dx[im];
        double by = cyy + (m->by[c] - m->cell[c].ay) + dy[im];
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
  }
  if (o->color == EPI_RENDER_TENSION && f->tension) {
    /* junction i of epi_mesh_junctions: edge k1 -> k1+1 of cell c1's unwrapped ring */
    epi_junction *js = malloc((f->njunctions + 1) * sizeof *js);
    if (!js) return;
    epi_mesh_junctions(m, js, f->njunctions);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_width(cr, 3.5 / scale);
    for (size_t i = 0; i < f->njunctions; i++) {
      if (!isfinite(f->tension[i])) continue;
      int n = epi_mesh_cell_unwrap(m, (size_t)js[i].c1, x, y);
      int k = js[i].k1, k2 = (k + 1) % n;
      double rgb[3];
      epi_render_diverging_rgb(tscale > 0 ? f->tension[i] / tscale : 0, rgb);
      for (int im = 0; im < nimg; im++) {
        cairo_move_to(cr, x[k] + dx[im], y[k] + dy[im]);
        cairo_line_to(cr, x[k2] + dx[im], y[k2] + dy[im]);
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_stroke(cr);
      }
    }
    free(js);
  }
}

cairo_surface_t *epi_render_picture(const epi_render_frame *f, const epi_render_extent *e,
                                    const epi_render_opts *o)
{
  const double ex = e->x1 - e->x0, ey = e->y1 - e->y0;
  const double bands = EPI_RENDER_TITLE_H + EPI_RENDER_LEGEND_H;
  const double size = (double)o->size;
  /* the largest side is `size`; the tissue gets what the title and legend leave */
  double scale = fmin(size / ex, (size - bands) / ey);
  int w = (int)lround(fmax(ex * scale, fmin(size, (double)EPI_RENDER_LEGEND_W)));
  int h = (int)lround(ey * scale + bands);
  double tx = 0.5 * (w - ex * scale); /* centre the tissue when the legend makes it wider */
  cairo_surface_t *surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t *cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  epi_rows *rows = epi_rows_alloc(f->mesh->nc);
  if (rows) epi_rows_compute(rows, f->mesh);
  double tscale = o->tension_scale > 0 ? o->tension_scale : epi_render_tension_max(f);

  cairo_save(cr);
  cairo_rectangle(cr, tx, EPI_RENDER_TITLE_H, ex * scale, ey * scale);
  cairo_clip(cr);
  /* tissue coordinates, y up */
  cairo_translate(cr, tx, EPI_RENDER_TITLE_H + ey * scale);
  cairo_scale(cr, scale, -scale);
  cairo_translate(cr, -e->x0, -e->y0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (rows) draw_tissue(cr, f, rows, o, scale, tscale);
  cairo_restore(cr);
  /* the seams: the box's edges in the wrapping directions */
  const double bx0 = tx + 0.5, by0 = EPI_RENDER_TITLE_H + 0.5, bx1 = tx + ex * scale - 0.5,
               by1 = EPI_RENDER_TITLE_H + ey * scale - 0.5;
  if (epi_box_wraps_x(&f->mesh->box)) {
    cairo_move_to(cr, bx0, by0), cairo_line_to(cr, bx0, by1);
    cairo_move_to(cr, bx1, by0), cairo_line_to(cr, bx1, by1);
  }
  if (epi_box_wraps_y(&f->mesh->box)) {
    cairo_move_to(cr, bx0, by0), cairo_line_to(cr, bx1, by0);
    cairo_move_to(cr, bx0, by1), cairo_line_to(cr, bx1, by1);
  }
  cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);

  const epi_state_t *s = f->msg;
  char label[200];
  int len = snprintf(label, sizeof label, "cycle %lld", (long long)s->cycle);
  if (o->asked_cycle >= 0 && o->asked_cycle != s->cycle)
    len += snprintf(label + len, sizeof label - (size_t)len, " (first state at or after %ld)",
                    o->asked_cycle);
  snprintf(label + len, sizeof label - (size_t)len, "   %d cells", s->nc);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 15);
  cairo_move_to(cr, 8, 20);
  cairo_show_text(cr, label);
  epi_render_scale_bar(cr, w, scale);
  epi_render_legend(cr, EPI_RENDER_TITLE_H + ey * scale, w, scale, s->ncontour > 0,
                    s->nb == s->nc && f->mesh->bx, o, tscale);
  cairo_destroy(cr);
  epi_rows_free(rows);
  return surf;
}
