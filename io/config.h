/* config.h - the run configuration: one schema table, YAML in and out, --set overrides.
 *
 * Sections (YAML mappings): scene, params, substrate, run, lcm.  Every scalar key is one row
 * of the schema table (io/config_schema.c): its path ("params.K"), type, place in
 * epi_config, allowed range, whether it may be changed while a run is live, and a one-line
 * help.  The same rows serve YAML loading, --set, the PARAMS message (name/value list) and
 * live `simctl set NAME VALUE` validation.  scene.overrides (a list of maps) is the one key
 * that is not a scalar; --set reaches its fields as scene.overrides.N.FIELD.
 *
 * Defaults: params from epi_params_set_defaults, scene from epi_scene_set_defaults, the
 * rest from the table.  substrate.enabled defaults to "auto": on for island, stripe and
 * expanding_island, off for confluent; epi_config_finalize() resolves it.
 *
 * Usage:  epi_config_init(&c); epi_config_load_file(&c, path, ...);
 *         epi_config_set_arg(&c, "params.K=0.3", ...)...; epi_config_finalize(&c, ...);
 *
 * Errors: functions return EPI_OK (0) or EPI_EINVAL / EPI_ENOMEM (mesh.h) and write one line
 * into err, e.g.
 *   "island.yaml:7:6: key 'params.K': value '-1' out of range, allowed [0, 10]"
 *   "--set params.K=abc: key 'params.K': value 'abc' is not a number"
 * (line and column 1-based).
 */
#ifndef EPI_CONFIG_H
#define EPI_CONFIG_H

#include <stddef.h>
#include <stdio.h>

#include "mc.h"
#include "params.h"
#include "protocol.h"
#include "rng.h"
#include "scene.h"
#include "substrate.h"

#define EPI_CONFIG_MAX_KEYS 48   /* capacity of the per-key source table below */
#define EPI_CONFIG_SRC_LEN 160   /* "file:line:col" or "--set k=v" */
#define EPI_CONFIG_ID_LEN 128
#define EPI_CONFIG_URL_LEN 512
#define EPI_CONFIG_PREFIX_LEN 64

typedef struct {
  epi_scene scene;
  epi_params params;
  struct {
    int enabled; /* 1, 0, or -1 = by scene type (before epi_config_finalize) */
    int contours;
    epi_integrator integrator;
  } substrate;
  struct {
    long cycles;
    long seed;            /* the generator's seed, [0, 2^32 - 1] */
    epi_rng_kind rng;     /* the generator (model/rng.h) */
    long publish_every;   /* STATE every this many cycles (0: only first and last) */
    long params_every;    /* PARAMS republished every this many cycles (0: only at start) */
    double progress_every; /* seconds of wall time between progress lines (0: off) */
    long anneal_cycles;   /* chi falls from anneal_chi to params.chi over these cycles (0: off) */
    epi_mc_order mc_order; /* order of the attempts in a cycle (mc.h) */
    long mc_block;        /* vertices per block of the blocked order */
    double anneal_chi;    /* chi at cycle 0 of an annealed run */
    epi_anneal_substrate anneal_substrate; /* the basal layer during the anneal (protocol.h) */
    long sample_from;     /* first cycle of the sampled window: analysis_node's default
                             --from-cycle (docs/model.md, "Remodelled scenes") */
    char id[EPI_CONFIG_ID_LEN]; /* "" = derived (epi_config_run_id) */
  } run;
  struct {
    char url[EPI_CONFIG_URL_LEN]; /* --lcm-url wins; "" = LCM_DEFAULT_URL, else LCM's default */
    char prefix[EPI_CONFIG_PREFIX_LEN]; /* channel prefix: <prefix>STATE, <prefix>PARAMS, ... */
  } lcm;

  /* Where and in which order each key / override was last set ("" and 0 = default), so
   * that errors between keys name the setting that was made last. */
  char src[EPI_CONFIG_MAX_KEYS][EPI_CONFIG_SRC_LEN];
  unsigned order[EPI_CONFIG_MAX_KEYS];
  char override_src[EPI_MAX_OVERRIDES][EPI_CONFIG_SRC_LEN];
  unsigned nset; /* settings made so far */
} epi_config;

/* ---- the schema -------------------------------------------------------------------------- */

typedef enum {
  EPI_CFG_DOUBLE = 0,
  EPI_CFG_INT,    /* int */
  EPI_CFG_LONG,   /* long */
  EPI_CFG_BOOL,   /* int 0/1; true/false, yes/no, on/off, 1/0 */
  EPI_CFG_TRIBOOL, /* int 1/0/-1: a bool that may also be "auto" */
  EPI_CFG_ENUM,   /* an int-sized enum; names from choice_name(0 .. nchoices-1) */
  EPI_CFG_STRING  /* char[size] */
} epi_config_type;

