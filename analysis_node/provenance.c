/* provenance.c - the record of what made an analysis (see provenance.h). */
#include "provenance.h"

#include <glib.h>
#include <stdlib.h>
#include <string.h>

#include "version.h"

void provenance_init(provenance *p)
{
  memset(p, 0, sizeof *p);
  p->to_cycle = -1;
  p->revision = -1;
}

void provenance_free(provenance *p)
{
  for (size_t i = 0; i < p->n; i++) free(p->v[i].config_yaml);
  free(p->v);
  g_free(p->input);
  memset(p, 0, sizeof *p);
}

int provenance_set_input(provenance *p, const char *url, const char *prefix)
{
  free(p->input);
  p->input = g_strdup_printf("%s, channels %sSTATE and %sPARAMS", url ? url : "(LCM default)",
                             prefix, prefix);
  return p->input ? 0 : -1;
}

int provenance_add_params(provenance *p, size_t index, int32_t revision, const char *config_yaml)
{
  if (index >= p->cap) {
    size_t cap = p->cap ? 2 * p->cap : 16;
    while (cap <= index) cap *= 2;
    prov_rev *v = realloc(p->v, cap * sizeof *v);
    if (!v) return -1;
    memset(v + p->cap, 0, (cap - p->cap) * sizeof *v);
    p->v = v;
    p->cap = cap;
  }
  if (index >= p->n) p->n = index + 1;
  prov_rev *r = &p->v[index];
  if (r->config_yaml) return 0;
  const char *y = config_yaml ? config_yaml : "";
  r->config_yaml = strdup(y);
  if (!r->config_yaml) return -1;
  gchar *h = g_compute_checksum_for_string(G_CHECKSUM_SHA256, y, -1);
  snprintf(r->sha256, sizeof r->sha256, "%s", h ? h : "");
  g_free(h);
  r->revision = revision;
  r->first_cycle = r->last_cycle = -1;
  return 0;
}

void provenance_note_state(provenance *p, size_t index, int64_t cycle)
{
  if (index >= p->n || !p->v[index].config_yaml) return;
  prov_rev *r = &p->v[index];
  if (r->states++ == 0 || cycle < r->first_cycle) r->first_cycle = cycle;
  if (cycle > r->last_cycle) r->last_cycle = cycle;
}

static int taken(const prov_rev *r, long only)
{
  return r->config_yaml && r->states > 0 && (only < 0 || r->revision == only);
}

size_t provenance_covered(const provenance *p, long only)
{
  size_t k = 0;
  for (size_t i = 0; i < p->n; i++) k += taken(&p->v[i], only);
  return k;
}

int provenance_span_warning(const provenance *p, long only, char *buf, size_t len)
{
  size_t k = provenance_covered(p, only);
  if (k < 2) return 0;
  int n = snprintf(buf, len, "the window spans %zu parameter revisions (", k);
  size_t shown = 0;
  for (size_t i = 0; i < p->n && n > 0 && (size_t)n < len; i++) {
    const prov_rev *r = &p->v[i];
    if (!taken(r, only)) continue;
    if (shown++ == 4) {
      n += snprintf(buf + n, len - (size_t)n, ", ...");
      break;
    }
    n += snprintf(buf + n, len - (size_t)n, "%s%d at cycles %lld..%lld", shown > 1 ? ", " : "",
                  r->revision, (long long)r->first_cycle, (long long)r->last_cycle);
  }
  if (n > 0 && (size_t)n < len)
    snprintf(buf + n, len - (size_t)n,
             "): its averages mix different parameters; use --revision R or --split-revisions");
  return 1;
}

void provenance_write_csv_header(const provenance *p, long only, const char *run_id,
                                 const char *instance, FILE *f)
{
  fprintf(f, "# analysis_node (epi-cil) %s\n", epi_version());
  fprintf(f, "# run_id: %s\n", run_id && run_id[0] ? run_id : "(none)");
  fprintf(f, "# instance: %s\n", instance && instance[0] ? instance : "(none)");
  fprintf(f, "# input: %s\n", p->input ? p->input : "");
  char to[32] = "none", rev[32] = "all";
  if (p->to_cycle >= 0) snprintf(to, sizeof to, "%ld", p->to_cycle);
  if (only >= 0) snprintf(rev, sizeof rev, "%ld", only);
  fprintf(f, "# window: from_cycle %ld, to_cycle %s, revision %s\n", p->from_cycle, to, rev);
  for (size_t i = 0; i < p->n; i++) {
    const prov_rev *r = &p->v[i];
    if (!taken(r, only)) continue;
    fprintf(f, "# revision %d: cycles %lld..%lld, %lld states, config sha256 %s "
            "(the configuration is in summary.yaml)\n", r->revision, (long long)r->first_cycle,
            (long long)r->last_cycle, (long long)r->states, r->sha256);
  }
}

static void key(epi_yaml_out *w, const char *k) { epi_yaml_out_scalar(w, k, YAML_PLAIN_SCALAR_STYLE); }
static void kint(epi_yaml_out *w, const char *k, long long v)
{
  char b[32];
  snprintf(b, sizeof b, "%lld", v);
  key(w, k);
  epi_yaml_out_scalar(w, b, YAML_PLAIN_SCALAR_STYLE);
}
static void kstr(epi_yaml_out *w, const char *k, const char *v)
{
  key(w, k);
  epi_yaml_out_scalar(w, v ? v : "", YAML_DOUBLE_QUOTED_SCALAR_STYLE);
}

void provenance_write_yaml(const provenance *p, long only, epi_yaml_out *w)
{
  key(w, "provenance");
  epi_yaml_out_map(w, 1, 0);
  kstr(w, "program", "analysis_node");
  kstr(w, "version", epi_version());
  kstr(w, "input", p->input);
  key(w, "options");
  epi_yaml_out_map(w, 1, 0);
  kint(w, "from_cycle", p->from_cycle);
  if (p->to_cycle >= 0) kint(w, "to_cycle", p->to_cycle);
  if (only >= 0) kint(w, "revision", only);
  key(w, "split_revisions");
  epi_yaml_out_scalar(w, p->split_revisions ? "true" : "false", YAML_PLAIN_SCALAR_STYLE);
  epi_yaml_out_map(w, 0, 0);
  kint(w, "revisions_in_window", (long long)provenance_covered(p, only));
  key(w, "revisions");
  epi_yaml_out_seq(w, 1, 0);
  for (size_t i = 0; i < p->n; i++) {
    const prov_rev *r = &p->v[i];
    if (!taken(r, only)) continue;
    epi_yaml_out_map(w, 1, 0);
    kint(w, "revision", r->revision);
    kint(w, "states", r->states);
    kint(w, "first_cycle", r->first_cycle);
    kint(w, "last_cycle", r->last_cycle);
    kstr(w, "config_sha256", r->sha256);
    key(w, "config");
    epi_yaml_out_scalar(w, r->config_yaml, YAML_LITERAL_SCALAR_STYLE);
    epi_yaml_out_map(w, 0, 0);
  }
  epi_yaml_out_seq(w, 0, 0);
  epi_yaml_out_map(w, 0, 0);
}
