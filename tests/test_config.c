/* test_config.c - the configuration: defaults, the shipped files, every promised error
 * message (with file:line:column), --set, live-only refusals, the YAML round trip. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "config.h"
#include "testlib.h"

/* ---- defaults ---------------------------------------------------------------------- */

static void test_defaults(void)
{
  epi_config c;
  epi_params p;
  epi_config_init(&c);
  epi_params_set_defaults(&p);
  double v;
  CHECK(epi_config_get_number(&c, "params.K", &v) == 0 && v == p.K, "params.K default");
  CHECK(epi_config_get_number(&c, "params.J", &v) == 0 && v == p.J, "params.J default");
  CHECK(epi_config_get_number(&c, "params.chi", &v) == 0 && v == p.chi, "params.chi default");
  CHECK(epi_config_get_number(&c, "params.m", &v) == 0 && v == p.m, "params.m default");
  CHECK(epi_config_get_number(&c, "lcm.prefix", &v) != 0, "a string key is not numeric");
  CHECK(epi_config_get_number(&c, "params.nope", &v) != 0, "unknown key has no number");
  CHECK_EQ_INT(c.substrate.enabled, -1, "substrate.enabled is auto before finalize");
  CHECK_EQ_INT(c.substrate.integrator, EPI_INTEGRATOR_EXACT, "integrator default exact");
  CHECK(!strcmp(c.lcm.prefix, "EPI_"), "lcm.prefix default EPI_");
  CHECK(c.run.publish_every > 0 && c.run.cycles > 0, "run defaults set");

  /* every param row is within its own range at the default (the table and
   * epi_params_set_defaults agree) */
  for (size_t i = 0; i < epi_config_nkeys(); i++) {
    const epi_config_key *k = epi_config_key_at(i);
    char text[600], err[512];
    epi_config_key_text(&c, k, text, sizeof text);
    epi_config tmp = c;
    CHECK(epi_config_set_text(&tmp, k->path, text, 0, NULL, err, sizeof err) == 0,
          "default of %s ('%s') is accepted by its own row: %s", k->path, text, err);
  }

  /* auto substrate: on for island/stripe/expanding, off for confluent */
  const char *kinds[] = {"confluent", "stripe", "island", "expanding_island"};
  for (int i = 0; i < 4; i++) {
    epi_config t;
    char err[512];
    epi_config_init(&t);
    CHECK(epi_config_set_text(&t, "scene.type", kinds[i], 0, NULL, err, sizeof err) == 0, "%s",
          err);
    CHECK(epi_config_finalize(&t, err, sizeof err) == 0, "finalize %s: %s", kinds[i], err);
    CHECK_EQ_INT(t.substrate.enabled, i != 0, "substrate auto for %s", kinds[i]);
  }
  /* an explicit choice wins */
  epi_config t;
  char err[512];
  epi_config_init(&t);
  epi_config_set_text(&t, "scene.type", "confluent", 0, NULL, err, sizeof err);
  CHECK(epi_config_set_text(&t, "substrate.enabled", "on", 0, NULL, err, sizeof err) == 0, "on");
  epi_config_finalize(&t, err, sizeof err);
  CHECK_EQ_INT(t.substrate.enabled, 1, "explicit substrate.enabled wins over auto");
}

/* ---- shipped configuration files ------------------------------------------------------ */

