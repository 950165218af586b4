/* rev_table.h - the parameters of every PARAMS revision seen, found by revision number.
 *
 * A hash table (open addressing, linear probing) over an array in arrival order: lookup and
 * insertion take constant time, so 10^5 revisions (a long steered run, or a flood of
 * PARAMS on the bus) cost no more per message than one; the linear search it replaces made
 * analysis_node quadratic in the number of revisions (bench/bench_revisions.c).
 */
#ifndef EPI_REV_TABLE_H
#define EPI_REV_TABLE_H

#include <stddef.h>
#include <stdint.h>

#include "params.h"
#include "scene.h"

typedef struct {
  int32_t revision;
  epi_params params;
  epi_scene_kind kind;
  double zeta; /* the scene's confluence, for Eq. 24 */
  long sample_from; /* run.sample_from: the default start of the window */
} param_rev;

typedef struct {
  param_rev *v; /* in arrival order */
  size_t n, cap;
  int64_t *slot; /* index into v, or -1 */
  size_t nslot;  /* a power of two, at least 2 n */
} rev_table;

void rev_table_init(rev_table *t);
void rev_table_free(rev_table *t);
/* The entry of `revision`, or NULL. */
const param_rev *rev_table_find(const rev_table *t, int32_t revision);
/* Add (unless the revision is there already: the first one stays).  0, or -1 when out of
 * memory (the table is unchanged). */
int rev_table_add(rev_table *t, const param_rev *r);
/* The entry added last, or NULL. */
const param_rev *rev_table_last(const rev_table *t);

#endif
