/* config_yaml.c - load a configuration from YAML (libyaml document API).
 *
 * Every message starts with "NAME:LINE:COLUMN: " (1-based) of the node at fault.  Strict:
 * unknown sections and keys, repeated keys, lists or mappings where a value is expected and
 * quoted numbers are refused rather than guessed at.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <yaml.h>

#include "config_internal.h"

typedef struct {
  epi_config *cfg;
  yaml_document_t *doc;
  const char *name;
  char *err;
  size_t errlen;
  /* line (1-based) where each table key was first given in this document, 0 = not yet */
  unsigned long seen[EPI_CONFIG_MAX_KEYS];
  unsigned long seen_overrides;
} loader;

static const char *node_kind(const yaml_node_t *n)
{
  switch (n->type) {
  case YAML_SCALAR_NODE: return "a single value";
  case YAML_SEQUENCE_NODE: return "a list";
  case YAML_MAPPING_NODE: return "a mapping";
  default: return "nothing";
  }
}

static void where(const loader *L, const yaml_node_t *n, char *buf, size_t len)
{
  snprintf(buf, len, "%s:%lu:%lu", L->name, (unsigned long)n->start_mark.line + 1,
           (unsigned long)n->start_mark.column + 1);
}

/* Prefix msg with the node's location into L->err; returns EPI_EINVAL. */
static int fail_at(loader *L, const yaml_node_t *n, const char *msg)
{
  char w[EPI_CONFIG_SRC_LEN];
  where(L, n, w, sizeof w);
  epi_config_errf(L->err, L->errlen, "%s: %s", w, msg);
  return EPI_EINVAL;
}

static const char *scalar(const yaml_node_t *n) { return (const char *)n->data.scalar.value; }

/* A plain scalar that YAML reads as null: "", "~", "null". */
static int is_null(const yaml_node_t *n)
{
  if (n->type != YAML_SCALAR_NODE || n->data.scalar.style != YAML_PLAIN_SCALAR_STYLE) return 0;
  const char *s = scalar(n);
  return !*s || !strcmp(s, "~") || !strcmp(s, "null") || !strcmp(s, "Null") ||
         !strcmp(s, "NULL");
}

static const char *type_word(const epi_config_key *k)
{
  switch (k->type) {
  case EPI_CFG_DOUBLE: return "a number";
  case EPI_CFG_INT:
  case EPI_CFG_LONG: return "an integer";
  case EPI_CFG_BOOL:
  case EPI_CFG_TRIBOOL: return "a boolean";
  case EPI_CFG_ENUM: return "one name";
  case EPI_CFG_STRING: return "text";
  }
  return "a value";
}

static int load_key(loader *L, const epi_config_key *k, const yaml_node_t *key_node,
                    const yaml_node_t *val)
{
  char msg[768], allowed[160];
  size_t ix = epi_config_key_index(k);
  if (L->seen[ix]) {
    snprintf(msg, sizeof msg, "key '%s' given twice (first at line %lu)", k->path, L->seen[ix]);
    return fail_at(L, key_node, msg);
  }
  L->seen[ix] = (unsigned long)key_node->start_mark.line + 1;
  epi_config_key_allowed(k, allowed, sizeof allowed);
  if (val->type != YAML_SCALAR_NODE) {
    snprintf(msg, sizeof msg, "key '%s': expected %s, got %s; allowed %s", k->path,
             type_word(k), node_kind(val), allowed);
    return fail_at(L, val, msg);
  }
  const char *text = scalar(val);
  if (k->type != EPI_CFG_STRING && is_null(val)) {
    snprintf(msg, sizeof msg, "key '%s': no value given, allowed %s", k->path, allowed);
    return fail_at(L, val, msg);
  }
  if (k->type == EPI_CFG_STRING && is_null(val)) text = "";
  if (k->type != EPI_CFG_STRING && k->type != EPI_CFG_ENUM &&
      val->data.scalar.style != YAML_PLAIN_SCALAR_STYLE) {
    snprintf(msg, sizeof msg, "key '%s': value '%s' is quoted text, expected %s (write it "
             "without quotes), allowed %s", k->path, text, type_word(k), allowed);
    return fail_at(L, val, msg);
  }
  if (epi_config_set_scalar(L->cfg, k, text, msg, sizeof msg)) return fail_at(L, val, msg);
  char src[EPI_CONFIG_SRC_LEN];
  where(L, val, src, sizeof src);
  epi_config_note_src(L->cfg, k, src);
  return EPI_OK;
}