static void test_shipped_files(void)
{
  const char *src = getenv("EPI_SOURCE_DIR");
  if (!CHECK(src != NULL, "EPI_SOURCE_DIR is set (ctest sets it)")) return;
  const char *files[] = {"confluent", "island", "stripe", "expanding_island",
                         "island_hypercontractile"};
  const epi_scene_kind kinds[] = {EPI_SCENE_CONFLUENT, EPI_SCENE_ISLAND, EPI_SCENE_STRIPE,
                                  EPI_SCENE_EXPANDING_ISLAND, EPI_SCENE_ISLAND};
  for (int i = 0; i < 5; i++) {
    char path[1024], err[1024];
    snprintf(path, sizeof path, "%s/config/%s.yaml", src, files[i]);
    epi_config c;
    epi_config_init(&c);
    int ok = CHECK(epi_config_load_file(&c, path, err, sizeof err) == 0, "load %s: %s", path,
                   err);
    ok = ok && CHECK(epi_config_finalize(&c, err, sizeof err) == 0, "finalize %s: %s", path,
                     err);
    if (!ok) continue;
    CHECK_EQ_INT(c.scene.kind, kinds[i], "%s: scene.type", files[i]);
    CHECK_EQ_INT(c.substrate.enabled, kinds[i] != EPI_SCENE_CONFLUENT, "%s: substrate",
                 files[i]);
    if (!strcmp(files[i], "island_hypercontractile")) {
      if (CHECK_EQ_INT(c.scene.n_overrides, 1, "one override")) {
        const epi_override *o = &c.scene.overrides[0];
        CHECK(o->center == 4 && o->has_K_scale && o->K_scale == 1.2 && !o->has_K && !o->has_J &&
                  !o->has_J_scale,
              "four central cells with K_scale 1.2");
      }
    } else {
      CHECK_EQ_INT(c.scene.n_overrides, 0, "%s: no overrides", files[i]);
    }
  }
}

/* ---- error messages ------------------------------------------------------------------ */

typedef struct {
  const char *yaml;
  const char *want[4]; /* substrings the message must contain */
} bad_case;

