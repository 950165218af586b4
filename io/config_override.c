/* config_override.c - scene.overrides: per-cell J and K (see config.h, scene.h).
 *
 * An override picks cells by `center: N` (the N cells nearest the tissue centre) or by
 * `ids: [..]`, and sets J and/or K absolutely or as a multiple of params.J / params.K.
 * Through --set, giving a selector replaces the other selector, and giving J (K) replaces
 * J_scale (K_scale) and vice versa, so that an override can be changed from the command
 * line; in YAML both in one map are refused (epi_config_check_override).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config_internal.h"

const char *const epi_config_override_fields[] = {"center", "ids",     "J",
                                                  "K",      "J_scale", "K_scale", NULL};

/* Ranges: J and K as the params rows; scales and counts here. */
static const epi_config_key scale_range = {"", EPI_CFG_DOUBLE, 0, 0, 0, 100, 0, 0, 0, NULL,
                                           NULL, 0, "", NULL};
static const epi_config_key center_range = {"", EPI_CFG_INT, 0, 0, 1, EPI_MAX_OVERRIDE_IDS, 0, 0, 0, NULL,
                                            NULL, 0, "", NULL};
static const epi_config_key id_range = {"", EPI_CFG_INT, 0, 0, 0, 1e8, 0, 0, 0, NULL,
                                        NULL, 0, "", NULL};

int epi_config_override_set_field(epi_override *o, const char *path, const char *field,
                                  const char *text, char *err, size_t errlen)
{
  double v;
  if (!strcmp(field, "center")) {
    if (epi_config_check_number(path, &center_range, text, 1, &v, err, errlen))
      return EPI_EINVAL;
    o->center = (int)v;
    o->n_ids = 0;
    return EPI_OK;
  }
  int is_J = !strcmp(field, "J"), is_K = !strcmp(field, "K");
  int is_Js = !strcmp(field, "J_scale"), is_Ks = !strcmp(field, "K_scale");
  if (is_J || is_K) {
    if (epi_config_check_number(path, epi_config_key_find(is_J ? "params.J" : "params.K"), text,
                                0, &v, err, errlen))
      return EPI_EINVAL;
    if (is_J) o->J = v, o->has_J = 1, o->has_J_scale = 0;
    else o->K = v, o->has_K = 1, o->has_K_scale = 0;
    return EPI_OK;
  }
  if (is_Js || is_Ks) {
    if (epi_config_check_number(path, &scale_range, text, 0, &v, err, errlen)) return EPI_EINVAL;
    if (is_Js) o->J_scale = v, o->has_J_scale = 1, o->has_J = 0;
    else o->K_scale = v, o->has_K_scale = 1, o->has_K = 0;
    return EPI_OK;
  }
  if (!strcmp(field, "ids")) {
    epi_config_errf(err, errlen, "key '%s': expected a list of cell ids", path);
    return EPI_EINVAL;
  }
  epi_config_errf(err, errlen, "unknown key '%s', known in an override: center, ids, J, K, "
                  "J_scale, K_scale", path);
  return EPI_EINVAL;
}

int epi_config_override_set_ids(epi_override *o, const char *path, const char *const *items,
                                int n, int *bad, char *err, size_t errlen)
{
  if (bad) *bad = -1;
  if (n < 1 || n > EPI_MAX_OVERRIDE_IDS) {
    epi_config_errf(err, errlen, "key '%s': %d cell ids, allowed 1 to %d", path, n,
                    EPI_MAX_OVERRIDE_IDS);
    return EPI_EINVAL;
  }
  int ids[EPI_MAX_OVERRIDE_IDS];
  for (int i = 0; i < n; i++) {
    char p[160];
    double v;
    snprintf(p, sizeof p, "%s[%d]", path, i);
    if (bad) *bad = i;
    if (epi_config_check_number(p, &id_range, items[i], 1, &v, err, errlen)) return EPI_EINVAL;
    ids[i] = (int)v;
    for (int j = 0; j < i; j++)
      if (ids[j] == ids[i]) {
        epi_config_errf(err, errlen, "key '%s': cell id %d given twice", p, ids[i]);
        return EPI_EINVAL;
      }
  }
  if (bad) *bad = -1;
  memcpy(o->ids, ids, (size_t)n * sizeof ids[0]);
  o->n_ids = n;
  o->center = 0;
  return EPI_OK;
}

