/* provenance.h - what an analysis was made from, written beside its numbers.
 *
 * The program's version (git describe at build time, io/version.h), the input and the
 * window options, and every PARAMS revision whose states the window took: its cycles,
 * its state count, the SHA-256 of its full effective configuration (the config_yaml that
 * PARAMS carries) and that configuration itself.  profile.csv gets this as a commented
 * header (output.c adds the columns' units from the table of observables.h), summary.yaml
 * as a `provenance` map.  A window over more than one revision (a run steered live, e.g. `simctl set params.K 0.3`) averages
 * different models: provenance_span_warning says so.
 *
 * Entries are indexed like rev_table (arrival order), so a state finds its revision's
 * entry in constant time from the rev_table entry analysis_node already looked up.
 */
#ifndef EPI_ANALYSIS_PROVENANCE_H
#define EPI_ANALYSIS_PROVENANCE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "yaml_out.h"

typedef struct {
  int32_t revision;
  char *config_yaml;  /* NULL: slot not filled */
  char sha256[65];    /* of config_yaml, hex */
  int64_t states;     /* states of this revision analysed */
  int64_t first_cycle, last_cycle;
} prov_rev;

typedef struct {
  prov_rev *v;          /* by rev_table index */
  size_t n, cap;
  char *input;          /* the LCM URL read and the channels (g_free) */
  long from_cycle, to_cycle; /* to_cycle < 0: no end */
  long revision;        /* --revision (-1: all) */
  int split_revisions;
} provenance;

void provenance_init(provenance *p);
void provenance_free(provenance *p);
/* What was read: the LCM URL (NULL: LCM's default) and the channel prefix.  Not the
 * output options: one analysis written to two directories is the same analysis. */
int provenance_set_input(provenance *p, const char *url, const char *prefix);
/* The configuration of the revision at rev_table index `index` (the first one stays).  0,
 * or -1 when out of memory. */
int provenance_add_params(provenance *p, size_t index, int32_t revision, const char *config_yaml);
/* A state of the revision at `index` was analysed. */
void provenance_note_state(provenance *p, size_t index, int64_t cycle);
/* Revisions with analysed states (restricted to `only` when only >= 0). */
size_t provenance_covered(const provenance *p, long only);
/* When the window (restricted to `only` when >= 0) took states of more than one revision:
 * a warning naming them with their cycles into buf, and 1; else 0. */
int provenance_span_warning(const provenance *p, long only, char *buf, size_t len);
/* The commented header of profile.csv ("# " lines), before the column line. */
void provenance_write_csv_header(const provenance *p, long only, const char *run_id,
                                 const char *instance, FILE *f);
/* The `provenance` key and its map, inside summary.yaml's top-level map. */
void provenance_write_yaml(const provenance *p, long only, epi_yaml_out *w);

#endif