static const bad_case bad_yaml[] = {
    /* out of range, with the key, the value and the allowed range */
    {"params:\n  K: -1\n", {"t.yaml:2:6: ", "key 'params.K'", "value '-1' out of range",
                            "allowed [0, 10]"}},
    {"scene:\n  zeta: 0\n", {"t.yaml:2:9: ", "key 'scene.zeta'", "out of range", "(0, 10]"}},
    {"params:\n  m: 2\n", {"t.yaml:2:6: ", "key 'params.m'", "allowed [3, 1024]"}},
    {"params:\n  dt: 0\n", {"t.yaml:2:7: ", "key 'params.dt'", "(0, 100]"}},
    {"params:\n  dt: -0.5\n", {"t.yaml:2:7: ", "params.dt", "out of range"}},
    {"scene:\n  type: confluent\n  nx: 2\n", {"t.yaml:3:7: ", "key 'scene.nx'", "[3, 10000]"}},
    {"run:\n  seed: -3\n", {"t.yaml:2:9: ", "run.seed", "[0, 4294967295]"}},
    {"run:\n  seed: 4294967296\n", {"t.yaml:2:9: ", "run.seed", "out of range"}},
    {"params:\n    chi: 0\n", {"t.yaml:2:10: ", "params.chi", "(0, 10]"}},
    /* wrong types */
    {"params:\n  K: abc\n", {"t.yaml:2:6: ", "key 'params.K'", "value 'abc' is not a number"}},
    {"params:\n  K: [1, 2]\n", {"t.yaml:2:6: ", "key 'params.K'", "expected a number, got a list"}},
    {"params:\n  K: {a: 1}\n", {"t.yaml:2:6: ", "expected a number, got a mapping"}},
    {"params:\n  K:\n", {"t.yaml:2:", "key 'params.K'", "no value given"}},
    {"params:\n  K: '0.3'\n", {"t.yaml:2:6: ", "params.K", "quoted"}},
    {"params:\n  m: 4.5\n", {"t.yaml:2:6: ", "key 'params.m'", "not an integer"}},
    {"params:\n  K: nan\n", {"t.yaml:2:6: ", "not a number"}},
    {"params:\n  K: .inf\n", {"t.yaml:2:6: ", "not a number"}},
    {"params:\n  K: 0x10\n", {"t.yaml:2:6: ", "not a number"}},
    {"run:\n  cycles: 1e3x\n", {"t.yaml:2:11: ", "run.cycles", "not a number"}},
    {"substrate:\n  enabled: maybe\n",
     {"t.yaml:2:12: ", "key 'substrate.enabled'", "not a boolean", "true|false|auto"}},
    {"substrate:\n  contours: auto\n", {"t.yaml:2:13: ", "substrate.contours", "true|false"}},
    {"substrate:\n  integrator: rk4\n",
     {"t.yaml:2:15: ", "key 'substrate.integrator'", "'rk4' is not one of", "euler|exact"}},
    {"scene:\n  type: hexagon\n",
     {"t.yaml:2:9: ", "scene.type", "confluent|stripe|island|expanding_island"}},
    {"lcm:\n  prefix: [EPI_]\n", {"t.yaml:2:11: ", "lcm.prefix", "expected text, got a list"}},
    {"lcm:\n  prefix: 'EPI STATE'\n", {"t.yaml:2:11: ", "lcm.prefix", "character ' ' at 4"}},
    {"run:\n  id: \"a\\tb\"\n", {"t.yaml:2:7: ", "run.id", "character"}},
    {"params: 3\n", {"t.yaml:1:9: ", "section 'params'", "expected a mapping of keys"}},
    {"- a\n- b\n", {"t.yaml:1:1: ", "expected a mapping of sections"}},
    /* unknown keys and sections, with what is known */
    {"params:\n  Kx: 1\n", {"t.yaml:2:3: ", "unknown key 'params.Kx'", "known in params:", "lambda"}},
    {"scene:\n  radius: 3\n  colour: red\n",
     {"t.yaml:3:3: ", "unknown key 'scene.colour'", "overrides"}},
    {"parms:\n  K: 1\n", {"t.yaml:1:1: ", "unknown section 'parms'", "known sections:", "substrate"}},
    /* repeated keys (libyaml would keep both silently) */
    {"params:\n  K: 1\n  J: 0.1\n  K: 2\n", {"t.yaml:4:3: ", "'params.K' given twice",
                                             "first at line 2"}},
    {"run:\n  seed: 1\nrun:\n  seed: 2\n", {"t.yaml:3:1: ", "section 'run' given twice"}},
    /* YAML syntax errors, located */
    {"params:\n  K: [1, 2\n", {"t.yaml:3:", "YAML syntax error"}},
    {"params:\n  K: 1\n   J: 2\n", {"t.yaml:3:", "YAML syntax error"}},
    {"params:\n\tK: 1\n", {"t.yaml:2:", "YAML syntax error"}},
    {"run: {}\n---\nparams: {}\n", {"t.yaml:3:1: ", "second YAML document"}},
    /* overrides */
    {"scene:\n  overrides:\n    - center: 4\n", {"t.yaml:3:7: ", "scene.overrides.0",
                                                 "nothing to override"}},
    {"scene:\n  overrides:\n    - K: 0.5\n", {"t.yaml:3:7: ", "scene.overrides.0", "no cells chosen"}},
    {"scene:\n  overrides:\n    - {center: 4, ids: [1], K: 1}\n",
     {"t.yaml:3:7: ", "give center or ids, not both"}},
    {"scene:\n  overrides:\n    - {center: 4, K: 1, K_scale: 2}\n",
     {"t.yaml:3:7: ", "give K or K_scale, not both"}},
    {"scene:\n  overrides:\n    - {center: 4, K: -1}\n",
     {"t.yaml:3:22: ", "key 'scene.overrides.0.K'", "out of range", "[0, 10]"}},
    {"scene:\n  overrides:\n    - {center: 4, K_scale: 1.2}\n    - {ids: [1, x], J: 1}\n",
     {"t.yaml:4:17: ", "scene.overrides.1.ids[1]", "'x' is not a number"}},
    {"scene:\n  overrides:\n    - {ids: [1, 1], J: 1}\n", {"t.yaml:3:17: ", "ids[1]'", "cell id 1 given twice"}},
    {"scene:\n  overrides:\n    - {ids: 3, J: 1}\n", {"t.yaml:3:", "expected a list of cell ids"}},
    {"scene:\n  overrides:\n    - {ids: [], J: 1}\n", {"t.yaml:3:", "0 cell ids, allowed 1 to 64"}},
    {"scene:\n  overrides:\n    - {center: 4, KK: 1}\n",
     {"t.yaml:3:19: ", "unknown key 'scene.overrides.0.KK'", "J_scale"}},
    {"scene:\n  overrides:\n    - {center: 65, K: 1}\n", {"t.yaml:3:", "center", "[1, 64]"}},
    {"scene:\n  overrides: {center: 4}\n", {"t.yaml:2:14: ", "expected a list of overrides"}},
    {"scene:\n  overrides:\n    - 4\n", {"t.yaml:3:7: ", "expected a mapping"}},
    /* cross-key: explicit Euler with gamma * dt >= 2 is unstable */
    {"scene:\n  type: island\nparams:\n  gamma: 0.5\n  dt: 4\nsubstrate:\n  integrator: euler\n",
     {"t.yaml:7:15: ", "key 'substrate.integrator'", "unstable", "params.gamma * params.dt"}},
    {"substrate:\n  integrator: euler\nparams:\n  s: 2\n",
     {"t.yaml:4:6: ", "key 'params.s'", "params.s * params.dt", "< 2"}},
};