static int load_override(loader *L, const yaml_node_t *item, int index, epi_override *o)
{
  char msg[768], path[96];
  *o = (epi_override){0};
  if (item->type != YAML_MAPPING_NODE) {
    snprintf(msg, sizeof msg, "key 'scene.overrides.%d': expected a mapping {center: N | ids: "
             "[..], J, K, J_scale, K_scale}, got %s", index, node_kind(item));
    return fail_at(L, item, msg);
  }
  unsigned long seen[8] = {0};
  for (yaml_node_pair_t *pr = item->data.mapping.pairs.start; pr < item->data.mapping.pairs.top;
       pr++) {
    yaml_node_t *kn = yaml_document_get_node(L->doc, pr->key);
    yaml_node_t *vn = yaml_document_get_node(L->doc, pr->value);
    if (kn->type != YAML_SCALAR_NODE) return fail_at(L, kn, "expected a key name");
    const char *field = scalar(kn);
    snprintf(path, sizeof path, "scene.overrides.%d.%s", index, field);
    int f = 0;
    while (epi_config_override_fields[f] && strcmp(epi_config_override_fields[f], field)) f++;
    if (!epi_config_override_fields[f]) {
      epi_config_override_set_field(o, path, field, "", msg, sizeof msg); /* the message */
      return fail_at(L, kn, msg);
    }
    if (seen[f]) {
      snprintf(msg, sizeof msg, "key '%s' given twice (first at line %lu)", path, seen[f]);
      return fail_at(L, kn, msg);
    }
    seen[f] = (unsigned long)kn->start_mark.line + 1;
    if (!strcmp(field, "ids")) {
      if (vn->type != YAML_SEQUENCE_NODE) {
        snprintf(msg, sizeof msg, "key '%s': expected a list of cell ids, got %s", path,
                 node_kind(vn));
        return fail_at(L, vn, msg);
      }
      const char *items[EPI_MAX_OVERRIDE_IDS + 1];
      yaml_node_t *inodes[EPI_MAX_OVERRIDE_IDS + 1];
      int n = 0, bad;
      for (yaml_node_item_t *it = vn->data.sequence.items.start;
           it < vn->data.sequence.items.top && n <= EPI_MAX_OVERRIDE_IDS; it++) {
        yaml_node_t *in = yaml_document_get_node(L->doc, *it);
        if (in->type != YAML_SCALAR_NODE) {
          snprintf(msg, sizeof msg, "key '%s[%d]': expected a cell id, got %s", path, n,
                   node_kind(in));
          return fail_at(L, in, msg);
        }
        inodes[n] = in;
        items[n++] = scalar(in);
      }
      if (epi_config_override_set_ids(o, path, items, n, &bad, msg, sizeof msg))
        return fail_at(L, bad >= 0 ? inodes[bad] : vn, msg);
      continue;
    }
    if (vn->type != YAML_SCALAR_NODE || is_null(vn) ||
        vn->data.scalar.style != YAML_PLAIN_SCALAR_STYLE) {
      snprintf(msg, sizeof msg, "key '%s': expected %s, got %s", path,
               strcmp(field, "center") ? "a number" : "an integer",
               vn->type != YAML_SCALAR_NODE ? node_kind(vn)
               : is_null(vn)                ? "no value"
                                            : "quoted text");
      return fail_at(L, vn, msg);
    }
    if (epi_config_override_set_field(o, path, field, scalar(vn), msg, sizeof msg))
      return fail_at(L, vn, msg);
  }
  /* Both selectors, or a value both absolute and scaled, in one map: refuse (set_field
   * would silently keep the later one). */
  const char *clash = seen[0] && seen[1] ? "center or ids"
                      : seen[2] && seen[4] ? "J or J_scale"
                      : seen[3] && seen[5] ? "K or K_scale"
                                           : NULL;
  if (clash) {
    snprintf(msg, sizeof msg, "key 'scene.overrides.%d': give %s, not both", index, clash);
    return fail_at(L, item, msg);
  }
  char src[EPI_CONFIG_SRC_LEN];
  where(L, item, src, sizeof src);
  return epi_config_check_override(o, index, src, L->err, L->errlen);
}

