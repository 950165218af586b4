/* epi_render - draw tissue states from a log as PNGs (cairo), like Suppl. Movie 1: apical
 * cells (red, shaded by row from the edge or by aspect ratio, or coloured by their number of
 * sides; or grey with the junctions coloured by tension), long axes (green), basal
 * protrusion contours when the log has them (blue), traction vectors (black); a legend and
 * a scale bar under the tissue, the cycle drawn above it.
 *
 *   epi_render LOG OUT.png [--cycle N] [--color MODE] [--size PIXELS] [--prefix P]
 *                          [--tension-scale T]
 *   epi_render LOG --frames PATTERN [--every N] [--color MODE] [--size PIXELS] [--prefix P]
 *   epi_render --help | --version
 *
 * LOG is a file written by sim_node --lcm-url 'file://LOG?mode=w' or lcm-logger.  Without
 * --cycle the last state is drawn; with it, the first state at or after cycle N.  --frames
 * draws every N-th state (default every one) to PATTERN (one printf %d: the frame number
 * from 0), all with one extent (the union over the frames drawn) and one size, and in
 * tension mode one colour scale, so that they make a movie (scripts/movie). */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "render.h"
#include "version.h"

static void usage(FILE *f)
{
  fputs("usage: epi_render LOG OUT.png [--cycle N] [--color row|aspect|sides|tension]\n"
        "                  [--size PIXELS] [--prefix P] [--tension-scale T]\n"
        "       epi_render LOG --frames PATTERN [--every N] [--color ...] [--size PIXELS]\n"
        "       epi_render --help | --version\n"
        "Draws the last state of LOG (or the first at or after cycle N) as a PNG whose largest\n"
        "side is PIXELS (default 900), with a legend, a scale bar and the cycle drawn.\n"
        "  --color row      cells shaded by row from the edge (default)\n"
        "          aspect   cells shaded by apical aspect ratio\n"
        "          sides    cells by number of sides (hexagons grey, fewer blue, more red)\n"
        "          tension  junctions by tension, blue (compression) - white - red (tension)\n"
        "  --tension-scale T  |T| at the ends of the tension colours (default: the largest)\n"
        "  --frames PATTERN   every --every N-th state to PATTERN (printf %d, from 0), one\n"
        "                     extent and size for all (movie frames, scripts/movie)\n"
        "  --prefix P       channel prefix (default EPI_)\n",
        f);
}

typedef struct {
  long want_cycle;
  epi_state_t *state; /* epi_state_t_copy, NULL until one is kept */
  epi_params params;
} pick_ctx;

/* Keep the last state, or the first at or after want_cycle. */
static int pick(const epi_state_t *s, const epi_params *p, void *vctx)
{
  pick_ctx *c = vctx;
  if (c->want_cycle >= 0 && s->cycle < c->want_cycle) return 0;
  if (c->state) epi_state_t_destroy(c->state);
  c->state = epi_state_t_copy(s);
  c->params = *p;
  return c->want_cycle >= 0;
}

typedef struct {
  long every, index, drawn;
  int pass; /* 0: extent and scale, 1: draw */
  int want_tension;
  epi_render_extent extent;
  double tmax;
  epi_render_opts opts;
  const char *pattern;
  int failed;
  char err[512];
} frames_ctx;

static int frame(const epi_state_t *s, const epi_params *p, void *vctx)
{
  frames_ctx *c = vctx;
  if (c->index++ % c->every) return 0;
  epi_render_frame f;
  if (epi_render_frame_init(&f, s, p, c->want_tension && c->pass == 0 ? 1 : c->want_tension,
                            c->err, sizeof c->err)) {
    c->failed = 1;
    return 1;
  }
  if (c->pass == 0) {
    epi_render_extent_add(&f, &c->extent);
    c->tmax = fmax(c->tmax, epi_render_tension_max(&f));
  } else {
    char path[4096];
    snprintf(path, sizeof path, c->pattern, (int)c->drawn);
    cairo_surface_t *surf = epi_render_picture(&f, &c->extent, &c->opts);
    if (epi_render_write_png(surf, path, c->err, sizeof c->err)) c->failed = 1;
    cairo_surface_destroy(surf);
  }
  c->drawn++;
  epi_render_frame_free(&f);
  return c->failed;
}

/* PATTERN must hold exactly one %d-like conversion and no other. */
static int pattern_ok(const char *p)
{
  int n = 0;
  for (const char *s = p; *s; s++)
    if (*s == '%') {
      if (s[1] == '%') {
        s++;
        continue;
      }
      s++;
      while (*s == '0' || (*s >= '1' && *s <= '9')) s++;
      if (*s != 'd') return 0;
      n++;
    }
  return n == 1;
}