static void test_bad_yaml(void)
{
  for (size_t i = 0; i < sizeof bad_yaml / sizeof bad_yaml[0]; i++) {
    const bad_case *b = &bad_yaml[i];
    epi_config c, before;
    char err[1024] = "";
    epi_config_init(&c);
    before = c;
    int rc = epi_config_load_string(&c, b->yaml, "t.yaml", err, sizeof err);
    if (rc == 0) rc = epi_config_finalize(&c, err, sizeof err);
    if (!CHECK(rc != 0, "case %zu must be refused:\n%s", i, b->yaml)) continue;
    for (int w = 0; w < 4 && b->want[w]; w++)
      CHECK_STR(err, b->want[w], "case %zu message (yaml:\n%s)", i, b->yaml);
    /* a refused load leaves the configuration untouched (load errors, not finalize) */
    char e2[1024];
    epi_config d = before;
    if (epi_config_load_string(&d, b->yaml, "t.yaml", e2, sizeof e2) != 0) {
      char *y1 = epi_config_to_yaml(&d, e2, sizeof e2), *y2 = epi_config_to_yaml(&before, e2,
                                                                               sizeof e2);
      CHECK(y1 && y2 && !strcmp(y1, y2), "case %zu: refused load changed the config", i);
      free(y1);
      free(y2);
    }
  }
  /* a missing file names the file and the reason */
  epi_config c;
  char err[1024];
  epi_config_init(&c);
  CHECK(epi_config_load_file(&c, "/nonexistent/x.yaml", err, sizeof err) != 0, "missing file");
  CHECK_STR(err, "/nonexistent/x.yaml: cannot open", "missing file message");

  /* empty documents are all defaults */
  CHECK(epi_config_load_string(&c, "", "e.yaml", err, sizeof err) == 0, "empty file: %s", err);
  CHECK(epi_config_load_string(&c, "# only a comment\n", "e.yaml", err, sizeof err) == 0,
        "comment-only file: %s", err);
  CHECK(epi_config_load_string(&c, "params:\n", "e.yaml", err, sizeof err) == 0,
        "empty section: %s", err);
}

/* ---- --set ------------------------------------------------------------------------- */

typedef struct {
  const char *arg;
  const char *want[3];
} bad_set;