/* "[1, 2, 3]" or "1,2,3" into ids. */
static int set_ids_text(epi_override *o, const char *path, const char *text, char *err,
                        size_t errlen)
{
  char buf[1024];
  const char *items[EPI_MAX_OVERRIDE_IDS + 1];
  int n = 0;
  snprintf(buf, sizeof buf, "%s", text);
  char *s = buf, *e = buf + strlen(buf);
  while (*s == ' ') s++;
  while (e > s && e[-1] == ' ') e--;
  *e = 0;
  if (*s == '[') {
    if (e == s || e[-1] != ']') {
      epi_config_errf(err, errlen, "key '%s': value '%s' is not a list of cell ids like "
                      "[1, 2, 3]", path, text);
      return EPI_EINVAL;
    }
    s++;
    e[-1] = 0;
  }
  for (char *tok = strtok(s, ","); tok; tok = strtok(NULL, ",")) {
    if (n == EPI_MAX_OVERRIDE_IDS + 1) break;
    items[n++] = tok;
  }
  return epi_config_override_set_ids(o, path, items, n, NULL, err, errlen);
}

int epi_config_set_override_path(epi_config *cfg, const char *key, const char *value,
                                 const char *src, char *err, size_t errlen)
{
  epi_scene *sc = &cfg->scene;
  if (!strcmp(key, "scene.overrides")) {
    if (strcmp(value, "[]") != 0) {
      epi_config_errf(err, errlen, "key 'scene.overrides': only '[]' (clear the list) can be "
                      "set as a whole; set fields as scene.overrides.N.FIELD");
      return EPI_EINVAL;
    }
    sc->n_overrides = 0;
    return EPI_OK;
  }
  /* scene.overrides.N.FIELD */
  const char *p = key + strlen("scene.overrides.");
  char *end;
  long n = strtol(p, &end, 10);
  if (end == p || *end != '.' || n < 0) {
    epi_config_errf(err, errlen, "key '%s': expected scene.overrides.N.FIELD with N = 0, 1, "
                    "...", key);
    return EPI_EINVAL;
  }
  if (n > sc->n_overrides || n >= EPI_MAX_OVERRIDES) {
    epi_config_errf(err, errlen, "key '%s': override %ld does not exist; allowed 0 to %d "
                    "(%d = add one; at most %d)", key, n,
                    sc->n_overrides < EPI_MAX_OVERRIDES ? sc->n_overrides : EPI_MAX_OVERRIDES - 1,
                    sc->n_overrides, EPI_MAX_OVERRIDES);
    return EPI_EINVAL;
  }
  const char *field = end + 1;
  epi_override o = n < sc->n_overrides ? sc->overrides[n] : (epi_override){0};
  int rc = !strcmp(field, "ids") ? set_ids_text(&o, key, value, err, errlen)
                                 : epi_config_override_set_field(&o, key, field, value, err, errlen);
  if (rc) return rc;
  sc->overrides[n] = o;
  if (n == sc->n_overrides) sc->n_overrides++;
  snprintf(cfg->override_src[n], sizeof cfg->override_src[n], "%s", src ? src : "");
  return EPI_OK;
}

int epi_config_check_override(const epi_override *o, int index, const char *src, char *err,
                              size_t errlen)
{
  const char *sep = src && *src ? ": " : "";
  if (!src) src = "";
  if (o->center <= 0 && o->n_ids <= 0) {
    epi_config_errf(err, errlen, "%s%skey 'scene.overrides.%d': no cells chosen; give "
                    "center: N or ids: [..]", src, sep, index);
    return EPI_EINVAL;
  }
  if (o->center > 0 && o->n_ids > 0) {
    epi_config_errf(err, errlen, "%s%skey 'scene.overrides.%d': give either center or ids, "
                    "not both", src, sep, index);
    return EPI_EINVAL;
  }
  if (!o->has_J && !o->has_K && !o->has_J_scale && !o->has_K_scale) {
    epi_config_errf(err, errlen, "%s%skey 'scene.overrides.%d': nothing to override; give J, "
                    "K, J_scale or K_scale", src, sep, index);
    return EPI_EINVAL;
  }
  if ((o->has_J && o->has_J_scale) || (o->has_K && o->has_K_scale)) {
    epi_config_errf(err, errlen, "%s%skey 'scene.overrides.%d': give %s or %s_scale, not both",
                    src, sep, index, o->has_J && o->has_J_scale ? "J" : "K",
                    o->has_J && o->has_J_scale ? "J" : "K");
    return EPI_EINVAL;
  }
  return EPI_OK;
}
