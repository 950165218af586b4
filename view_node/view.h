/* view.h - view_node's pieces: the panel of profile plots beside the tissue, and the
 * composed frame (render/render.h draws the tissue; nothing here draws cells). */
#ifndef EPI_VIEW_H
#define EPI_VIEW_H

#include <cairo.h>
#include <stdint.h>

#include "epi_profile_t.h"
#include "render.h"

#define EPI_VIEW_PANEL_W 380 /* width of the profile panel in pixels */

/* What the panel says about the view itself, under the plots. */
typedef struct {
  int64_t states;         /* STATE messages of the run received */
  int64_t frames;         /* frames drawn */
  int64_t dropped_frames; /* frames not drawn because the view was still busy */
  int64_t lost;           /* STATE messages lost on the way (sequence gaps) */
} epi_view_counts;

/* Four small plots of the profile per row from the edge, with their errors: traction,
 * stress, tension and orientation (<cos 2 theta>), in the rectangle x0, y0, w, h of cr.
 * prof NULL: the panel says that no PROFILE has arrived yet. */
void epi_view_panel_draw(cairo_t *cr, double x0, double y0, double w, double h,
                         const epi_profile_t *prof, const epi_view_counts *n);

/* The tissue picture (epi_render_picture) with the panel on its right, as a new surface
 * (cairo_surface_destroy), or NULL. */
cairo_surface_t *epi_view_frame(const epi_render_frame *f, const epi_render_opts *o,
                                const epi_profile_t *prof, const epi_view_counts *n);

#endif
