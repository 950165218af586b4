/* mem_estimate.c - the memory a run will need (see mem_estimate.h). */
#include "mem_estimate.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

double epi_mem_estimate(const epi_config *cfg, double *cells)
{
  const epi_scene *s = &cfg->scene;
  double nc;
  switch (s->kind) {
  case EPI_SCENE_CONFLUENT: nc = (double)s->nx * s->ny; break;
  case EPI_SCENE_STRIPE: nc = (double)s->nx * s->width; break;
  case EPI_SCENE_EXPANDING_ISLAND: nc = (double)s->nx * s->nx; break;
  default: nc = M_PI * (s->radius + 0.5) * (s->radius + 0.5); break; /* lattice cells in a disc */
  }
  double per = 580.0;
  if (cfg->substrate.enabled) {
    per += 100.0 + 16.5 * cfg->params.m;
    if (cfg->substrate.contours) per += 8.0 * cfg->params.m;
  }
  if (cells) *cells = nc;
  return 4e6 + nc * per;
}

double epi_mem_available(void)
{
  FILE *f = fopen("/proc/meminfo", "r");
  if (!f) return -1;
  char line[256];
  double kb = -1;
  while (fgets(line, sizeof line, f))
    if (sscanf(line, "MemAvailable: %lf kB", &kb) == 1) break;
  fclose(f);
  return kb >= 0 ? kb * 1024.0 : -1;
}

static const char *size_keys(const epi_config *cfg)
{
  switch (cfg->scene.kind) {
  case EPI_SCENE_CONFLUENT: return "scene.nx, scene.ny";
  case EPI_SCENE_STRIPE: return "scene.nx, scene.width";
  case EPI_SCENE_EXPANDING_ISLAND: return "scene.nx";
  default: return "scene.radius";
  }
}

int epi_mem_check(const epi_config *cfg, char *err, size_t errlen)
{
  double cells, need = epi_mem_estimate(cfg, &cells), have = epi_mem_available();
  if (have < 0 || need <= have) return 0;
  snprintf(err, errlen, "this %s scene of about %.3g cells needs an estimated %.3g GB, and the "
           "machine has %.3g GB available (MemAvailable in /proc/meminfo); make it smaller with "
           "%s%s", epi_scene_kind_name(cfg->scene.kind), cells, need / 1e9, have / 1e9,
           size_keys(cfg),
           cfg->substrate.enabled ? (cfg->substrate.contours
                                         ? ", or lower params.m, or set substrate.contours = false"
                                         : ", or lower params.m")
                                  : "");
  return EPI_EINVAL;
}
