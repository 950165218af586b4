/* config_emit.c - the effective configuration as YAML (libyaml emitter).
 *
 * Sections and keys in table order, numbers in the shortest form that reads back to the
 * same double, so that epi_config_load_string(epi_config_to_yaml(c)) gives c again.  An
 * empty run.id is left out: the derived id names one process, not the configuration.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "config_internal.h"

static int scalar(yaml_emitter_t *e, const char *text, int plain)
{
  yaml_event_t ev;
  yaml_scalar_event_initialize(&ev, NULL, NULL, (yaml_char_t *)text, (int)strlen(text), 1, 1,
                               plain ? YAML_PLAIN_SCALAR_STYLE : YAML_ANY_SCALAR_STYLE);
  return yaml_emitter_emit(e, &ev);
}

static int map_start(yaml_emitter_t *e, int flow)
{
  yaml_event_t ev;
  yaml_mapping_start_event_initialize(&ev, NULL, NULL, 1,
                                      flow ? YAML_FLOW_MAPPING_STYLE : YAML_BLOCK_MAPPING_STYLE);
  return yaml_emitter_emit(e, &ev);
}

static int map_end(yaml_emitter_t *e)
{
  yaml_event_t ev;
  yaml_mapping_end_event_initialize(&ev);
  return yaml_emitter_emit(e, &ev);
}

static int seq_start(yaml_emitter_t *e, int flow)
{
  yaml_event_t ev;
  yaml_sequence_start_event_initialize(&ev, NULL, NULL, 1,
                                       flow ? YAML_FLOW_SEQUENCE_STYLE : YAML_BLOCK_SEQUENCE_STYLE);
  return yaml_emitter_emit(e, &ev);
}

static int seq_end(yaml_emitter_t *e)
{
  yaml_event_t ev;
  yaml_sequence_end_event_initialize(&ev);
  return yaml_emitter_emit(e, &ev);
}

static int number(yaml_emitter_t *e, double v)
{
  char buf[40];
  epi_config_format_double(v, buf, sizeof buf);
  return scalar(e, buf, 1);
}

static int emit_override(yaml_emitter_t *e, const epi_override *o)
{
  char buf[32];
  int ok = map_start(e, 0);
  if (o->center > 0) {
    snprintf(buf, sizeof buf, "%d", o->center);
    ok = ok && scalar(e, "center", 1) && scalar(e, buf, 1);
  } else {
    ok = ok && scalar(e, "ids", 1) && seq_start(e, 1);
    for (int i = 0; ok && i < o->n_ids; i++) {
      snprintf(buf, sizeof buf, "%d", o->ids[i]);
      ok = scalar(e, buf, 1);
    }
    ok = ok && seq_end(e);
  }
  if (o->has_J) ok = ok && scalar(e, "J", 1) && number(e, o->J);
  if (o->has_J_scale) ok = ok && scalar(e, "J_scale", 1) && number(e, o->J_scale);
  if (o->has_K) ok = ok && scalar(e, "K", 1) && number(e, o->K);
  if (o->has_K_scale) ok = ok && scalar(e, "K_scale", 1) && number(e, o->K_scale);
  return ok && map_end(e);
}

static int emit_all(yaml_emitter_t *e, const epi_config *cfg)
{
  yaml_event_t ev;
  yaml_stream_start_event_initialize(&ev, YAML_UTF8_ENCODING);
  int ok = yaml_emitter_emit(e, &ev);
  yaml_document_start_event_initialize(&ev, NULL, NULL, NULL, 1);
  ok = ok && yaml_emitter_emit(e, &ev) && map_start(e, 0);

  char sec[32] = "";
  for (size_t i = 0; ok && i < epi_config_nkeys(); i++) {
    const epi_config_key *k = epi_config_key_at(i);
    const char *dot = strchr(k->path, '.');
    size_t sl = (size_t)(dot - k->path);
    if (strlen(sec) != sl || strncmp(sec, k->path, sl)) {
      if (sec[0]) ok = ok && map_end(e);
      snprintf(sec, sizeof sec, "%.*s", (int)sl, k->path);
      ok = ok && scalar(e, sec, 1) && map_start(e, 0);
    }
    if (k->type == EPI_CFG_STRING && !strcmp(k->path, "run.id") && !cfg->run.id[0]) continue;
    char text[EPI_CONFIG_URL_LEN + 8];
    epi_config_key_text(cfg, k, text, sizeof text);
    ok = ok && scalar(e, dot + 1, 1) && scalar(e, text, k->type != EPI_CFG_STRING);
    /* scene.overrides right after the last scene key */
    const epi_config_key *nk = epi_config_key_at(i + 1);
    if (ok && !strcmp(sec, "scene") && (!nk || strncmp(nk->path, "scene.", 6))) {
      ok = scalar(e, "overrides", 1) && seq_start(e, cfg->scene.n_overrides == 0);
      for (int o = 0; ok && o < cfg->scene.n_overrides; o++)
        ok = emit_override(e, &cfg->scene.overrides[o]);
      ok = ok && seq_end(e);
    }
  }
  ok = ok && map_end(e) && map_end(e);
  yaml_document_end_event_initialize(&ev, 1);
  ok = ok && yaml_emitter_emit(e, &ev);
  yaml_stream_end_event_initialize(&ev);
  return ok && yaml_emitter_emit(e, &ev);
}

static int run_emitter(yaml_emitter_t *e, const epi_config *cfg, char *err, size_t errlen)
{
  yaml_emitter_set_unicode(e, 1);
  yaml_emitter_set_width(e, 100);
  int ok = emit_all(e, cfg) && yaml_emitter_flush(e);
  if (!ok)
    epi_config_errf(err, errlen, "writing the configuration as YAML: %s",
                    e->problem ? e->problem : "write error");
  return ok ? EPI_OK : EPI_EINVAL;
}

int epi_config_write_yaml(const epi_config *cfg, FILE *f, char *err, size_t errlen)
{
  yaml_emitter_t e;
  if (!yaml_emitter_initialize(&e)) return EPI_ENOMEM;
  yaml_emitter_set_output_file(&e, f);
  int rc = run_emitter(&e, cfg, err, errlen);
  yaml_emitter_delete(&e);
  return rc;
}

typedef struct {
  char *buf;
  size_t len, cap;
} growbuf;

static int grow_write(void *data, unsigned char *bytes, size_t size)
{
  growbuf *g = data;
  if (g->len + size + 1 > g->cap) {
    size_t cap = g->cap ? g->cap : 4096;
    while (g->len + size + 1 > cap) cap *= 2;
    char *nb = realloc(g->buf, cap);
    if (!nb) return 0;
    g->buf = nb;
    g->cap = cap;
  }
  memcpy(g->buf + g->len, bytes, size);
  g->len += size;
  g->buf[g->len] = 0;
  return 1;
}

char *epi_config_to_yaml(const epi_config *cfg, char *err, size_t errlen)
{
  yaml_emitter_t e;
  growbuf g = {0};
  if (!yaml_emitter_initialize(&e)) return NULL;
  yaml_emitter_set_output(&e, grow_write, &g);
  int rc = run_emitter(&e, cfg, err, errlen);
  yaml_emitter_delete(&e);
  if (rc != EPI_OK) {
    free(g.buf);
    return NULL;
  }
  return g.buf ? g.buf : calloc(1, 1);
}
