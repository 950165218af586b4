/* render.h - pictures of tissue states from a log (cairo): the shared types of epi_render.
 *
 * log.c reads a log and hands each state, with the parameters in force at it, to a
 * callback; draw.c draws one state into a cairo surface (cells wrapped into the box in
 * periodic directions and clipped at the seam); legend.c adds the colour legend, the
 * symbols and a scale bar. */
#ifndef EPI_RENDER_H
#define EPI_RENDER_H

#include <cairo.h>
#include <stddef.h>

#include "epi_state_t.h"
#include "mesh.h"
#include "params.h"

typedef enum {
  EPI_RENDER_ROW = 0, /* red, shaded by row from the edge */
  EPI_RENDER_ASPECT,  /* red, shaded by the apical aspect ratio */
  EPI_RENDER_SIDES,   /* by number of sides (Fig. 2b) */
  EPI_RENDER_TENSION  /* junctions by their tension, diverging scale centred on 0 */
} epi_render_color;

/* Name <-> mode; -1 for an unknown name.  Names: row, aspect, sides, tension. */
int epi_render_color_parse(const char *name);
const char *epi_render_color_name(int c);

/* The region drawn, in tissue coordinates. */
typedef struct {
  double x0, y0, x1, y1;
} epi_render_extent;

/* What the picture shows besides the tissue. */
typedef struct {
  epi_render_color color;
  long size;            /* largest side of the picture in pixels */
  double tension_scale; /* |T| at the ends of the colour scale (0: the state's largest) */
  long asked_cycle;     /* --cycle, -1 when none */
} epi_render_opts;

/* A state decoded into a mesh, with what the colours need. */
typedef struct {
  const epi_state_t *msg;
  epi_mesh *mesh;
  epi_params params;
  double *tension; /* [junction], by epi_mesh_junctions order; NULL unless computed */
  size_t njunctions;
} epi_render_frame;

/* ---- log.c ---- */
/* Called for each state of channel <prefix>STATE in log order, with the parameters of the
 * last <prefix>PARAMS before it (defaults when none).  Return 0 to go on, 1 to stop. */
typedef int (*epi_render_state_fn)(const epi_state_t *s, const epi_params *p, void *ctx);
/* 0, or 1 with a message (log unreadable). */
int epi_render_log_each(const char *path, const char *prefix, epi_render_state_fn fn, void *ctx,
                        char *err, size_t errlen);

/* ---- draw.c ---- */
/* Build the frame's mesh (and tensions when want_tension).  0 or 1 with a message. */
int epi_render_frame_init(epi_render_frame *f, const epi_state_t *s, const epi_params *p,
                          int want_tension, char *err, size_t errlen);
void epi_render_frame_free(epi_render_frame *f);
/* Grow e to hold the frame: the box in wrapping directions, the cells (and basal contours)
 * otherwise, with a margin. */
void epi_render_extent_add(const epi_render_frame *f, epi_render_extent *e);
/* Largest |T| of the frame's junctions (0 when none). */
double epi_render_tension_max(const epi_render_frame *f);
/* The picture of a frame as a new surface (free with cairo_surface_destroy), or NULL. */
/* Write surf as a PNG to path, replaced only once complete (io/safe_file.h); 0, or -1 with
 * the path and the reason in err. */
int epi_render_write_png(cairo_surface_t *surf, const char *path, char *err, size_t errlen);
cairo_surface_t *epi_render_picture(const epi_render_frame *f, const epi_render_extent *e,
                                    const epi_render_opts *o);

/* ---- legend.c ---- */
/* Height in pixels of the legend band under the tissue. */
#define EPI_RENDER_LEGEND_H 74
#define EPI_RENDER_TITLE_H 28
#define EPI_RENDER_LEGEND_W 520 /* width the legend is laid out for */
/* Colours of the modes, shared by the cells and the legend. */
void epi_render_sides_rgb(int n, double rgb[3]);
void epi_render_shade_rgb(double shade, double rgb[3]);      /* shade in [0, 1] */
void epi_render_diverging_rgb(double t, double rgb[3]);      /* t in [-1, 1] */
/* The band at y0 .. y0 + EPI_RENDER_LEGEND_H, width w: colour legend and symbols. */
void epi_render_legend(cairo_t *cr, double y0, double w, double scale, int has_contours,
                       int has_traction, const epi_render_opts *o, double tension_scale);
/* A scale bar of a round length (1, 2, 5 x 10^k) for `scale` pixels per tissue unit, at
 * the right of the title band. */
void epi_render_scale_bar(cairo_t *cr, double w, double scale);

#endif
