/* yaml_out.c - YAML events with a sticky error (see yaml_out.h). */
#include "yaml_out.h"

#include <string.h>

/* `made` is the return of the yaml_*_event_initialize call: when it failed (e.g. a scalar
 * that is not valid UTF-8) the event is not initialized and must not be emitted (libyaml
 * would free whatever the stack held: a double free found by tests/test_fuzz_decode.c). */
static void emit(epi_yaml_out *w, yaml_event_t *ev, int made)
{
  w->ok = made && yaml_emitter_emit(w->em, ev);
}

void epi_yaml_out_doc(epi_yaml_out *w, int start)
{
  yaml_event_t ev;
  if (!w->ok) return;
  if (start) {
    emit(w, &ev, yaml_stream_start_event_initialize(&ev, YAML_UTF8_ENCODING));
    if (!w->ok) return;
    emit(w, &ev, yaml_document_start_event_initialize(&ev, NULL, NULL, NULL, 1));
  } else {
    emit(w, &ev, yaml_document_end_event_initialize(&ev, 1));
    if (!w->ok) return;
    emit(w, &ev, yaml_stream_end_event_initialize(&ev));
  }
}

void epi_yaml_out_scalar(epi_yaml_out *w, const char *text, yaml_scalar_style_t style)
{
  yaml_event_t ev;
  if (!w->ok) return;
  emit(w, &ev, yaml_scalar_event_initialize(&ev, NULL, NULL, (yaml_char_t *)text,
                                            (int)strlen(text), 1, 1, style));
}

void epi_yaml_out_map(epi_yaml_out *w, int start, int flow)
{
  yaml_event_t ev;
  if (!w->ok) return;
  if (start)
    emit(w, &ev, yaml_mapping_start_event_initialize(
                     &ev, NULL, NULL, 1, flow ? YAML_FLOW_MAPPING_STYLE : YAML_BLOCK_MAPPING_STYLE));
  else
    emit(w, &ev, yaml_mapping_end_event_initialize(&ev));
}

void epi_yaml_out_seq(epi_yaml_out *w, int start, int flow)
{
  yaml_event_t ev;
  if (!w->ok) return;
  if (start)
    emit(w, &ev, yaml_sequence_start_event_initialize(
                     &ev, NULL, NULL, 1, flow ? YAML_FLOW_SEQUENCE_STYLE : YAML_BLOCK_SEQUENCE_STYLE));
  else
    emit(w, &ev, yaml_sequence_end_event_initialize(&ev));
}
