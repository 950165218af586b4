/* plan.c - a sweep's runs: index, the values of the varied keys, seed, output directory. */
#include "plan.h"

#include <string.h>
#include <yaml.h>

#include "yaml_out.h"

void epi_sweep_plan_print(const epi_sweep_spec *sp, FILE *f)
{
  char dir[EPI_SWEEP_PATH_LEN + 32];
  size_t idx[EPI_SWEEP_MAX_AXES];
  for (size_t r = 0; r < sp->nruns; r++) {
    epi_sweep_spec_point(sp, r / sp->nseeds, idx);
    fprintf(f, "%zu\t", r);
    for (size_t a = 0; a < sp->naxes; a++)
      fprintf(f, "%s%s=%s", a ? " " : "", sp->axis[a].key, sp->axis[a].value[idx[a]]);
    if (!sp->naxes) fprintf(f, "-");
    epi_sweep_spec_run_dir(sp, r, dir, sizeof dir);
    fprintf(f, "\tseed=%ld\t%s\n", sp->seed[r % sp->nseeds], dir);
  }
}

static int y_write(void *data, unsigned char *buffer, size_t size)
{
  return fwrite(buffer, 1, size, (FILE *)data) == size;
}

static void kv(epi_yaml_out *w, const char *k, const char *v)
{
  epi_yaml_out_scalar(w, k, YAML_PLAIN_SCALAR_STYLE);
  epi_yaml_out_scalar(w, v, YAML_ANY_SCALAR_STYLE);
}

static void kv_long(epi_yaml_out *w, const char *k, long v)
{
  char b[32];
  snprintf(b, sizeof b, "%ld", v);
  kv(w, k, b);
}

static void picture(epi_yaml_out *w, const epi_sweep_picture *p, const char *what)
{
  epi_yaml_out_map(w, 1, 1);
  kv_long(w, "run", p->run);
  kv_long(w, what, p->cycle);
  kv(w, "color", p->color);
  epi_yaml_out_map(w, 0, 1);
}

int epi_sweep_plan_yaml(const epi_sweep_spec *sp, FILE *f, char *err, size_t errlen)
{
  yaml_emitter_t em;
  epi_yaml_out w = {&em, yaml_emitter_initialize(&em)};
  if (w.ok) {
    yaml_emitter_set_output(&em, y_write, f);
    yaml_emitter_set_width(&em, 100);
  }
  char dir[EPI_SWEEP_PATH_LEN + 32];
  size_t idx[EPI_SWEEP_MAX_AXES];
  epi_yaml_out_doc(&w, 1);
  epi_yaml_out_map(&w, 1, 0);
  kv(&w, "name", sp->name);
  kv(&w, "title", sp->title);
  kv(&w, "base", sp->base);
  kv(&w, "out", sp->out);
  kv(&w, "plot", sp->plot);
  kv_long(&w, sp->from_after_anneal ? "from_cycle_after_anneal" : "from_cycle", sp->from_cycle);
  kv_long(&w, "points", (long)sp->npoints);
  kv_long(&w, "seeds", (long)sp->nseeds);
  epi_yaml_out_scalar(&w, "pictures", YAML_PLAIN_SCALAR_STYLE);
  epi_yaml_out_seq(&w, 1, 0);
  for (size_t i = 0; i < sp->npictures; i++) picture(&w, &sp->picture[i], "cycle");
  epi_yaml_out_seq(&w, 0, 0);
  if (sp->has_movie) {
    epi_yaml_out_scalar(&w, "movie", YAML_PLAIN_SCALAR_STYLE);
    picture(&w, &sp->movie, "every");
  }
  epi_yaml_out_scalar(&w, "runs", YAML_PLAIN_SCALAR_STYLE);
  epi_yaml_out_seq(&w, 1, 0);
  for (size_t r = 0; r < sp->nruns; r++) {
    epi_sweep_spec_point(sp, r / sp->nseeds, idx);
    epi_sweep_spec_run_dir(sp, r, dir, sizeof dir);
    epi_yaml_out_map(&w, 1, 0);
    kv_long(&w, "index", (long)r);
    kv_long(&w, "point", (long)(r / sp->nseeds));
    kv_long(&w, "seed", sp->seed[r % sp->nseeds]);
    kv(&w, "dir", dir);
    epi_yaml_out_scalar(&w, "set", YAML_PLAIN_SCALAR_STYLE);
    epi_yaml_out_map(&w, 1, 1);
    for (size_t a = 0; a < sp->naxes; a++) kv(&w, sp->axis[a].key, sp->axis[a].value[idx[a]]);
    epi_yaml_out_map(&w, 0, 1);
    epi_yaml_out_map(&w, 0, 0);
  }
  epi_yaml_out_seq(&w, 0, 0);
  epi_yaml_out_map(&w, 0, 0);
  epi_yaml_out_doc(&w, 0);
  int ok = w.ok;
  if (!ok) snprintf(err, errlen, "YAML emitter: %s", em.problem ? em.problem : "error");
  yaml_emitter_delete(&em);
  return ok ? 0 : -1;
}