static int load_overrides(loader *L, const yaml_node_t *key_node, const yaml_node_t *val)
{
  char msg[512];
  if (L->seen_overrides) {
    snprintf(msg, sizeof msg, "key 'scene.overrides' given twice (first at line %lu)",
             L->seen_overrides);
    return fail_at(L, key_node, msg);
  }
  L->seen_overrides = (unsigned long)key_node->start_mark.line + 1;
  epi_scene *sc = &L->cfg->scene;
  if (is_null(val)) {
    sc->n_overrides = 0;
    return EPI_OK;
  }
  if (val->type != YAML_SEQUENCE_NODE) {
    snprintf(msg, sizeof msg, "key 'scene.overrides': expected a list of overrides, got %s",
             node_kind(val));
    return fail_at(L, val, msg);
  }
  int n = 0;
  epi_override tmp[EPI_MAX_OVERRIDES];
  char srcs[EPI_MAX_OVERRIDES][EPI_CONFIG_SRC_LEN];
  for (yaml_node_item_t *it = val->data.sequence.items.start; it < val->data.sequence.items.top;
       it++, n++) {
    yaml_node_t *item = yaml_document_get_node(L->doc, *it);
    if (n == EPI_MAX_OVERRIDES) {
      snprintf(msg, sizeof msg, "key 'scene.overrides': more than %d overrides",
               EPI_MAX_OVERRIDES);
      return fail_at(L, item, msg);
    }
    if (load_override(L, item, n, &tmp[n])) return EPI_EINVAL;
    where(L, item, srcs[n], sizeof srcs[n]);
  }
  memcpy(sc->overrides, tmp, (size_t)n * sizeof tmp[0]);
  memcpy(L->cfg->override_src, srcs, (size_t)n * sizeof srcs[0]);
  sc->n_overrides = n;
  return EPI_OK;
}

static int load_section(loader *L, const char *sec, const yaml_node_t *val)
{
  char msg[768], path[128];
  if (is_null(val)) return EPI_OK; /* "params:" with nothing under it */
  if (val->type != YAML_MAPPING_NODE) {
    snprintf(msg, sizeof msg, "section '%s': expected a mapping of keys, got %s", sec,
             node_kind(val));
    return fail_at(L, val, msg);
  }
  for (yaml_node_pair_t *pr = val->data.mapping.pairs.start; pr < val->data.mapping.pairs.top;
       pr++) {
    yaml_node_t *kn = yaml_document_get_node(L->doc, pr->key);
    yaml_node_t *vn = yaml_document_get_node(L->doc, pr->value);
    if (kn->type != YAML_SCALAR_NODE) return fail_at(L, kn, "expected a key name");
    snprintf(path, sizeof path, "%s.%s", sec, scalar(kn));
    if (!strcmp(path, "scene.overrides")) {
      if (load_overrides(L, kn, vn)) return EPI_EINVAL;
      continue;
    }
    const epi_config_key *k = epi_config_key_find(path);
    if (!k) {
      epi_config_unknown_key(path, msg, sizeof msg);
      return fail_at(L, kn, msg);
    }
    if (load_key(L, k, kn, vn)) return EPI_EINVAL;
  }
  return EPI_OK;
}

static int load_document(loader *L, yaml_node_t *root)
{
  char msg[768];
  if (!root) return EPI_OK; /* empty file: all defaults */
  if (is_null(root)) return EPI_OK;
  if (root->type != YAML_MAPPING_NODE) {
    char list[128];
    epi_config_section_list(list, sizeof list);
    snprintf(msg, sizeof msg, "expected a mapping of sections (%s), got %s", list,
             node_kind(root));
    return fail_at(L, root, msg);
  }
  unsigned long sec_seen[EPI_CONFIG_NSECTIONS] = {0}; /* line where each was given */
  for (yaml_node_pair_t *pr = root->data.mapping.pairs.start; pr < root->data.mapping.pairs.top;
       pr++) {
    yaml_node_t *kn = yaml_document_get_node(L->doc, pr->key);
    yaml_node_t *vn = yaml_document_get_node(L->doc, pr->value);
    if (kn->type != YAML_SCALAR_NODE) return fail_at(L, kn, "expected a section name");
    const char *sec = scalar(kn);
    const int s = epi_config_section_index(sec);
    if (s < 0) {
      epi_config_unknown_key(sec, msg, sizeof msg);
      return fail_at(L, kn, msg);
    }
    if (sec_seen[s]) {
      snprintf(msg, sizeof msg, "section '%s' given twice (first at line %lu)", sec,
               sec_seen[s]);
      return fail_at(L, kn, msg);
    }
    sec_seen[s] = (unsigned long)kn->start_mark.line + 1;
    if (load_section(L, sec, vn)) return EPI_EINVAL;
  }
  return EPI_OK;
}

