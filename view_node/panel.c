/* panel.c - the live profile beside the tissue: small plots of what analysis_node
 * publishes (PROFILE), one value per row from the edge with its standard error, and the
 * view's own counts (frames drawn, dropped because the view was busy, lost on the way). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "profile_msg.h"
#include "view.h"

typedef struct {
  const char *title;
  const double *v, *sem; /* sem may be NULL (no error bars) */
} series;

/* One plot: value +- sem against row 1 .. n, with the zero line when the range spans it. */
static void plot(cairo_t *cr, double x0, double y0, double w, double h, int n, series s)
{
  const double ml = 58, mr = 10, mt = 18, mb = 18; /* margins: labels left, title top */
  double lo = 0, hi = 0;                             /* the range includes 0 */
  int any = 0;
  for (int i = 0; i < n; i++) {
    if (!isfinite(s.v[i])) continue;
    double e = s.sem && isfinite(s.sem[i]) ? s.sem[i] : 0;
    lo = fmin(lo, s.v[i] - e);
    hi = fmax(hi, s.v[i] + e);
    any = 1;
  }
  if (hi - lo <= 0) hi = lo + 1;
  double pad = 0.08 * (hi - lo);
  lo -= pad;
  hi += pad;
  double px0 = x0 + ml, px1 = x0 + w - mr, py0 = y0 + mt, py1 = y0 + h - mb;
#define X(r) (px0 + ((r) - 0.5) / n * (px1 - px0))
#define Y(v) (py1 - ((v) - lo) / (hi - lo) * (py1 - py0))
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 12);
  cairo_move_to(cr, x0 + 6, y0 + 13);
  cairo_show_text(cr, s.title);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, px0, py0, px1 - px0, py1 - py0);
  cairo_stroke(cr);
  char lab[32];
  cairo_set_font_size(cr, 10);
  snprintf(lab, sizeof lab, "%.3g", hi);
  cairo_move_to(cr, x0 + 2, py0 + 9);
  cairo_show_text(cr, lab);
  snprintf(lab, sizeof lab, "%.3g", lo);
  cairo_move_to(cr, x0 + 2, py1);
  cairo_show_text(cr, lab);
  snprintf(lab, sizeof lab, "row 1 .. %d", n);
  cairo_move_to(cr, px0, py1 + 13);
  cairo_show_text(cr, lab);
  if (lo < 0 && hi > 0) {
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_move_to(cr, px0, Y(0));
    cairo_line_to(cr, px1, Y(0));
    cairo_stroke(cr);
  }
  if (!any) return;
  cairo_set_source_rgb(cr, 0.1, 0.2, 0.7);
  for (int i = 0; i < n; i++) {
    if (!isfinite(s.v[i])) continue;
    double x = X(i + 1), y = Y(s.v[i]);
    if (s.sem && isfinite(s.sem[i]) && s.sem[i] > 0) {
      cairo_move_to(cr, x, Y(s.v[i] - s.sem[i]));
      cairo_line_to(cr, x, Y(s.v[i] + s.sem[i]));
      cairo_stroke(cr);
    }
    cairo_arc(cr, x, y, 2.5, 0, 2 * M_PI);
    cairo_fill(cr);
  }
#undef X
#undef Y
}

void epi_view_panel_draw(cairo_t *cr, double x0, double y0, double w, double h,
                         const epi_profile_t *prof, const epi_view_counts *n)
{
  cairo_save(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_fill(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double foot = 40; /* the counts under the plots */
  char line[160];
  if (prof && prof->nrows > 0) {
    /* the columns by name (io/profile_msg.h): one a profile lacks (the orientation's error
     * before version 2) is NULL, no error bars or no plot */
#define COL(name) epi_profile_msg_column(prof, name)
    series s[4] = {{"traction |T| per row", COL("traction"), COL("traction_sem")},
                   {"stress per row", COL("stress"), COL("stress_sem")},
                   {"junction tension per row", COL("tension"), COL("tension_sem")},
                   {"orientation <cos 2 theta> per row", COL("cos2theta"), COL("cos2theta_sem")}};
#undef COL
    double ph = (h - foot) / 4;
    for (int i = 0; i < 4; i++)
      if (s[i].v) plot(cr, x0, y0 + i * ph, w, ph, prof->nrows, s[i]);
    snprintf(line, sizeof line, "PROFILE to cycle %lld, %d states", (long long)prof->cycle,
             prof->states);
  } else {
    snprintf(line, sizeof line, "no PROFILE yet (analysis_node --publish-every N)");
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 11);
  cairo_move_to(cr, x0 + 6, y0 + h - foot + 14);
  cairo_show_text(cr, line);
  snprintf(line, sizeof line, "states %lld  frames %lld  dropped frames %lld  lost %lld",
           (long long)n->states, (long long)n->frames, (long long)n->dropped_frames,
           (long long)n->lost);
  cairo_move_to(cr, x0 + 6, y0 + h - foot + 30);
  cairo_show_text(cr, line);
  cairo_restore(cr);
}

int epi_view_profile_of_run(const epi_profile_t *prof, const char *run_id)
{
  return strcmp(prof->run_id, run_id) == 0;
}

cairo_surface_t *epi_view_tissue(const epi_render_frame *f, const epi_render_opts *o)
{
  /* the extent of this state alone, as epi_render draws one state: the tissue part of a
   * frame is then the very picture epi_render makes of that cycle */
  epi_render_extent e = {1e300, 1e300, -1e300, -1e300};
  epi_render_extent_add(f, &e);
  return epi_render_picture(f, &e, o);
}

cairo_surface_t *epi_view_compose(cairo_surface_t *tissue, const epi_profile_t *prof,
                                  const epi_view_counts *n)
{
  int tw = cairo_image_surface_get_width(tissue), th = cairo_image_surface_get_height(tissue);
  int h = th < 480 ? 480 : th; /* room for four readable plots */
  cairo_surface_t *out = cairo_image_surface_create(CAIRO_FORMAT_RGB24, tw + EPI_VIEW_PANEL_W, h);
  cairo_t *cr = cairo_create(out);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_surface(cr, tissue, 0, 0);
  cairo_paint(cr);
  epi_view_panel_draw(cr, tw, 0, EPI_VIEW_PANEL_W, h, prof, n);
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(out);
    return NULL;
  }
  return out;
}

cairo_surface_t *epi_view_frame(const epi_render_frame *f, const epi_render_opts *o,
                                const epi_profile_t *prof, const epi_view_counts *n)
{
  cairo_surface_t *tissue = epi_view_tissue(f, o);
  if (!tissue) return NULL;
  cairo_surface_t *out = epi_view_compose(tissue, prof, n);
  cairo_surface_destroy(tissue);
  return out;
}
