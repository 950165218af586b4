/* legend.c - the colours of each mode and the band under the tissue that explains them:
 * the colour scale (or the side-number swatches), the symbols drawn (long axis, basal
 * contour, traction); and a scale bar of a round length in the model's length unit in the
 * title band. */
#include <math.h>
#include <stdio.h>

#include "render.h"

void epi_render_sides_rgb(int n, double rgb[3])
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

void epi_render_shade_rgb(double shade, double rgb[3])
{
  shade = fmin(1.0, fmax(0.0, shade));
  rgb[0] = 1.0;
  rgb[1] = rgb[2] = 0.85 - 0.55 * shade;
}

/* Blue (compression) - white - red (tension), as ColorBrewer's RdBu. */
void epi_render_diverging_rgb(double t, double rgb[3])
{
  static const double neg[3] = {0.13, 0.40, 0.67}, mid[3] = {0.97, 0.97, 0.97},
                      pos[3] = {0.70, 0.09, 0.17};
  t = fmin(1.0, fmax(-1.0, t));
  const double *end = t < 0 ? neg : pos;
  double a = fabs(t);
  for (int i = 0; i < 3; i++) rgb[i] = mid[i] + a * (end[i] - mid[i]);
}

static void text_at(cairo_t *cr, double x, double y, const char *s, int centre)
{
  cairo_text_extents_t te;
  cairo_text_extents(cr, s, &te);
  cairo_move_to(cr, centre ? x - te.width / 2 - te.x_bearing : x, y);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_show_text(cr, s);
}

/* A line of the symbols' colour and width, and what it stands for. */
static void symbol_line(cairo_t *cr, double x, double y, double r, double g, double b,
                        double width, const char *label)
{
  cairo_move_to(cr, x, y - 4);
  cairo_line_to(cr, x + 18, y - 4);
  cairo_set_source_rgb(cr, r, g, b);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
  text_at(cr, x + 22, y, label, 0);
}

/* A horizontal colour bar of width bw at (x, y) through rgb_of(t) for t in [lo, hi]. */
static void colour_bar(cairo_t *cr, double x, double y, double bw, double lo, double hi,
                       void (*rgb_of)(double, double[3]))
{
  for (int i = 0; i < (int)bw; i++) {
    double rgb[3];
    rgb_of(lo + (hi - lo) * (i + 0.5) / bw, rgb);
    cairo_rectangle(cr, x + i, y, 1.05, 12);
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_fill(cr);
  }
  cairo_rectangle(cr, x + 0.5, y + 0.5, bw - 1, 11);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
}

/* The largest of 1, 2, 5 x 10^k tissue units that fits in max_px. */
static double round_length(double scale, double max_px)
{
  double best = 0;
  for (int e = -3; e <= 4; e++)
    for (int i = 0; i < 3; i++) {
      double L = (i == 0 ? 1 : i == 1 ? 2 : 5) * pow(10, e);
      if (L * scale <= max_px) best = L;
    }
  return best;
}

void epi_render_legend(cairo_t *cr, double y0, double w, double scale, int has_contours,
                       int has_traction, const epi_render_opts *o, double tension_scale)
{
  char buf[96];
  /* laid out for LEGEND_W pixels; a narrower picture gets it scaled down */
  const double k = fmin(1.0, w / EPI_RENDER_LEGEND_W);
  cairo_save(cr);
  cairo_translate(cr, 0, y0);
  cairo_scale(cr, k, k);
  w /= k;
  y0 = 0;
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11);
  double x = 10, y = y0 + 16, bw = 160;
  /* the colours */
  switch (o->color) {
  case EPI_RENDER_SIDES:
    text_at(cr, x, y, "cell sides:", 0);
    for (int n = 4; n <= 8; n++) {
      double rgb[3], sx = x + 62 + (n - 4) * 40;
      epi_render_sides_rgb(n, rgb);
      cairo_rectangle(cr, sx, y - 10, 12, 12);
      cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
      cairo_fill(cr);
      snprintf(buf, sizeof buf, n == 4 ? "<=4" : n == 8 ? ">=8" : "%d", n);
      text_at(cr, sx + 14, y, buf, 0);
    }
    break;
  case EPI_RENDER_TENSION:
    snprintf(buf, sizeof buf, "junction tension (energy/length)");
    text_at(cr, x, y, buf, 0);
    colour_bar(cr, x, y + 4, bw, -1, 1, epi_render_diverging_rgb);
    snprintf(buf, sizeof buf, "%.3g", -tension_scale);
    text_at(cr, x, y + 28, buf, 0);
    text_at(cr, x + bw / 2, y + 28, "0", 1);
    snprintf(buf, sizeof buf, "+%.3g", tension_scale);
    text_at(cr, x + bw - 24, y + 28, buf, 0);
    break;
  case EPI_RENDER_ASPECT:
  case EPI_RENDER_ROW:
    text_at(cr, x, y, o->color == EPI_RENDER_ASPECT ? "apical aspect ratio" : "row from the edge", 0);
    colour_bar(cr, x, y + 4, bw, 0, 1, epi_render_shade_rgb);
    text_at(cr, x, y + 28, o->color == EPI_RENDER_ASPECT ? "1" : "centre", 0);
    text_at(cr, x + bw - (o->color == EPI_RENDER_ASPECT ? 24 : 26), y + 28,
            o->color == EPI_RENDER_ASPECT ? ">=2.5" : "edge", 0);
    break;
  }
  /* the symbols */
  double sx = x + 265, sy = y;
  if (o->color != EPI_RENDER_TENSION) {
    symbol_line(cr, sx, sy, 0.0, 0.6, 0.0, 2, "long axis");
    sy += 16;
  }
  if (has_contours) {
    cairo_rectangle(cr, sx, sy - 10, 18, 10);
    cairo_set_source_rgba(cr, 0.2, 0.4, 1.0, 0.3);
    cairo_fill(cr);
    text_at(cr, sx + 22, sy, "basal contour", 0);
    sy += 16;
  }
  if (has_traction) symbol_line(cr, sx, sy, 0, 0, 0, 1.5, "basal centre, traction (0.01 = 1 unit)");
  cairo_restore(cr);
}

void epi_render_scale_bar(cairo_t *cr, double w, double scale)
{
  char buf[64];
  double L = round_length(scale, fmin(120, w * 0.22));
  if (L <= 0) return;
  double px = L * scale, bx = w - px - 10;
  cairo_rectangle(cr, bx, 6, px, 4);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_fill(cr);
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 10);
  snprintf(buf, sizeof buf, "%g length units (a0^1/2)", L);
  cairo_text_extents_t te;
  cairo_text_extents(cr, buf, &te);
  text_at(cr, w - te.width - 10, 23, buf, 0);
}
