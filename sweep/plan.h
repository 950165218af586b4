/* plan.h - the list of a sweep's runs, as text lines or as YAML. */
#ifndef EPI_SWEEP_PLAN_H
#define EPI_SWEEP_PLAN_H

#include <stdio.h>

#include "spec.h"

/* One line per run: INDEX<TAB>key=value key=value<TAB>seed=N<TAB>DIR. */
void epi_sweep_plan_print(const epi_sweep_spec *sp, FILE *f);
/* The spec as resolved and every run, as YAML (io/yaml_out.h).  0 or -1 with a message. */
int epi_sweep_plan_yaml(const epi_sweep_spec *sp, FILE *f, char *err, size_t errlen);

#endif