typedef struct {
  const char *path;     /* "section.key" */
  epi_config_type type;
  size_t offset;        /* of the value in epi_config */
  size_t size;          /* strings: buffer size (the longest value is size-1) */
  double min, max;      /* numeric range */
  int min_open, max_open; /* 1: the bound itself is excluded */
  int nchoices;         /* enums */
  const char *(*choice_name)(int);
  const char *def;      /* default as text, NULL when it comes from the model's set_defaults */
  int live;             /* may be changed in a running simulation */
  const char *help;
  const char *chars;    /* strings: the allowed characters (NULL: any printable) */
} epi_config_key;

/* The table: epi_config_key_at(0 .. epi_config_nkeys()-1), in output order. */
size_t epi_config_nkeys(void);
const epi_config_key *epi_config_key_at(size_t i);
/* Row for a path, or NULL. */
const epi_config_key *epi_config_key_find(const char *path);
/* Index of a row in the table. */
size_t epi_config_key_index(const epi_config_key *k);
/* 1 for keys with a numeric value (double, int, long, bool, tribool, enum as its index). */
int epi_config_key_is_numeric(const epi_config_key *k);
/* The allowed values as text: "[0, 10]", "(0, 10]", "confluent|stripe|...", "true|false". */
void epi_config_key_allowed(const epi_config_key *k, char *buf, size_t len);

/* ---- building a configuration ------------------------------------------------------------ */

/* All defaults. */
void epi_config_init(epi_config *cfg);

/* Load a YAML file / text on top of cfg (keys not given keep their values).  name is used
 * in messages in place of a file name. */
int epi_config_load_file(epi_config *cfg, const char *path, char *err, size_t errlen);
int epi_config_load_string(epi_config *cfg, const char *text, const char *name, char *err,
                           size_t errlen);

/* Set one key from text (the form a --set or a live `set` gives).  key is a table path or
 * scene.overrides.N.FIELD (N = current count appends a new override; FIELD one of center,
 * ids, J, K, J_scale, K_scale; ids as "[1, 2, 3]" or "1,2,3") or scene.overrides with "[]"
 * (clears the list).  live_only: refuse keys that are not live-tunable.  src (may be NULL)
 * records where the value came from.  Messages start with "key '...'"; the caller adds
 * the location. */
int epi_config_set_text(epi_config *cfg, const char *key, const char *value, int live_only,
                        const char *src, char *err, size_t errlen);
/* A --set argument "key=value"; messages start with "--set key=value: ". */
int epi_config_set_arg(epi_config *cfg, const char *arg, char *err, size_t errlen);

/* Resolve the defaults that depend on other keys (substrate.enabled "auto") and check the
 * constraints between keys (Euler stability gamma*dt < 2 and s*dt < 2, override
 * selectors, ...).  Call after loading and --set, and after every live change. */
int epi_config_finalize(epi_config *cfg, char *err, size_t errlen);

/* ---- reading it ---------------------------------------------------------------------- */

/* Numeric value of a key (see epi_config_key_is_numeric); EPI_EINVAL if unknown or not
 * numeric. */
int epi_config_get_number(const epi_config *cfg, const char *key, double *v);
double epi_config_key_number(const epi_config *cfg, const epi_config_key *k);
/* Any key's value as text (the form YAML output uses). */
int epi_config_get_text(const epi_config *cfg, const char *key, char *buf, size_t len);
void epi_config_key_text(const epi_config *cfg, const epi_config_key *k, char *buf, size_t len);

/* The shortest %g form of v that reads back to the same double (how YAML output writes
 * numbers). */
void epi_config_format_double(double v, char *buf, size_t len);

/* Iterate over numeric keys: i = 0; while ((k = epi_config_next_numeric(&i))) ... */
const epi_config_key *epi_config_next_numeric(size_t *i);

/* The run id: run.id, or "<scene>-<seed>-<pid>" when it is empty. */
void epi_config_run_id(const epi_config *cfg, char *buf, size_t len);

/* The effective configuration as YAML (loads back to the same configuration; an empty
 * run.id is left out).  epi_config_to_yaml returns a malloc'ed string or NULL. */
int epi_config_write_yaml(const epi_config *cfg, FILE *f, char *err, size_t errlen);
char *epi_config_to_yaml(const epi_config *cfg, char *err, size_t errlen);

/* Help: every key with its type, allowed values, default, live flag and help line. */
void epi_config_print_help(FILE *f);

#endif
