/* mc_rest.c - the worked example of docs/contributing.md, "Add a move": "rest", a
 * displacement of length zero.  The vertex stays where it is, so the proposal is always a
 * valid mesh with dE = 0, and Metropolis always accepts it; it changes nothing but how often
 * the other moves are drawn (at weight w, a fraction w / (sum of the weights) of the
 * attempts rest).  Not part of the model: CI builds the model a second time with it
 * registered (CMakeLists.txt, "worked examples") and runs the tests that carry moves by
 * name on that build.
 *
 * In the tree this file would be model/mc_rest.c, registered by one line X(rest, REST) in
 * EPI_MOVES (model/mc.h); the example build does the same through tests/examples/mc_rest.h. */
#include "mc.h"

/* At v, its own position: the cells are untouched (ncell 0), so no geometry to evaluate. */
static int propose(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                   const double *u_ahead, gsl_rng *rng, epi_proposal *prop)
{
  (void)p, (void)o, (void)u_ahead, (void)rng;
  prop->type = &epi_move_rest;
  prop->v = v;
  prop->w = -1;
  prop->pv[0] = m->vxy[2 * v];
  prop->pv[1] = m->vxy[2 * v + 1];
  prop->ncell = 0;
  prop->dE = 0.0;
  return 0;
}

/* Moving a vertex onto itself writes nothing. */
static void apply(epi_mesh *m, const epi_proposal *prop) { (void)m, (void)prop; }

/* It reads no vertex position: nothing to prefetch beyond v's record. */
static void prefetch_positions(const epi_mesh *m, int32_t v) { (void)m, (void)v; }

const epi_move_type epi_move_rest = {"rest", 0, propose, apply, NULL, NULL, prefetch_positions,
                                     NULL};