static const bad_set bad_sets[] = {
    {"params.K=-1", {"--set params.K=-1: ", "key 'params.K': value '-1' out of range",
                     "allowed [0, 10]"}},
    {"params.K=abc", {"--set params.K=abc: ", "'abc' is not a number"}},
    {"params.K=", {"--set params.K=: ", "not a number"}},
    {"params.K", {"--set params.K: ", "expected section.key=value"}},
    {"=3", {"--set =3: ", "expected section.key=value"}},
    {"params.Q=1", {"--set params.Q=1: ", "unknown key 'params.Q'", "known in params:"}},
    {"foo.bar=1", {"--set foo.bar=1: ", "unknown key 'foo.bar'", "known sections"}},
    {"scene.radius=2.5", {"--set scene.radius=2.5: ", "not an integer"}},
    {"scene.type=ring", {"--set scene.type=ring: ", "is not one of"}},
    {"substrate.enabled=2", {"--set substrate.enabled=2: ", "not a boolean"}},
    {"scene.overrides.1.K=1", {"--set scene.overrides.1.K=1: ", "override 1 does not exist"}},
    {"scene.overrides.x.K=1", {"expected scene.overrides.N.FIELD"}},
    {"scene.overrides.0.ids=[1,b]", {"scene.overrides.0.ids[1]", "'b' is not a number"}},
    {"scene.overrides.0.ids=[1,2", {"is not a list of cell ids"}},
    {"scene.overrides.0.L=1", {"unknown key 'scene.overrides.0.L'"}},
    {"scene.overrides=x", {"only '[]'"}},
};

static void test_set(void)
{
  char err[1024];
  for (size_t i = 0; i < sizeof bad_sets / sizeof bad_sets[0]; i++) {
    epi_config c;
    epi_config_init(&c);
    if (!CHECK(epi_config_set_arg(&c, bad_sets[i].arg, err, sizeof err) != 0,
               "--set %s must be refused", bad_sets[i].arg))
      continue;
    for (int w = 0; w < 3 && bad_sets[i].want[w]; w++)
      CHECK_STR(err, bad_sets[i].want[w], "--set %s message", bad_sets[i].arg);
  }

  /* good ones, applied in order via the cli collection */
  epi_config c;
  epi_config_init(&c);
  epi_cli_sets sets;
  epi_cli_sets_init(&sets);
  const char *args[] = {"params.K=0.3",  "scene.radius=6",       "run.seed=42",
                        "params.K=0.31", "scene.overrides.0.center=4",
                        "scene.overrides.0.K_scale=1.5", "scene.overrides.1.ids=[3, 5,7]",
                        "scene.overrides.1.J=0.1", "lcm.url=file://x.lcmlog?mode=w",
                        "substrate.integrator=euler", "run.cycles=1e4"};
  for (size_t i = 0; i < sizeof args / sizeof args[0]; i++) epi_cli_sets_add(&sets, args[i]);
  CHECK(epi_cli_sets_apply(&sets, &c, err, sizeof err) == 0, "good --set list: %s", err);
  epi_cli_sets_free(&sets);
  CHECK(c.params.K == 0.31, "later --set wins");
  CHECK_EQ_INT(c.scene.radius, 6, "scene.radius");
  CHECK_EQ_INT(c.run.seed, 42, "run.seed");
  CHECK_EQ_INT(c.run.cycles, 10000, "run.cycles from 1e4");
  CHECK(!strcmp(c.lcm.url, "file://x.lcmlog?mode=w"), "url text kept verbatim");
  CHECK_EQ_INT(c.substrate.integrator, EPI_INTEGRATOR_EULER, "integrator");
  if (CHECK_EQ_INT(c.scene.n_overrides, 2, "two overrides via --set")) {
    CHECK(c.scene.overrides[0].center == 4 && c.scene.overrides[0].K_scale == 1.5 &&
              c.scene.overrides[0].has_K_scale,
          "override 0");
    CHECK(c.scene.overrides[1].n_ids == 3 && c.scene.overrides[1].ids[2] == 7 &&
              c.scene.overrides[1].has_J && c.scene.overrides[1].J == 0.1,
          "override 1");
  }
  CHECK(epi_config_finalize(&c, err, sizeof err) == 0, "finalize: %s", err);
  /* a --set that makes euler unstable is named in the cross-key message */
  CHECK(epi_config_set_arg(&c, "params.dt=30", err, sizeof err) == 0, "dt=30 alone is in range");
  CHECK(epi_config_finalize(&c, err, sizeof err) != 0, "gamma*dt = 3 with euler refused");
  CHECK_STR(err, "--set params.dt=30: key 'params.dt'", "message names the --set");
  CHECK_STR(err, "unstable", "and says why");
  /* an override without values, built by --set, is refused at finalize */
  CHECK(epi_config_set_arg(&c, "params.dt=1", err, sizeof err) == 0, "dt back");
  CHECK(epi_config_set_arg(&c, "scene.overrides.2.center=2", err, sizeof err) == 0, "third");
  CHECK(epi_config_finalize(&c, err, sizeof err) != 0, "override without values refused");
  CHECK_STR(err, "--set scene.overrides.2.center=2: key 'scene.overrides.2'", "named");
  CHECK(epi_config_set_arg(&c, "scene.overrides=[]", err, sizeof err) == 0, "clear: %s", err);
  CHECK_EQ_INT(c.scene.n_overrides, 0, "overrides cleared");
}