int main(int argc, char **argv)
{
  static const struct option opts[] = {
      {"cycle", required_argument, NULL, 'c'},  {"size", required_argument, NULL, 's'},
      {"prefix", required_argument, NULL, 'p'}, {"color", required_argument, NULL, 'k'},
      {"frames", required_argument, NULL, 'f'}, {"every", required_argument, NULL, 'e'},
      {"tension-scale", required_argument, NULL, 't'}, {"help", no_argument, NULL, 'h'},
      {"version", no_argument, NULL, 'V'},      {NULL, 0, NULL, 0}};
  const char *prefix = "EPI_", *frames = NULL;
  epi_render_opts o = {EPI_RENDER_ROW, 900, 0, -1};
  long every = 1;
  char err[512];
  int ch;
  opterr = 0;
  while ((ch = getopt_long(argc, argv, ":h", opts, NULL)) != -1) {
    switch (ch) {
    case 'c':
      if (epi_cli_parse_long("--cycle", optarg, 0, 1L << 60, &o.asked_cycle, err, sizeof err))
        goto bad;
      break;
    case 's':
      if (epi_cli_parse_long("--size", optarg, 64, 8192, &o.size, err, sizeof err)) goto bad;
      break;
    case 'e':
      if (epi_cli_parse_long("--every", optarg, 1, 1L << 30, &every, err, sizeof err)) goto bad;
      break;
    case 'p': prefix = optarg; break;
    case 'f': frames = optarg; break;
    case 't': {
      char *end;
      o.tension_scale = strtod(optarg, &end);
      if (!*optarg || *end || !(o.tension_scale > 0) || !isfinite(o.tension_scale)) {
        snprintf(err, sizeof err, "--tension-scale: '%s' is not a number > 0", optarg);
        goto bad;
      }
      break;
    }
    case 'k': {
      int m = epi_render_color_parse(optarg);
      if (m < 0) {
        snprintf(err, sizeof err, "--color: '%s' is not one of row, aspect, sides, tension", optarg);
        goto bad;
      }
      o.color = (epi_render_color)m;
      break;
    }
    case 'h': usage(stdout); return 0;
    case 'V': epi_version_print(stdout, "epi_render"); return 0;
    default: epi_cli_getopt_error(ch, opts, argv, err, sizeof err); goto bad;
    }
  }
  int npos = argc - optind;
  if (npos != (frames ? 1 : 2)) {
    snprintf(err, sizeof err, "expected %s, got %d argument%s", frames ? "LOG" : "LOG OUT.png",
             npos, npos == 1 ? "" : "s");
    goto bad;
  }
  const char *log = argv[optind];
  if (frames) {
    if (!pattern_ok(frames)) {
      snprintf(err, sizeof err, "--frames: '%s' needs one %%d (e.g. dir/frame-%%05d.png)", frames);
      goto bad;
    }
    frames_ctx c = {.every = every, .want_tension = o.color == EPI_RENDER_TENSION,
                    .extent = {1e300, 1e300, -1e300, -1e300}, .opts = o, .pattern = frames};
    for (c.pass = 0; c.pass < 2; c.pass++) {
      c.index = c.drawn = 0;
      if (epi_render_log_each(log, prefix, frame, &c, err, sizeof err)) goto fail;
      if (c.failed) {
        fprintf(stderr, "epi_render: %s: %s\n", log, c.err);
        return 1;
      }
      if (c.drawn == 0) {
        fprintf(stderr, "epi_render: %s: no %sSTATE state\n", log, prefix);
        return 1;
      }
      if (c.opts.tension_scale <= 0) c.opts.tension_scale = c.tmax;
    }
    printf("epi_render: %ld frames\n", c.drawn);
    return 0;
  }
  const char *png = argv[optind + 1];
  pick_ctx pc = {.want_cycle = o.asked_cycle};
  if (epi_render_log_each(log, prefix, pick, &pc, err, sizeof err)) goto fail;
  if (!pc.state) {
    fprintf(stderr, "epi_render: %s: no %sSTATE state%s\n", log, prefix,
            o.asked_cycle >= 0 ? " at or after the requested cycle" : "");
    return 1;
  }
  epi_render_frame f;
  int rc = 0;
  if (epi_render_frame_init(&f, pc.state, &pc.params, o.color == EPI_RENDER_TENSION, err,
                            sizeof err)) {
    fprintf(stderr, "epi_render: %s: %s\n", log, err);
    rc = 1;
  } else {
    epi_render_extent e = {1e300, 1e300, -1e300, -1e300};
    epi_render_extent_add(&f, &e);
    cairo_surface_t *surf = epi_render_picture(&f, &e, &o);
    char werr[1200];
    if (epi_render_write_png(surf, png, werr, sizeof werr)) {
      fprintf(stderr, "epi_render: %s\n", werr);
      rc = 1;
    }
    cairo_surface_destroy(surf);
    epi_render_frame_free(&f);
  }
  epi_state_t_destroy(pc.state);
  return rc;
fail:
  fprintf(stderr, "epi_render: %s\n", err);
  return 1;
bad:
  fprintf(stderr, "epi_render: %s\n", err);
  usage(stderr);
  return 2;
}
