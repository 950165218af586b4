/* config_schema.c - the one table of configuration keys (see config.h).
 *
 * Ranges: the physical parameters are non-negative and bounded by values far outside any
 * sensible use (so that a typo like K: 45 is caught); quantities that are divided by or
 * that set a scale (a0, zeta, dt, dr, chi) must be > 0 (gamma = 0 is "no relaxation").
 * params.m >= 3 so that a contour is a polygon.  nx, ny >= 3 because a periodic direction
 * needs three cells to keep the minimum image unambiguous.
 */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "config.h"

_Static_assert(sizeof(epi_scene_kind) == sizeof(int), "enums are stored as int");
_Static_assert(sizeof(epi_integrator) == sizeof(int), "enums are stored as int");
_Static_assert(sizeof(epi_mc_order) == sizeof(int), "enums are stored as int");
_Static_assert(sizeof(epi_anneal_substrate) == sizeof(int), "enums are stored as int");
_Static_assert(sizeof(epi_rng_kind) == sizeof(int), "enums are stored as int");

static const char *scene_kind_choice(int k) { return epi_scene_kind_name((epi_scene_kind)k); }
static const char *integrator_choice(int k) { return epi_integrator_name((epi_integrator)k); }
static const char *mc_order_choice(int k) { return epi_mc_order_name((epi_mc_order)k); }
static const char *rng_choice(int k) { return epi_rng_kind_name((epi_rng_kind)k); }
static const char *anneal_substrate_choice(int k)
{
  return epi_anneal_substrate_name((epi_anneal_substrate)k);
}

#define OFF(field) offsetof(epi_config, field)
#define BIG 1e15 /* "no upper limit" for counts of cycles */

/* path, type, offset, size, min, max, min_open, max_open, nchoices, choice_name, default,
 * live, help */
#define D(path, field, lo, hi, lo_open, live, help) \
  { path, EPI_CFG_DOUBLE, OFF(field), 0, lo, hi, lo_open, 0, 0, NULL, NULL, live, help, NULL }
#define I(path, field, lo, hi, def, live, help) \
  { path, EPI_CFG_INT, OFF(field), 0, lo, hi, 0, 0, 0, NULL, def, live, help, NULL }
#define L(path, field, lo, hi, def, live, help) \
  { path, EPI_CFG_LONG, OFF(field), 0, lo, hi, 0, 0, 0, NULL, def, live, help, NULL }