/* ---- live-only ---------------------------------------------------------------------- */

static void test_live(void)
{
  epi_config c;
  char err[1024];
  epi_config_init(&c);
  CHECK(epi_config_set_text(&c, "params.K", "0.3", 1, "live", err, sizeof err) == 0,
        "params.K is live: %s", err);
  CHECK(c.params.K == 0.3, "live K applied");
  const char *ro[] = {"scene.nx", "scene.type", "params.m", "run.seed", "run.id", "lcm.prefix",
                      "substrate.enabled"};
  for (size_t i = 0; i < sizeof ro / sizeof ro[0]; i++) {
    char v[64];
    epi_config_get_text(&c, ro[i], v, sizeof v);
    CHECK(epi_config_set_text(&c, ro[i], v, 1, "live", err, sizeof err) != 0,
          "%s is read-only while running", ro[i]);
    CHECK_STR(err, "cannot be changed while the simulation runs", "%s message", ro[i]);
  }
  CHECK(epi_config_set_text(&c, "scene.overrides.0.K", "1", 1, "live", err, sizeof err) != 0,
        "overrides are read-only live");
  CHECK(epi_config_set_text(&c, "params.K", "11", 1, "live", err, sizeof err) != 0,
        "live range check");
  CHECK_STR(err, "key 'params.K': value '11' out of range, allowed [0, 10]", "live message");
  CHECK(c.params.K == 0.3, "refused value not applied");
}

/* ---- round trip --------------------------------------------------------------------- */

static int same_config(const epi_config *a, const epi_config *b, char *why, size_t len)
{
  for (size_t i = 0; i < epi_config_nkeys(); i++) {
    const epi_config_key *k = epi_config_key_at(i);
    if (epi_config_key_is_numeric(k)) {
      double x = epi_config_key_number(a, k), y = epi_config_key_number(b, k);
      if (x != y) return snprintf(why, len, "%s: %.17g vs %.17g", k->path, x, y), 0;
    } else {
      char x[600], y[600];
      epi_config_key_text(a, k, x, sizeof x);
      epi_config_key_text(b, k, y, sizeof y);
      if (strcmp(x, y)) return snprintf(why, len, "%s: '%s' vs '%s'", k->path, x, y), 0;
    }
  }
  if (a->scene.n_overrides != b->scene.n_overrides)
    return snprintf(why, len, "override count"), 0;
  for (int i = 0; i < a->scene.n_overrides; i++) {
    const epi_override *x = &a->scene.overrides[i], *y = &b->scene.overrides[i];
    int same = x->center == y->center && x->n_ids == y->n_ids && x->has_J == y->has_J &&
               x->has_K == y->has_K && x->has_J_scale == y->has_J_scale &&
               x->has_K_scale == y->has_K_scale && (!x->has_J || x->J == y->J) &&
               (!x->has_K || x->K == y->K) && (!x->has_J_scale || x->J_scale == y->J_scale) &&
               (!x->has_K_scale || x->K_scale == y->K_scale);
    for (int j = 0; same && j < x->n_ids; j++) same = x->ids[j] == y->ids[j];
    if (!same) return snprintf(why, len, "override %d", i), 0;
  }
  return 1;
}

