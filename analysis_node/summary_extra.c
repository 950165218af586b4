#include "summary_extra.h"

#include <math.h>
#include <string.h>

#include "theory.h"

int summary_extra_compute(summary_extra *ex, const analysis *A, const analysis_result *R,
                          const epi_params *p, double zeta, output_meta *meta)
{
  memset(ex, 0, sizeof *ex);
  if (analysis_window_check(A, R->center_row, &ex->window) != 0) return -1;
  meta->window = &ex->window;
  meta->k0_hexagon = p ? epi_theory_k0_hexagon(p->J, p->lambda, p->a0, zeta) : NAN;
  meta->k0_effective =
      p ? epi_theory_k0_effective(R->tissue[AT_shape_index].v, p->J, p->lambda, p->a0, zeta) : NAN;
  return 0;
}

void summary_extra_print_warnings(const summary_extra *ex, FILE *f)
{
  for (int i = 0; i < ex->window.nwarnings; i++)
    fprintf(f, "analysis_node: warning: %s\n", ex->window.warnings[i]);
}

