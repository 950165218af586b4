/* remodel.c - interior polygon statistics and remodelling rates (see remodel.h). */
#include "remodel.h"

#include <math.h>
#include <string.h>

#include "state_msg.h"

static const char *const counter_name[REMODEL_N] = {"mc.accepted.collapse", "mc.t1"};

void analysis_remodel_init(analysis_remodel *R)
{
  memset(R, 0, sizeof *R);
  epi_polygon_stats_init(&R->interior);
}

void analysis_remodel_add(analysis_remodel *R, const epi_state_t *msg, const epi_mesh *m)
{
  epi_polygon_stats_add_interior(&R->interior, m);
  R->states++;
  int64_t v[REMODEL_N];
  for (int k = 0; k < REMODEL_N; k++)
    if (epi_state_msg_counter(msg, counter_name[k], &v[k])) return;
  const int at = R->with_counters ? 1 : 0;
  if (!at) {
    R->cycle[0] = msg->cycle;
    memcpy(R->count[0], v, sizeof v);
  }
  R->cycle[1] = msg->cycle;
  memcpy(R->count[1], v, sizeof v);
  R->ncells = msg->nc;
  R->with_counters++;
}

double analysis_remodel_rate(const analysis_remodel *R, int which)
{
  if (which < 0 || which >= REMODEL_N || R->with_counters < 2 ||
      R->with_counters != R->states || R->ncells <= 0)
    return NAN;
  const int64_t dc = R->cycle[1] - R->cycle[0], dn = R->count[1][which] - R->count[0][which];
  if (dc <= 0 || dn < 0) return NAN; /* a counter that went back: not one run's window */
  return 1000.0 * (double)dn / ((double)R->ncells * (double)dc);
}
