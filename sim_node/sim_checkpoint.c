/* sim_checkpoint.c - a run to and from a checkpoint (see sim_checkpoint.h). */
#include "sim_checkpoint.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ck describes r (pointers borrowed from r; config_yaml malloc'ed). */
static int fill(const sim_run *r, epi_checkpoint *ck, const char *what, char *err, size_t errlen)
{
  memset(ck, 0, sizeof *ck);
  char msg[512];
  ck->config_yaml = epi_config_to_yaml(&r->cfg, msg, sizeof msg);
  if (!ck->config_yaml) {
    snprintf(err, errlen, "%s: cannot write the configuration: %s", what, msg);
    return EPI_ENOMEM;
  }
  snprintf(ck->run_id, sizeof ck->run_id, "%s", r->run_id);
  ck->cycle = r->cycle;
  ck->revision = r->revision;
  ck->seq_state = r->seq_state;
  ck->seq_params = r->seq_params;
  ck->stats = r->stats;
  ck->mc_opts = r->mc_opts;
  ck->n_overrides = r->cfg.scene.n_overrides;
  memcpy(ck->override_n, r->override_n, sizeof ck->override_n);
  memcpy(ck->override_cells, r->override_cells, sizeof ck->override_cells);
  ck->mesh = r->mesh;
  ck->sub = r->sub;
  ck->rng = r->rng;
  return EPI_OK;
}

int sim_run_checkpoint(const sim_run *r, const char *path, size_t *bytes, char *err,
                       size_t errlen)
{
  epi_checkpoint ck;
  int rc = fill(r, &ck, path, err, errlen);
  if (rc) return rc;
  rc = epi_checkpoint_write(path, &ck, bytes, err, errlen);
  free(ck.config_yaml);
  return rc;
}

int sim_run_checkpoint_at(const sim_run *r, int dirfd, const char *dir, const char *name,
                          int flags, size_t *bytes, char *err, size_t errlen)
{
  epi_checkpoint ck;
  int rc = fill(r, &ck, name, err, errlen);
  if (rc) return rc;
  rc = epi_checkpoint_write_at(dirfd, dir, name, flags, &ck, bytes, err, errlen);
  free(ck.config_yaml);
  return rc;
}

/* Keys a resume may change without touching the model: where the run talks and its name. */
static int transport_key(const char *key)
{
  return !strcmp(key, "lcm.url") || !strcmp(key, "lcm.prefix") || !strcmp(key, "run.id");
}

int sim_resume_load(const char *path, const epi_cli_sets *sets, const char *cycles,
                    epi_checkpoint *ck, epi_config *cfg, epi_cli_sets *live, char *err,
                    size_t errlen)
{
  char msg[1024], name[600];
  epi_cli_sets_init(live);
  if (epi_checkpoint_read(path, ck, err, errlen)) return 2;
  epi_config_init(cfg);
  snprintf(name, sizeof name, "%s (stored configuration)", path);
  if (epi_config_load_string(cfg, ck->config_yaml, name, err, errlen)) return 2;
  if (epi_config_set_text(cfg, "run.id", ck->run_id, 0, "checkpoint", msg, sizeof msg)) {
    snprintf(err, errlen, "%s: stored run id: %s", path, msg);
    return 2;
  }
  for (int i = 0; i < sets->n; i++) {
    const char *arg = sets->arg[i], *eq = strchr(arg, '=');
    char key[128];
    size_t kl = eq ? (size_t)(eq - arg) : 0;
    if (!eq || kl == 0 || kl >= sizeof key) {
      snprintf(err, errlen, "--set %s: expected section.key=value", arg);
      return 2;
    }
    memcpy(key, arg, kl);
    key[kl] = 0;
    if (transport_key(key)) {
      if (epi_config_set_arg(cfg, arg, err, errlen)) return 2;
      continue;
    }
    const epi_config_key *k = epi_config_key_find(key);
    if (!k || !k->live) {
      snprintf(err, errlen, "--set %s: with --resume only live-tunable keys (see --help-config) "
               "and lcm.url, lcm.prefix, run.id may change; %s is fixed by the checkpoint",
               arg, key);
      return 2;
    }
    if (epi_cli_sets_add(live, arg)) return snprintf(err, errlen, "out of memory"), 2;
  }
  if (cycles) {
    char src[EPI_CONFIG_SRC_LEN];
    snprintf(src, sizeof src, "--cycles %s", cycles);
    if (epi_config_set_text(cfg, "run.cycles", cycles, 0, src, msg, sizeof msg)) {
      snprintf(err, errlen, "%s: %s", src, msg);
      return 2;
    }
  }
  return epi_config_finalize(cfg, err, errlen) ? 2 : 0;
}

