/* mc_stats.c - the Monte Carlo statistics as named cumulative counters (mc.h).
 *
 * STATE messages carry them by name (types v2), so the analysis computes acceptance and
 * remodelling rates over any window from the difference between two states, and a new
 * counter is a new name, not a format change. */
#include "mc.h"

#include <stddef.h>

/* From the move registry (EPI_MOVES, mc.h), so that a registered move has its counters'
 * names with no edit here */
#define ATTEMPTED(name, NAME) "mc.attempted." #name,
#define INVALID(name, NAME) "mc.invalid." #name,
#define ACCEPTED(name, NAME) "mc.accepted." #name,
static const char *const counter_names[] = {
    EPI_MOVES(ATTEMPTED) EPI_MOVES(INVALID) EPI_MOVES(ACCEPTED) "mc.t1", "mc.restored",
};
#undef ATTEMPTED
#undef INVALID
#undef ACCEPTED
_Static_assert(sizeof counter_names / sizeof *counter_names == EPI_MC_NCOUNTERS,
               "a name for every counter");

const char *epi_mc_stats_counter_name(int i)
{
  return (i >= 0 && i < EPI_MC_NCOUNTERS) ? counter_names[i] : NULL;
}

uint64_t epi_mc_stats_counter(const epi_mc_stats *st, int i)
{
  if (i < 0 || i >= EPI_MC_NCOUNTERS) return 0;
  const uint64_t *group[3] = {st->attempted, st->invalid, st->accepted};
  if (i < 3 * EPI_NMOVES) return group[i / EPI_NMOVES][i % EPI_NMOVES];
  return i == 3 * EPI_NMOVES ? st->t1 : st->restored;
}