static void round_trip(const epi_config *c, const char *what)
{
  char err[1024], why[1400];
  char *y = epi_config_to_yaml(c, err, sizeof err);
  if (!CHECK(y != NULL, "%s: emit: %s", what, err)) return;
  epi_config back;
  epi_config_init(&back);
  /* load onto a different base so that "key left out" would show */
  epi_config_set_text(&back, "params.K", "0.123", 0, NULL, err, sizeof err);
  epi_config_set_text(&back, "scene.overrides.0.center", "1", 0, NULL, err, sizeof err);
  int ok = CHECK(epi_config_load_string(&back, y, "emitted.yaml", err, sizeof err) == 0,
                 "%s: emitted YAML loads: %s\n%s", what, err, y);
  ok = ok && CHECK(epi_config_finalize(&back, err, sizeof err) == 0, "%s: finalize: %s", what,
                   err);
  if (ok) CHECK(same_config(c, &back, why, sizeof why), "%s: round trip differs: %s\n%s", what,
                why, y);
  char *y2 = ok ? epi_config_to_yaml(&back, err, sizeof err) : NULL;
  if (ok) CHECK(y2 && !strcmp(y, y2), "%s: second emission identical", what);
  free(y);
  free(y2);
}

static void test_round_trip(void)
{
  epi_config c;
  char err[1024];
  epi_config_init(&c);
  epi_config_finalize(&c, err, sizeof err);
  round_trip(&c, "defaults");

  /* awkward values: non-terminating binary fractions, tiny and huge numbers, strings that
   * look like other YAML types, an empty run.id vs a set one, overrides of both kinds */
  const char *sets[] = {"params.K=0.30000000000000004", "params.chi=1e-300",
                        "params.c=123456.789012345", "params.s=0.1",
                        "scene.type=stripe", "scene.nx=17", "scene.width=5",
                        "run.id=true", "lcm.prefix=1.5", "lcm.url=udpm://239.255.76.67:7667?ttl=0",
                        "run.seed=4294967295", "substrate.contours=yes",
                        "scene.overrides.0.ids=1,2,3", "scene.overrides.0.K=0.7",
                        "scene.overrides.0.J_scale=0.5", "scene.overrides.1.center=4",
                        "scene.overrides.1.K_scale=1.2"};
  for (size_t i = 0; i < sizeof sets / sizeof sets[0]; i++)
    CHECK(epi_config_set_arg(&c, sets[i], err, sizeof err) == 0, "%s: %s", sets[i], err);
  c.params.dr = 0.1 + 0.2; /* not representable in 15 digits */
  CHECK(epi_config_finalize(&c, err, sizeof err) == 0, "finalize: %s", err);
  round_trip(&c, "modified");

  /* the shipped hyper-contractile island */
  const char *src = getenv("EPI_SOURCE_DIR");
  if (src) {
    char path[1024];
    snprintf(path, sizeof path, "%s/config/island_hypercontractile.yaml", src);
    epi_config h;
    epi_config_init(&h);
    if (epi_config_load_file(&h, path, err, sizeof err) == 0 &&
        epi_config_finalize(&h, err, sizeof err) == 0)
      round_trip(&h, "island_hypercontractile.yaml");
  }

  /* FILE* output equals the string output */
  char *y = epi_config_to_yaml(&c, err, sizeof err);
  FILE *f = tmpfile();
  if (CHECK(f && y, "tmpfile")) {
    CHECK(epi_config_write_yaml(&c, f, err, sizeof err) == 0, "write_yaml: %s", err);
    long n = ftell(f);
    rewind(f);
    char *buf = calloc(1, (size_t)n + 1);
    CHECK(fread(buf, 1, (size_t)n, f) == (size_t)n && !strcmp(buf, y), "file == string");
    free(buf);
    fclose(f);
  }
  /* an empty run.id is not written; a set one is */
  CHECK(strstr(y, "id: true") || strstr(y, "id: 'true'"), "run.id written:\n%s", y);
  free(y);
  epi_config d;
  epi_config_init(&d);
  y = epi_config_to_yaml(&d, err, sizeof err);
  CHECK(y && !strstr(y, "\n  id:"), "empty run.id left out");
  free(y);
}