sim_run *sim_run_from_checkpoint(epi_checkpoint *ck, const epi_config *cfg, lcm_t *lcm,
                                 char *err, size_t errlen)
{
  if (!cfg->substrate.enabled != !ck->sub ||
      (ck->sub && epi_substrate_m(ck->sub) != cfg->params.m)) {
    snprintf(err, errlen, "checkpoint: the stored basal layer (%s) does not match the stored "
             "configuration (substrate.enabled %d, params.m %d)",
             ck->sub ? "present" : "absent", cfg->substrate.enabled, cfg->params.m);
    return NULL;
  }
  if (ck->n_overrides != cfg->scene.n_overrides) {
    snprintf(err, errlen, "checkpoint: %d override cell lists stored, the configuration has %d "
             "overrides", ck->n_overrides, cfg->scene.n_overrides);
    return NULL;
  }
  /* The stored generator goes on; the configuration says which it is (a checkpoint written
   * before run.rng existed holds an mt19937 and a configuration without the key). */
  const int rng = epi_rng_kind_of(ck->rng);
  if (rng < 0) {
    snprintf(err, errlen, "checkpoint: generator '%s' is not one a run uses (run.rng: taus2 or "
             "mt19937)", gsl_rng_name(ck->rng));
    return NULL;
  }
  sim_run *r = sim_run_new(cfg, lcm, err, errlen);
  if (!r) return NULL;
  r->cfg.run.rng = (epi_rng_kind)rng;
  r->mesh = ck->mesh;
  r->sub = ck->sub;
  r->rng = ck->rng;
  ck->mesh = NULL;
  ck->sub = NULL;
  ck->rng = NULL;
  r->mc_opts = ck->mc_opts;
  r->stats = ck->stats;
  r->cycle = ck->cycle;
  r->revision = ck->revision;
  r->seq_state = ck->seq_state;
  r->seq_state_first = ck->seq_state;
  r->seq_params = ck->seq_params;
  memcpy(r->override_n, ck->override_n, sizeof r->override_n);
  memcpy(r->override_cells, ck->override_cells, sizeof r->override_cells);
  if (r->sub) {
    /* The tractions are a function of the rays and h0 (stage 3 of the step), recomputed
     * before every use; the stored ones only differ if h0 was changed live after the last
     * step, and then only the first published state shows it. */
    epi_substrate_traction(r->sub, r->cfg.params.h0);
    const double *fx = epi_substrate_traction_x(r->sub), *fy = epi_substrate_traction_y(r->sub);
    size_t diff = 0;
    for (size_t c = 0; c < r->mesh->nc; c++)
      diff += fx[c] != ck->traction_x[c] || fy[c] != ck->traction_y[c];
    if (diff)
      fprintf(stderr, "sim_node: note: %zu stored tractions differ from those of the stored rays "
              "with params.h0 = %g (h0 changed after the last step); the next step recomputes "
              "them\n", diff, r->cfg.params.h0);
  }
  return r;
}

int sim_resume_apply_live(sim_run *r, const epi_cli_sets *live, char *err, size_t errlen)
{
  for (int i = 0; i < live->n; i++) {
    const char *arg = live->arg[i], *eq = strchr(arg, '=');
    char key[128], msg[1024];
    snprintf(key, sizeof key, "%.*s", (int)(eq - arg), arg);
    if (sim_run_set(r, key, eq + 1, msg, sizeof msg)) {
      snprintf(err, errlen, "--set %s: %s", arg, msg);
      return 2;
    }
  }
  return 0;
}
