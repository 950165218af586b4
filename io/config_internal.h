/* config_internal.h - helpers shared by io/config*.c (not a public interface). */
#ifndef EPI_CONFIG_INTERNAL_H
#define EPI_CONFIG_INTERNAL_H

#include "config.h"

void epi_config_errf(char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Set a table key from text after checking type and range (no source bookkeeping). */
int epi_config_set_scalar(epi_config *cfg, const epi_config_key *k, const char *text, char *err,
                          size_t errlen);
/* Parse text as a number in range's range (integer: also integral); message names path. */
int epi_config_check_number(const char *path, const epi_config_key *range, const char *text,
                            int integer, double *v, char *err, size_t errlen);
int epi_config_parse_bool(const char *t, int *b);

#define EPI_CONFIG_NSECTIONS 5 /* scene, params, substrate, run, lcm */
/* Index of a section name in that order, or -1 when it is not one. */
int epi_config_section_index(const char *name);
/* The section names as "scene, params, substrate, run, lcm". */
void epi_config_section_list(char *buf, size_t len);
/* "unknown key 'x.y', known in x: ..." / "unknown section ..." */
void epi_config_unknown_key(const char *path, char *err, size_t errlen);
/* Record that key k was set from src (for messages between keys). */
void epi_config_note_src(epi_config *cfg, const epi_config_key *k, const char *src);

/* Overrides (config_override.c). */
extern const char *const epi_config_override_fields[]; /* NULL-terminated */
/* Set one field (center, J, K, J_scale, K_scale) of o from text; path names it in messages. */
int epi_config_override_set_field(epi_override *o, const char *path, const char *field,
                                  const char *text, char *err, size_t errlen);
/* Set o's ids from n texts; on error *bad (if not NULL) is the index of the item at
 * fault, or -1 when the list as a whole is. */
int epi_config_override_set_ids(epi_override *o, const char *path, const char *const *items,
                                int n, int *bad, char *err, size_t errlen);
/* scene.overrides[.N.FIELD] = value, from --set or set_text. */
int epi_config_set_override_path(epi_config *cfg, const char *key, const char *value,
                                 const char *src, char *err, size_t errlen);
/* One selector, at least one value, not both X and X_scale.  src prefixes the message. */
int epi_config_check_override(const epi_override *o, int index, const char *src, char *err,
                              size_t errlen);

#endif
