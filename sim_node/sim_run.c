/* sim_run.c - building and stepping a run (see sim_run.h). */
#include "sim_run.h"

#include "energy_bound.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "energy.h"
#include "scene.h"

/* Overrides that name cells the scene does not have are configuration errors (the scene
 * code skips them silently). */
static int check_override_ids(const epi_config *cfg, const epi_mesh *m, char *err,
                              size_t errlen)
{
  for (int i = 0; i < cfg->scene.n_overrides; i++) {
    const epi_override *o = &cfg->scene.overrides[i];
    const char *src = cfg->override_src[i];
    for (int k = 0; o->center <= 0 && k < o->n_ids; k++)
      if (o->ids[k] < 0 || (size_t)o->ids[k] >= m->nc) {
        snprintf(err, errlen, "%s%skey 'scene.overrides.%d.ids': cell %d does not exist, the "
                 "%s scene has cells 0 to %zu", src, *src ? ": " : "", i, o->ids[k],
                 epi_scene_kind_name(cfg->scene.kind), m->nc - 1);
        return EPI_EINVAL;
      }
    if (o->center > 0 && (size_t)o->center > m->nc) {
      snprintf(err, errlen, "%s%skey 'scene.overrides.%d.center': %d cells asked for, the scene "
               "has %zu", src, *src ? ": " : "", i, o->center, m->nc);
      return EPI_EINVAL;
    }
  }
  return EPI_OK;
}

static void set_confinement(sim_run *r)
{
  epi_mc_opts_set_defaults(&r->mc_opts);
  if (r->cfg.scene.kind == EPI_SCENE_EXPANDING_ISLAND && r->cycle < r->cfg.scene.release_cycle) {
    r->mc_opts.confined = 1;
    epi_scene_confinement(&r->cfg.scene, &r->cfg.params, &r->mc_opts.box_x0, &r->mc_opts.box_y0,
                          &r->mc_opts.box_x1, &r->mc_opts.box_y1);
  }
}

sim_run *sim_run_new(const epi_config *cfg, lcm_t *lcm, char *err, size_t errlen)
{
  sim_run *r = calloc(1, sizeof *r);
  if (!r) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  r->cfg = *cfg;
  r->lcm = lcm;
  epi_config_run_id(cfg, r->run_id, sizeof r->run_id);
  if (epi_instance_new(r->instance, sizeof r->instance, err, errlen)) {
    free(r);
    return NULL;
  }
  snprintf(r->chan_state, sizeof r->chan_state, "%sSTATE", cfg->lcm.prefix);
  snprintf(r->chan_params, sizeof r->chan_params, "%sPARAMS", cfg->lcm.prefix);
  return r;
}

sim_run *sim_run_alloc(const epi_config *cfg, lcm_t *lcm, char *err, size_t errlen,
                       int *config_error)
{
  *config_error = 0;
  sim_run *r = sim_run_new(cfg, lcm, err, errlen);
  if (!r) return NULL;

  char msg[512];
  r->mesh = epi_scene_build(&cfg->scene, &cfg->params, msg, sizeof msg);
  if (!r->mesh) {
    snprintf(err, errlen, "scene '%s': %s", epi_scene_kind_name(cfg->scene.kind), msg);
    *config_error = strstr(msg, "out of memory") ? SIM_RUN_OUT_OF_MEMORY : 1;
    goto fail;
  }
  if (check_override_ids(cfg, r->mesh, err, errlen)) {
    *config_error = 1;
    goto fail;
  }
  for (int i = 0; i < cfg->scene.n_overrides; i++)
    r->override_n[i] = epi_scene_override_cells(r->mesh, &cfg->scene.overrides[i],
                                                r->override_cells[i], EPI_MAX_OVERRIDE_IDS);
  size_t ua, ub;
  if (epi_energy_unbounded(r->mesh, &ua, &ub)) {
    snprintf(err, errlen, "params.K = 0 with params.J > 0 (cells %zu and %zu: K %g and %g, J %g "
             "and %g; overrides included) leaves the energy unbounded below in a %s scene: "
             "nothing pays for longer junctions and the tissue grows without end; allowed: "
             "K > 0 on at least one side of every junction, or J = 0 (docs/model.md)", ua, ub,
             r->mesh->cell[ua].K, r->mesh->cell[ub].K, r->mesh->cell[ua].J, r->mesh->cell[ub].J,
             epi_scene_kind_name(cfg->scene.kind));
    *config_error = 1;
    goto fail;
  }
  if (cfg->substrate.enabled) {
    if (epi_substrate_check_params(&cfg->params, cfg->substrate.integrator, msg, sizeof msg)) {
      snprintf(err, errlen, "substrate: %s", msg);
      *config_error = 1;
      goto fail;
    }
    r->sub = epi_substrate_alloc(r->mesh->nc, cfg->params.m);
    if (epi_mesh_basal_alloc(r->mesh) != EPI_OK || !r->sub) {
      snprintf(err, errlen, "out of memory for the basal layer of %zu cells", r->mesh->nc);
      *config_error = SIM_RUN_OUT_OF_MEMORY;
      goto fail;
    }
    epi_mesh_cache_refresh(r->mesh, &cfg->params); /* the spring term is now part of E */
  }
  r->rng = gsl_rng_alloc(epi_rng_kind_type(cfg->run.rng));
  if (!r->rng) {
    snprintf(err, errlen, "out of memory for the generator");
    goto fail;
  }
  gsl_rng_set(r->rng, (unsigned long)cfg->run.seed);
  set_confinement(r);
  return r;

fail:
  sim_run_free(r);
  return NULL;
}

