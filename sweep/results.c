/* results.c - summary.yaml (libyaml document) and profile.csv as named numbers. */
#include "results.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "files.h"

long epi_sweep_keys_find(const epi_sweep_keys *k, const char *name)
{
  for (size_t i = 0; i < k->n; i++)
    if (!strcmp(k->name[i], name)) return (long)i;
  return -1;
}

long epi_sweep_keys_add(epi_sweep_keys *k, const char *name)
{
  long i = epi_sweep_keys_find(k, name);
  if (i >= 0) return i;
  if (k->n == k->cap) {
    size_t cap = k->cap ? 2 * k->cap : 64;
    char **p = realloc(k->name, cap * sizeof *p);
    if (!p) return -1;
    k->name = p, k->cap = cap;
  }
  if (!(k->name[k->n] = strdup(name))) return -1;
  return (long)k->n++;
}

void epi_sweep_keys_free(epi_sweep_keys *k)
{
  for (size_t i = 0; i < k->n; i++) free(k->name[i]);
  free(k->name);
  *k = (epi_sweep_keys){0};
}

int epi_sweep_values_add(epi_sweep_values *v, long key, double value)
{
  if (v->n == v->cap) {
    size_t cap = v->cap ? 2 * v->cap : 64;
    long *k = realloc(v->key, cap * sizeof *k);
    if (!k) return -1;
    v->key = k;
    double *x = realloc(v->value, cap * sizeof *x);
    if (!x) return -1;
    v->value = x, v->cap = cap;
  }
  v->key[v->n] = key;
  v->value[v->n++] = value;
  return 0;
}

void epi_sweep_values_free(epi_sweep_values *v)
{
  free(v->key);
  free(v->value);
  *v = (epi_sweep_values){0};
}

/* A plain scalar that is a number (nan included: analysis_node writes "nan" for no data). */
static int number(const char *s, double *v)
{
  char *end;
  if (!*s) return 0;
  if (!strcmp(s, "nan") || !strcmp(s, ".nan") || !strcmp(s, ".NaN")) {
    *v = NAN;
    return 1;
  }
  *v = strtod(s, &end);
  return !*end;
}

static int flatten(yaml_document_t *doc, yaml_node_t *n, const char *prefix,
                   epi_sweep_keys *keys, epi_sweep_values *out)
{
  for (yaml_node_pair_t *p = n->data.mapping.pairs.start; p < n->data.mapping.pairs.top; p++) {
    yaml_node_t *kn = yaml_document_get_node(doc, p->key), *vn = yaml_document_get_node(doc, p->value);
    if (kn->type != YAML_SCALAR_NODE) continue;
    char name[256];
    snprintf(name, sizeof name, "%s%s%s", prefix, *prefix ? "." : "", (char *)kn->data.scalar.value);
    double v;
    if (vn->type == YAML_MAPPING_NODE) {
      if (flatten(doc, vn, name, keys, out)) return -1;
    } else if (vn->type == YAML_SCALAR_NODE && vn->data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
               number((char *)vn->data.scalar.value, &v)) {
      long k = epi_sweep_keys_add(keys, name);
      if (k < 0 || epi_sweep_values_add(out, k, v)) return -1;
    }
  }
  return 0;
}

int epi_sweep_summary_read(const char *path, epi_sweep_keys *keys, epi_sweep_values *out,
                           char *err, size_t errlen)
{
  FILE *f = fopen(path, "rb");
  if (!f) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return -1;
  }
  yaml_parser_t parser;
  yaml_document_t doc;
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_file(&parser, f);
  int rc = -1;
  if (!yaml_parser_load(&parser, &doc)) {
    snprintf(err, errlen, "%s:%lu:%lu: YAML syntax error: %s", path,
             (unsigned long)parser.problem_mark.line + 1,
             (unsigned long)parser.problem_mark.column + 1,
             parser.problem ? parser.problem : "unreadable");
  } else {
    yaml_node_t *root = yaml_document_get_root_node(&doc);
    if (!root || root->type != YAML_MAPPING_NODE)
      snprintf(err, errlen, "%s: expected a mapping of results", path);
    else if (flatten(&doc, root, "", keys, out))
      snprintf(err, errlen, "%s: out of memory", path);
    else
      rc = 0;
    yaml_document_delete(&doc);
  }
  yaml_parser_delete(&parser);
  fclose(f);
  return rc;
}

int epi_sweep_csv_read(const char *path, epi_sweep_keys *keys, epi_sweep_values **rows,
                       size_t *nrows, char *err, size_t errlen)
{
  char *text = epi_sweep_read_file(path, NULL);
  *rows = NULL;
  *nrows = 0;
  if (!text) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return -1;
  }
  long col[256];
  size_t ncol = 0, line = 1;
  /* analysis_node's profile.csv starts with "# " provenance lines: comments are skipped */
  char *save_line, *l = strtok_r(text, "\n", &save_line);
  while (l && l[0] == '#') l = strtok_r(NULL, "\n", &save_line), line++;
  if (!l) {
    snprintf(err, errlen, "%s: empty (expected a header line)", path);
    free(text);
    return -1;
  }
  for (char *save, *c = strtok_r(l, ",", &save); c && ncol < 256; c = strtok_r(NULL, ",", &save))
    col[ncol++] = epi_sweep_keys_add(keys, c);
  while ((l = strtok_r(NULL, "\n", &save_line))) {
    line++;
    if (l[0] == '#') continue;
    epi_sweep_values *r = realloc(*rows, (*nrows + 1) * sizeof *r);
    if (!r) break;
    *rows = r;
    r += (*nrows)++;
    *r = (epi_sweep_values){0};
    size_t i = 0;
    for (char *p = l;; i++) {
      char *comma = strchr(p, ',');
      if (comma) *comma = 0;
      double v;
      if (i >= ncol || !number(p, &v)) {
        snprintf(err, errlen, "%s:%zu: column %zu: '%s' is %s", path, line, i + 1, p,
                 i >= ncol ? "past the header's columns" : "not a number");
        free(text);
        return -1;
      }
      epi_sweep_values_add(r, col[i], v);
      if (!comma) break;
      p = comma + 1;
    }
  }
  free(text);
  return 0;
}
