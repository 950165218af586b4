/* yaml_out.c - YAML events with a sticky error (see yaml_out.h). */
#include "yaml_out.h"

#include <string.h>

static void emit(epi_yaml_out *w, yaml_event_t *ev) { w->ok = yaml_emitter_emit(w->em, ev); }

void epi_yaml_out_doc(epi_yaml_out *w, int start)
{
  yaml_event_t ev;
  if (!w->ok) return;
  if (start) {
    yaml_stream_start_event_initialize(&ev, YAML_UTF8_ENCODING);
    emit(w, &ev);
    if (!w->ok) return;
    yaml_document_start_event_initialize(&ev, NULL, NULL, NULL, 1);
  } else {
    yaml_document_end_event_initialize(&ev, 1);
    emit(w, &ev);
    if (!w->ok) return;
    yaml_stream_end_event_initialize(&ev);
  }
  emit(w, &ev);
}

void epi_yaml_out_scalar(epi_yaml_out *w, const char *text, yaml_scalar_style_t style)
{
  yaml_event_t ev;
  if (!w->ok) return;
  yaml_scalar_event_initialize(&ev, NULL, NULL, (yaml_char_t *)text, (int)strlen(text), 1, 1,
                               style);
  emit(w, &ev);
}

void epi_yaml_out_map(epi_yaml_out *w, int start, int flow)
{
  yaml_event_t ev;
  if (!w->ok) return;
  if (start)
    yaml_mapping_start_event_initialize(&ev, NULL, NULL, 1,
                                        flow ? YAML_FLOW_MAPPING_STYLE : YAML_BLOCK_MAPPING_STYLE);
  else
    yaml_mapping_end_event_initialize(&ev);
  emit(w, &ev);
}

void epi_yaml_out_seq(epi_yaml_out *w, int start, int flow)
{
  yaml_event_t ev;
  if (!w->ok) return;
  if (start)
    yaml_sequence_start_event_initialize(
        &ev, NULL, NULL, 1, flow ? YAML_FLOW_SEQUENCE_STYLE : YAML_BLOCK_SEQUENCE_STYLE);
  else
    yaml_sequence_end_event_initialize(&ev);
  emit(w, &ev);
}