void sim_run_free(sim_run *r)
{
  if (!r) return;
  if (r->rng) gsl_rng_free(r->rng);
  if (r->sub) epi_substrate_free(r->sub);
  if (r->mesh) epi_mesh_free(r->mesh);
  free(r);
}

/* The annealing schedule of the configuration (live keys: read every cycle). */
static epi_anneal run_anneal(const sim_run *r)
{
  epi_anneal a = {r->cfg.run.anneal_cycles, r->cfg.run.anneal_chi, r->cfg.run.anneal_substrate};
  return a;
}

double sim_run_chi(const sim_run *r)
{
  const epi_anneal a = run_anneal(r);
  return epi_anneal_chi(&a, &r->cfg.params, (long)r->cycle);
}

double sim_now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int sim_run_step(sim_run *r, char *err, size_t errlen)
{
  const epi_anneal a = run_anneal(r);
  r->mc_opts.order = r->cfg.run.mc_order; /* live keys: read every cycle */
  r->mc_opts.block_size = (size_t)r->cfg.run.mc_block;
  double t0 = sim_now();
  epi_protocol_mc(r->mesh, &r->cfg.params, &a, (long)r->cycle, &r->mc_opts, r->rng, &r->stats);
  double t1 = sim_now();
  r->seconds_mc += t1 - t0;
  int rc = epi_protocol_basal(r->mesh, r->sub, &r->cfg.params, &a, (long)r->cycle,
                              r->cfg.substrate.integrator, r->rng);
  r->seconds_substrate += sim_now() - t1;
  if (rc) {
    snprintf(err, errlen, "cycle %lld: substrate step failed (code %d)", (long long)r->cycle + 1,
             rc);
    return rc;
  }
  r->cycle++;
  /* displacements update the cached measures incrementally: recompute them on a fixed
   * schedule (part of the trajectory) and keep the largest drift found for the report */
  if (r->cycle % EPI_MESH_RESYNC_EVERY == 0) {
    const double drift = epi_mesh_cache_resync(r->mesh, &r->cfg.params);
    if (drift > r->cache_drift) r->cache_drift = drift;
  }
  /* keep each cell's vertices close in memory (topological moves append new ones) */
  if (r->cycle % EPI_MESH_REORDER_EVERY == 0 && epi_mesh_reorder_vertices(r->mesh) != EPI_OK) {
    snprintf(err, errlen, "cycle %lld: out of memory reordering vertices", (long long)r->cycle);
    return EPI_ENOMEM;
  }
  if (r->mc_opts.confined && r->cycle >= r->cfg.scene.release_cycle) set_confinement(r);
  return EPI_OK;
}

double sim_run_energy(const sim_run *r) { return epi_mesh_energy_cached(r->mesh); }

int sim_run_set(sim_run *r, const char *key, const char *value, char *err, size_t errlen)
{
  epi_config *next = malloc(sizeof *next);
  if (!next) {
    snprintf(err, errlen, "out of memory");
    return EPI_ENOMEM;
  }
  *next = r->cfg;
  char src[EPI_CONFIG_SRC_LEN];
  snprintf(src, sizeof src, "set %s=%s at cycle %lld", key, value, (long long)r->cycle);
  int rc = epi_config_set_text(next, key, value, 1, src, err, errlen);
  if (!rc) rc = epi_config_finalize(next, err, errlen);
  if (!rc && r->sub &&
      epi_substrate_check_params(&next->params, next->substrate.integrator, err, errlen))
    rc = EPI_EINVAL;
  if (rc) {
    free(next);
    return rc;
  }
  /* A new default J or K reaches every cell, with the scene's overrides re-applied on top
   * in their order, to the cells they chose at the start (as epi_scene_apply_overrides);
   * a set that would leave the energy unbounded below is undone and refused. */
  if (next->params.J != r->cfg.params.J || next->params.K != r->cfg.params.K) {
    epi_scene_cells_set_JK(&next->scene, &next->params, r->override_n,
                           (const int(*)[EPI_MAX_OVERRIDE_IDS])r->override_cells, r->mesh);
    size_t ua, ub;
    if (epi_energy_unbounded(r->mesh, &ua, &ub)) {
      snprintf(err, errlen, "key '%s': %s would leave the energy unbounded below (cells %zu and "
               "%zu would both have K = 0 and J > 0 across a junction; allowed: K > 0 on one "
               "side of every junction, or J = 0)", key, value, ua, ub);
      epi_scene_cells_set_JK(&r->cfg.scene, &r->cfg.params, r->override_n,
                             (const int(*)[EPI_MAX_OVERRIDE_IDS])r->override_cells, r->mesh);
      free(next);
      return EPI_EINVAL;
    }
  }
  r->cfg = *next;
  free(next);
  epi_mesh_cache_refresh(r->mesh, &r->cfg.params); /* energies depend on the parameters */
  r->revision++;
  return EPI_OK;
}
