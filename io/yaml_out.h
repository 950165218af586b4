/* yaml_out.h - writing YAML through the libyaml emitter, one call per event.
 *
 * The first failure is kept in ok and every later call does nothing, so a writer emits
 * everything and checks ok once at the end.  The caller owns the emitter (initialise it, set
 * its output, width and so on, delete it); config_emit.c and analysis_node's summary.yaml
 * use this.
 *
 *   epi_yaml_out w = {&emitter, 1};
 *   epi_yaml_out_doc(&w, 1); epi_yaml_out_map(&w, 1, 0); ...; epi_yaml_out_doc(&w, 0);
 *   if (!w.ok) ... emitter.problem ...
 */
#ifndef EPI_YAML_OUT_H
#define EPI_YAML_OUT_H

#include <yaml.h>

typedef struct {
  yaml_emitter_t *em;
  int ok; /* 1 until an event fails */
} epi_yaml_out;

/* start: stream and document start; else document and stream end. */
void epi_yaml_out_doc(epi_yaml_out *w, int start);
/* A scalar in the given style (YAML_PLAIN_SCALAR_STYLE, YAML_DOUBLE_QUOTED_SCALAR_STYLE,
 * YAML_ANY_SCALAR_STYLE: the emitter's choice); never tagged. */
void epi_yaml_out_scalar(epi_yaml_out *w, const char *text, yaml_scalar_style_t style);
/* Start (start = 1, block or flow style) or end a mapping / a sequence. */
void epi_yaml_out_map(epi_yaml_out *w, int start, int flow);
void epi_yaml_out_seq(epi_yaml_out *w, int start, int flow);

#endif
