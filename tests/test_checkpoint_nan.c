/* test_checkpoint_nan.c - issue 9, item 6: NaN does not pass a checkpoint's checks.
 *
 * A checkpoint whose checksum is right but whose content a broken (or malicious) writer
 * produced: a NaN vertex position, a NaN cached area (the tolerance tests of
 * epi_mesh_check were written `diff > tol`, false for NaN, so such a file loaded and the
 * run failed 53 cycles later), an infinite basal centre, a NaN protrusion ray, and (on a
 * periodic scene) a position or a cached centre outside the box, which the displacement's minimum-image
 * shortcut assumes never happens.  Each is refused by epi_checkpoint_read with a message
 * naming it; the untouched ones load.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint.h"
#include "config.h"
#include "testlib.h"

int main(void)
{
  char T[] = "/tmp/test_checkpoint_nan.XXXXXX";
  if (!mkdtemp(T)) return 1;
  char err[1024], path[300];
  snprintf(path, sizeof path, "%s/c.ckpt", T);
  epi_config cfg;
  epi_config_init(&cfg);
  CHECK(epi_config_load_string(&cfg, "scene: {type: island, radius: 3}\nsubstrate: {enabled: true}\n",
                               "t.yaml", err, sizeof err) == 0, "config: %s", err);
  CHECK(epi_config_finalize(&cfg, err, sizeof err) == 0, "finalize: %s", err);
  epi_config per; /* a periodic scene, with the same substrate */
  epi_config_init(&per);
  CHECK(epi_config_load_string(&per, "scene: {type: confluent, nx: 4, ny: 4}\nsubstrate: {enabled: true}\n",
                               "p.yaml", err, sizeof err) == 0, "config: %s", err);
  CHECK(epi_config_finalize(&per, err, sizeof err) == 0, "finalize: %s", err);
  static const struct {
    const char *what, *reason;
  } cases[] = {{"nothing", NULL},
               {"vertex 4 x = NaN", "not finite"},
               {"vertex 7 y = inf", "not finite"},
               {"cell 2 area = NaN", "cached area"},
               {"basal centre 1 = inf", "basal centre of cell 1"},
               {"ray 5 = NaN", "protrusion ray 5"},
               {"periodic: nothing", NULL},
               {"periodic: vertex 3 x = box + 1", "vertex 3 at"},
               {"periodic: vertex 5 y = -0.5", "outside the periodic box"},
               {"periodic: cell 2 centre x = -1", "cell 2: cached centre"}};
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
    const epi_config *c = i >= 6 ? &per : &cfg;
    epi_mesh *m = epi_scene_build(&c->scene, &c->params, err, sizeof err);
    if (!CHECK(m != NULL, "scene: %s", err)) return testlib_summary();
    epi_mesh_basal_alloc(m);
    epi_substrate *sub = epi_substrate_alloc(m->nc, c->params.m);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    switch (i) {
    case 1: m->vxy[2 * 4] = NAN; break;
    case 2: m->vxy[2 * 7 + 1] = INFINITY; break;
    case 3: m->cell[2].area = NAN; break;
    case 4: m->bx[1] = INFINITY; break;
    case 5: epi_substrate_rays_mut(sub)[5] = NAN; break;
    case 7: m->vxy[2 * 3] = m->box.lx + 1.0; break;
    case 8: m->vxy[2 * 5 + 1] = -0.5; break;
    case 9: m->cell[2].ax = -1.0; break;
    }
    epi_checkpoint ck;
    memset(&ck, 0, sizeof ck);
    ck.config_yaml = epi_config_to_yaml(c, err, sizeof err);
    snprintf(ck.run_id, sizeof ck.run_id, "nan");
    epi_mc_opts_set_defaults(&ck.mc_opts);
    ck.mesh = m;
    ck.sub = sub;
    ck.rng = rng;
    CHECK(epi_checkpoint_write(path, &ck, NULL, err, sizeof err) == 0, "write: %s", err);
    epi_checkpoint rd;
    int rc = epi_checkpoint_read(path, &rd, err, sizeof err);
    if (!cases[i].reason) {
      CHECK(rc == 0, "%s: loads (%s)", cases[i].what, rc ? err : "ok");
      if (!rc) epi_checkpoint_release(&rd);
    } else {
      CHECK(rc != 0, "%s: refused", cases[i].what);
      CHECK_STR(err, cases[i].reason, "%s: the reason", cases[i].what);
    }
    free(ck.config_yaml);
    gsl_rng_free(rng);
    epi_substrate_free(sub);
    epi_mesh_free(m);
  }
  remove(path);
  testlib_scratch_done(T);
  return testlib_summary();
}
