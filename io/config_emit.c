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
#include "yaml_out.h"

static void scalar(epi_yaml_out *w, const char *text, int plain)
{
  epi_yaml_out_scalar(w, text, plain ? YAML_PLAIN_SCALAR_STYLE : YAML_ANY_SCALAR_STYLE);
}

static void number(epi_yaml_out *w, double v)
{
  char buf[40];
  epi_config_format_double(v, buf, sizeof buf);
  scalar(w, buf, 1);
}

static void emit_override(epi_yaml_out *w, const epi_override *o)
{
  char buf[32];
  epi_yaml_out_map(w, 1, 0);
  if (o->center > 0) {
    snprintf(buf, sizeof buf, "%d", o->center);
    scalar(w, "center", 1);
    scalar(w, buf, 1);
  } else {
    scalar(w, "ids", 1);
    epi_yaml_out_seq(w, 1, 1);
    for (int i = 0; i < o->n_ids; i++) {
      snprintf(buf, sizeof buf, "%d", o->ids[i]);
      scalar(w, buf, 1);
    }
    epi_yaml_out_seq(w, 0, 1);
  }
  const struct {
    int has;
    const char *name;
    double v;
  } f[] = {{o->has_J, "J", o->J},
           {o->has_J_scale, "J_scale", o->J_scale},
           {o->has_K, "K", o->K},
           {o->has_K_scale, "K_scale", o->K_scale}};
  for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
    if (f[i].has) {
      scalar(w, f[i].name, 1);
      number(w, f[i].v);
    }
  epi_yaml_out_map(w, 0, 0);
}

static int emit_all(yaml_emitter_t *e, const epi_config *cfg)
{
  epi_yaml_out w = {e, 1};
  epi_yaml_out_doc(&w, 1);
  epi_yaml_out_map(&w, 1, 0);
  char sec[32] = "";
  for (size_t i = 0; w.ok && i < epi_config_nkeys(); i++) {
    const epi_config_key *k = epi_config_key_at(i);
    const char *dot = strchr(k->path, '.');
    size_t sl = (size_t)(dot - k->path);
    if (strlen(sec) != sl || strncmp(sec, k->path, sl)) {
      if (sec[0]) epi_yaml_out_map(&w, 0, 0);
      snprintf(sec, sizeof sec, "%.*s", (int)sl, k->path);
      scalar(&w, sec, 1);
      epi_yaml_out_map(&w, 1, 0);
    }
    if (k->type == EPI_CFG_STRING && !strcmp(k->path, "run.id") && !cfg->run.id[0]) continue;
    char text[EPI_CONFIG_URL_LEN + 8];
    epi_config_key_text(cfg, k, text, sizeof text);
    scalar(&w, dot + 1, 1);
    scalar(&w, text, k->type != EPI_CFG_STRING);
    /* scene.overrides right after the last scene key */
    const epi_config_key *nk = epi_config_key_at(i + 1);
    if (!strcmp(sec, "scene") && (!nk || strncmp(nk->path, "scene.", 6))) {
      scalar(&w, "overrides", 1);
      epi_yaml_out_seq(&w, 1, cfg->scene.n_overrides == 0);
      for (int o = 0; o < cfg->scene.n_overrides; o++) emit_override(&w, &cfg->scene.overrides[o]);
      epi_yaml_out_seq(&w, 0, 0);
    }
  }
  epi_yaml_out_map(&w, 0, 0);
  epi_yaml_out_map(&w, 0, 0);
  epi_yaml_out_doc(&w, 0);
  return w.ok;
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
