/* view.h - view_node's pieces: the panel of profile plots beside the tissue, and the
 * composed frame (render/render.h draws the tissue; nothing here draws cells). */
#ifndef EPI_VIEW_H
#define EPI_VIEW_H

#include <cairo.h>
#include <stdint.h>

#include "config.h"
#include "epi_profile_t.h"
#include "epi_reply_t.h"
#include "render.h"

#define EPI_VIEW_PANEL_W 380 /* width of the profile panel in pixels */

/* What the panel says about the view itself, under the plots. */
typedef struct {
  int64_t states;         /* STATE messages of the run received */
  int64_t frames;         /* frames drawn */
  int64_t dropped_frames; /* frames not drawn because the view was still busy */
  int64_t lost;           /* STATE messages lost on the way (sequence gaps, and after the
                           * last one received by sim_node's end-of-run count) */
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
/* The tissue picture alone (epi_render_picture of the state's own extent), or NULL; and
 * a frame composed of such a picture and the panel (the window composes it again when a
 * PROFILE arrives while the run stands still). */
cairo_surface_t *epi_view_tissue(const epi_render_frame *f, const epi_render_opts *o);
cairo_surface_t *epi_view_compose(cairo_surface_t *tissue, const epi_profile_t *prof,
                                  const epi_view_counts *n);
/* 1 when the profile is of run run_id (the only field of a PROFILE read outside the
 * plots; the profile's instance is analysis_node's own). */
int epi_view_profile_of_run(const epi_profile_t *prof, const char *run_id);

/* ---- the window (window.c, controls.c; built only with GTK 3) -------------------------- */

/* What the window needs of the bus (view_node's main.c): sending a CONTROL request built
 * by io/control_request.h, and the configuration in force from the latest PARAMS. */
typedef struct {
  void *ctx;
  /* Send cmd with its arguments to the run followed; *id is the request id the reply will
   * echo.  0, or -1 with a message (a bad argument, no run seen yet, LCM failed). */
  int (*send)(void *ctx, const char *cmd, int nargs, char *const *args, int64_t *id,
              char *err, size_t errlen);
  /* The configuration in force (latest PARAMS of the run) into *cfg: 1, or 0 before any. */
  int (*params)(void *ctx, epi_config *cfg, int *revision);
} epi_view_bus;

typedef struct epi_view_window epi_view_window;

/* Open the display and build the window (controls from the live keys of the schema, the
 * frame area sized for pictures of `size` pixels).  NULL with a message when there is no
 * display.  Call from the thread that then calls epi_view_window_run. */
epi_view_window *epi_view_window_alloc(int *argc, char ***argv, const epi_view_bus *bus,
                                       long size, char *err, size_t errlen);
/* Until the window is closed, or SIGINT/SIGTERM. */
void epi_view_window_run(epi_view_window *w);
void epi_view_window_free(epi_view_window *w);
/* From any thread: the newest frame (the window takes the reference), of state `cycle` of
 * run run_id; new PARAMS are in force; a reply addressed to this view arrived (copied). */
void epi_view_window_post_frame(epi_view_window *w, cairo_surface_t *frame, long long cycle,
                                const char *run_id);
void epi_view_window_post_params(epi_view_window *w);
void epi_view_window_post_reply(epi_view_window *w, const epi_reply_t *r);
/* From any thread: close the window (the bus failed). */
void epi_view_window_post_quit(epi_view_window *w);

#endif