/* ---- iterator, run id, help, cli ---------------------------------------------------- */

static void test_misc(void)
{
  epi_config c;
  epi_config_init(&c);
  size_t i = 0, n = 0, strings = 0;
  int saw_K = 0, saw_url = 0;
  const epi_config_key *k;
  while ((k = epi_config_next_numeric(&i))) {
    n++;
    saw_K |= !strcmp(k->path, "params.K");
    saw_url |= !strcmp(k->path, "lcm.url");
  }
  for (size_t j = 0; j < epi_config_nkeys(); j++)
    strings += epi_config_key_at(j)->type == EPI_CFG_STRING;
  CHECK(saw_K && !saw_url, "numeric iterator has params.K, not lcm.url");
  CHECK_EQ_INT(n + strings, epi_config_nkeys(), "iterator visits every numeric key once");
  CHECK(epi_config_key_find("params.lambda") != NULL, "find");
  CHECK(epi_config_key_find("params") == NULL, "a section is not a key");

  char id[128], err[512];
  epi_config_set_text(&c, "scene.type", "stripe", 0, NULL, err, sizeof err);
  epi_config_set_text(&c, "run.seed", "7", 0, NULL, err, sizeof err);
  epi_config_run_id(&c, id, sizeof id);
  CHECK(!strncmp(id, "stripe-7-", 9), "derived run id '%s'", id);
  epi_config_set_text(&c, "run.id", "my-run", 0, NULL, err, sizeof err);
  epi_config_run_id(&c, id, sizeof id);
  CHECK(!strcmp(id, "my-run"), "explicit run id");

  FILE *f = tmpfile();
  epi_config_print_help(f);
  long sz = ftell(f);
  CHECK(sz > 1000, "help printed (%ld bytes)", sz);
  fclose(f);

  /* --lcm-url resolution: flag, else LCM_DEFAULT_URL, else NULL */
  unsetenv("LCM_DEFAULT_URL");
  CHECK(epi_cli_lcm_url(NULL) == NULL, "no flag, no env: LCM's default");
  CHECK(epi_cli_lcm_url("") == NULL, "empty flag counts as none");
  setenv("LCM_DEFAULT_URL", "memq://", 1);
  CHECK(epi_cli_lcm_url(NULL) && !strcmp(epi_cli_lcm_url(NULL), "memq://"), "env");
  CHECK(!strcmp(epi_cli_lcm_url("file://a?mode=w"), "file://a?mode=w"), "flag beats env");
  setenv("LCM_DEFAULT_URL", "", 1);
  CHECK(epi_cli_lcm_url(NULL) == NULL, "empty env counts as none");

  char *argv[] = {"prog", "--lcm-url", "memq://", "--seed=5", "--cycles"};
  int ai = 1;
  const char *val = NULL;
  CHECK(epi_cli_option(5, argv, &ai, "--lcm-url", &val, err, sizeof err) == 1 && ai == 2 &&
            !strcmp(val, "memq://"),
        "--name VALUE");
  ai = 3;
  CHECK(epi_cli_option(5, argv, &ai, "--seed", &val, err, sizeof err) == 1 && !strcmp(val, "5"),
        "--name=VALUE");
  CHECK(epi_cli_option(5, argv, &ai, "--se", &val, err, sizeof err) == 0, "no prefix match");
  ai = 4;
  CHECK(epi_cli_option(5, argv, &ai, "--cycles", &val, err, sizeof err) == -1, "missing value");
  CHECK_STR(err, "--cycles: missing value", "missing value message");
  long lv;
  CHECK(epi_cli_parse_long("--cycles", "12x", 0, 100, &lv, err, sizeof err) != 0, "12x");
  CHECK(epi_cli_parse_long("--cycles", "12", 0, 100, &lv, err, sizeof err) == 0 && lv == 12,
        "12");
}

int main(void)
{
  test_defaults();
  test_shipped_files();
  test_bad_yaml();
  test_set();
  test_live();
  test_round_trip();
  test_misc();
  return testlib_summary();
}