/* is_file: a configuration file, which must hold settings (an empty one used to run every
 * default without a word); a string (PARAMS' config_yaml, tests) may be empty. */
static int load_with_parser(epi_config *cfg, yaml_parser_t *parser, const char *name,
                            int is_file, char *err, size_t errlen)
{
  yaml_document_t doc;
  if (!yaml_parser_load(parser, &doc)) {
    const yaml_mark_t *m = parser->problem ? &parser->problem_mark : &parser->context_mark;
    epi_config_errf(err, errlen, "%s:%lu:%lu: YAML syntax error: %s%s%s", name,
                    (unsigned long)m->line + 1, (unsigned long)m->column + 1,
                    parser->problem ? parser->problem : "unreadable",
                    parser->context ? " " : "", parser->context ? parser->context : "");
    return EPI_EINVAL;
  }
  /* Work on a copy so that a refused file leaves cfg as it was. */
  epi_config *tmp = malloc(sizeof *tmp);
  loader *L = calloc(1, sizeof *L);
  if (!tmp || !L) {
    free(tmp);
    free(L);
    yaml_document_delete(&doc);
    epi_config_errf(err, errlen, "%s: out of memory", name);
    return EPI_ENOMEM;
  }
  *tmp = *cfg;
  L->cfg = tmp;
  L->doc = &doc;
  L->name = name;
  L->err = err;
  L->errlen = errlen;
  yaml_node_t *root = yaml_document_get_root_node(&doc);
  int rc;
  if (is_file && (!root || is_null(root))) {
    epi_config_errf(err, errlen, "%s: the file holds no settings (it is empty, or only "
                    "comments); a run on every default is not started by accident: give the "
                    "settings (e.g. start from config/island.yaml)", name);
    rc = EPI_EINVAL;
  } else {
    rc = load_document(L, root);
  }
  yaml_document_delete(&doc);
  if (rc == EPI_OK) {
    /* A second document would be ignored silently otherwise. */
    yaml_document_t next;
    if (!yaml_parser_load(parser, &next)) {
      epi_config_errf(err, errlen, "%s:%lu:%lu: YAML syntax error: %s", name,
                      (unsigned long)parser->problem_mark.line + 1,
                      (unsigned long)parser->problem_mark.column + 1,
                      parser->problem ? parser->problem : "unreadable");
      rc = EPI_EINVAL;
    } else {
      yaml_node_t *r = yaml_document_get_root_node(&next);
      if (r) {
        epi_config_errf(err, errlen, "%s:%lu:%lu: a second YAML document; a configuration is "
                        "one document", name, (unsigned long)r->start_mark.line + 1,
                        (unsigned long)r->start_mark.column + 1);
        rc = EPI_EINVAL;
      }
      yaml_document_delete(&next);
    }
  }
  if (rc == EPI_OK) *cfg = *tmp;
  free(tmp);
  free(L);
  return rc;
}

int epi_config_load_string(epi_config *cfg, const char *text, const char *name, char *err,
                           size_t errlen)
{
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) {
    epi_config_errf(err, errlen, "%s: cannot initialise the YAML parser", name);
    return EPI_ENOMEM;
  }
  yaml_parser_set_input_string(&parser, (const unsigned char *)text, strlen(text));
  int rc = load_with_parser(cfg, &parser, name, 0, err, errlen);
  yaml_parser_delete(&parser);
  return rc;
}

int epi_config_load_file(epi_config *cfg, const char *path, char *err, size_t errlen)
{
  FILE *f = fopen(path, "rb");
  if (!f) {
    epi_config_errf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return EPI_EINVAL;
  }
  struct stat st;
  if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
    fclose(f);
    epi_config_errf(err, errlen, "%s: is a directory, not a configuration file", path);
    return EPI_EINVAL;
  }
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) {
    fclose(f);
    epi_config_errf(err, errlen, "%s: cannot initialise the YAML parser", path);
    return EPI_ENOMEM;
  }
  yaml_parser_set_input_file(&parser, f);
  int rc = load_with_parser(cfg, &parser, path, 1, err, errlen);
  yaml_parser_delete(&parser);
  fclose(f);
  return rc;
}