/* A row params.<name> from an energy term's parameter list (model/terms/) */
#define TERM_KEY(name, scope, def, lo, hi, lo_open, live, help) \
  D("params." #name, params.name, lo, hi, lo_open, live, help),

static const epi_config_key keys[] = {
    /* scene: the initial tissue; fixed for a run */
    {"scene.type", EPI_CFG_ENUM, OFF(scene.kind), 0, 0, 0, 0, 0, 4, scene_kind_choice, NULL, 0,
     "initial tissue: confluent (periodic), stripe, island, expanding_island", NULL},
    I("scene.nx", scene.nx, 3, 10000, NULL, 0,
      "confluent: cells along x; stripe: cells along x; expanding_island: square side"),
    I("scene.ny", scene.ny, 3, 10000, NULL, 0, "confluent: cells along y"),
    D("scene.zeta", scene.zeta, 0, 10, 1, 0, "confluence a_bar / a0 (Eq. 16)"),
    I("scene.width", scene.width, 1, 10000, NULL, 0, "stripe: rows"),
    I("scene.radius", scene.radius, 1, 10000, NULL, 0, "island: radius in rows"),
    L("scene.release_cycle", scene.release_cycle, 0, BIG, NULL, 0,
      "expanding_island: cycle at which the confinement is removed"),

    /* params: MODEL.md's table (defaults from epi_params_set_defaults) */
    /* the energy terms' parameters, declared by the terms (model/terms/registry.h): the
     * apical terms', then chi and dr, then the coupling terms' */
    EPI_TERMS_APICAL_PARAMS(TERM_KEY)
    D("params.chi", params.chi, 0, 10, 1, 1, "Metropolis noise (temperature)"),
    D("params.dr", params.dr, 0, 10, 1, 1, "largest vertex displacement and new junction"),
    EPI_TERMS_COUPLING_PARAMS(TERM_KEY)
    D("params.gamma", params.gamma, 0, 100, 0, 1, "protrusion regrowth rate (Eq. 3)"),
    D("params.rho", params.rho, 0, 10, 0, 1, "protrusion noise intensity (Eq. 3, 4)"),
    D("params.h0", params.h0, 0, 10, 0, 1, "cell-substrate adhesion / motility (Eq. 5)"),
    D("params.A1", params.A1, 0, 10, 0, 1, "target protrusion length (Eq. 3)"),
    D("params.dt", params.dt, 0, 100, 1, 1, "basal time step per MC cycle"),
    I("params.m", params.m, 3, 1024, NULL, 0, "rays per protrusion contour"),

    /* substrate: the basal layer */
    {"substrate.enabled", EPI_CFG_TRIBOOL, OFF(substrate.enabled), 0, 0, 1, 0, 0, 0, NULL,
     "auto", 0, "simulate the basal layer (auto: on unless scene.type is confluent)", NULL},
    {"substrate.contours", EPI_CFG_BOOL, OFF(substrate.contours), 0, 0, 1, 0, 0, 0, NULL,
     "false", 1, "publish the protrusion contours in STATE", NULL},
    {"substrate.integrator", EPI_CFG_ENUM, OFF(substrate.integrator), 0, 0, 0, 0, 0, 2,
     integrator_choice, "exact", 1, "basal update: exact (OU / exponential) or euler", NULL},

    /* run */
    L("run.cycles", run.cycles, 0, BIG, "1000", 1, "MC cycles to run"),
    L("run.seed", run.seed, 0, 4294967295.0, "1", 0, "seed of the generator (run.rng)"),
    {"run.rng", EPI_CFG_ENUM, OFF(run.rng), 0, 0, 0, 0, 0, EPI_RNG_NKINDS, rng_choice, "taus2", 0,
     "the random number generator: taus2 (GSL's gsl_rng_taus2, the default) or mt19937 (the "
     "generator of runs before 2026-12-15; docs/numerics.md)", NULL},
    L("run.publish_every", run.publish_every, 0, BIG, "10", 1,
      "STATE every this many cycles (0: only the first and the last)"),
    L("run.params_every", run.params_every, 0, BIG, "100", 1,
      "PARAMS republished every this many cycles (0: only at start and on changes)"),
    L("run.anneal_cycles", run.anneal_cycles, 0, BIG, "0", 1,
      "anneal: chi falls geometrically from run.anneal_chi to params.chi over this many cycles "
      "from cycle 0 (0: no annealing)"),
    {"run.anneal_chi", EPI_CFG_DOUBLE, OFF(run.anneal_chi), 0, 0, 10, 1, 0, 0, NULL, "0.07", 1,
     "anneal: chi at cycle 0 (used when run.anneal_cycles > 0)", NULL},
    {"run.anneal_substrate", EPI_CFG_ENUM, OFF(run.anneal_substrate), 0, 0, 0, 0, 0, 2,
     anneal_substrate_choice, "wait", 1, "the basal layer during the anneal: wait (basal "
     "centres follow the apical ones, no protrusions; it starts when the anneal ends) or run "
     "(docs/model.md)", NULL},
    L("run.sample_from", run.sample_from, 0, BIG, "0", 1,
      "first cycle of the sampled window, after the anneal and the basal layer's burn-in "
      "(analysis_node's default --from-cycle, read from PARAMS)"),
    {"run.mc_order", EPI_CFG_ENUM, OFF(run.mc_order), 0, 0, 0, 0, 0, 2, mc_order_choice,
     "uniform", 1, "order of a cycle's attempts: uniform (MODEL.md: every vertex drawn from the "
     "whole tissue) or blocked (random blocks of run.mc_block vertex ids, for large tissues: "
     "same equilibrium, docs/model.md)", NULL},
    L("run.mc_block", run.mc_block, 1, 1e9, "4096", 1,
      "blocked order: vertices per block (about 2 per cell)"),
    {"run.progress_every", EPI_CFG_DOUBLE, OFF(run.progress_every), 0, 0, 1e6, 0, 0, 0, NULL,
     "5", 1, "seconds of wall time between progress lines on stderr (0: none)", NULL},
    {"run.id", EPI_CFG_STRING, OFF(run.id), EPI_CONFIG_ID_LEN, 0, 0, 0, 0, 0, NULL, "", 0,
     "run id carried by every message (empty: <scene>-<seed>-<pid>)",
     "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.:+-"},

    /* lcm */
    {"lcm.url", EPI_CFG_STRING, OFF(lcm.url), EPI_CONFIG_URL_LEN, 0, 0, 0, 0, 0, NULL, "", 0,
     "LCM URL (--lcm-url overrides it; empty: LCM_DEFAULT_URL, else LCM's default)", NULL},
    {"lcm.prefix", EPI_CFG_STRING, OFF(lcm.prefix), EPI_CONFIG_PREFIX_LEN, 0, 0, 0, 0, 0, NULL,
     "EPI_", 0, "channel prefix: <prefix>STATE, <prefix>PARAMS, <prefix>CONTROL, ...",
     "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-/"},
};

#define NKEYS (sizeof keys / sizeof keys[0])
_Static_assert(NKEYS <= EPI_CONFIG_MAX_KEYS, "raise EPI_CONFIG_MAX_KEYS");

size_t epi_config_nkeys(void) { return NKEYS; }

const epi_config_key *epi_config_key_at(size_t i) { return i < NKEYS ? &keys[i] : NULL; }

const epi_config_key *epi_config_key_find(const char *path)
{
  for (size_t i = 0; i < NKEYS; i++)
    if (strcmp(keys[i].path, path) == 0) return &keys[i];
  return NULL;
}

size_t epi_config_key_index(const epi_config_key *k) { return (size_t)(k - keys); }

int epi_config_key_is_numeric(const epi_config_key *k) { return k->type != EPI_CFG_STRING; }

const epi_config_key *epi_config_next_numeric(size_t *i)
{
  while (*i < NKEYS) {
    const epi_config_key *k = &keys[(*i)++];
    if (epi_config_key_is_numeric(k)) return k;
  }
  return NULL;
}

/* %g of a bound, with "1e+15" shown as such (it means "no practical limit"). */
static void fmt_bound(char *buf, size_t len, double v) { snprintf(buf, len, "%.10g", v); }

void epi_config_key_allowed(const epi_config_key *k, char *buf, size_t len)
{
  char lo[32], hi[32];
  size_t used = 0;
  switch (k->type) {
  case EPI_CFG_BOOL:
    snprintf(buf, len, "true|false");
    return;
  case EPI_CFG_TRIBOOL:
    snprintf(buf, len, "true|false|auto");
    return;
  case EPI_CFG_ENUM:
    buf[0] = 0;
    for (int c = 0; c < k->nchoices && used < len; c++)
      used += (size_t)snprintf(buf + used, len - used, "%s%s", c ? "|" : "", k->choice_name(c));
    return;
  case EPI_CFG_STRING:
    snprintf(buf, len, "text of at most %zu characters", k->size - 1);
    return;
  default:
    fmt_bound(lo, sizeof lo, k->min);
    fmt_bound(hi, sizeof hi, k->max);
    snprintf(buf, len, "%s%s, %s%s%s", k->min_open ? "(" : "[", lo, hi, k->max_open ? ")" : "]",
             (k->type == EPI_CFG_INT || k->type == EPI_CFG_LONG) ? " (integer)" : "");
  }
}

void epi_config_print_help(FILE *f)
{
  epi_config def;
  epi_config_init(&def);
  fprintf(f, "%-22s %-8s %-5s %-14s %s\n", "key", "type", "live", "default", "allowed / help");
  for (size_t i = 0; i < NKEYS; i++) {
    const epi_config_key *k = &keys[i];
    static const char *tn[] = {"number", "integer", "integer", "bool", "bool", "choice", "text"};
    char allowed[160], dv[64];
    epi_config_key_allowed(k, allowed, sizeof allowed);
    epi_config_key_text(&def, k, dv, sizeof dv);
    fprintf(f, "%-22s %-8s %-5s %-14s %s\n%-52s %s\n", k->path, tn[k->type],
            k->live ? "yes" : "no", dv[0] ? dv : "\"\"", allowed, "", k->help);
  }
  fprintf(f, "%-22s %-8s %-5s %-14s %s\n", "scene.overrides", "list", "no", "[]",
          "per-cell overrides: [{center: N | ids: [..], J, K, J_scale, K_scale}, ...]");
}
