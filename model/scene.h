/* scene.h - initial tissues built from a square lattice of cells of area a0*zeta.
 *
 * confluent:         nx x ny cells in a periodic box of area N a0 zeta;
 * stripe:            nx cells along x (periodic) times width rows (free in y);
 * island:            the cells of a square lattice within radius rows of the centre (open);
 * expanding_island:  an nx x nx square of cells (zeta < 1) confined to that square until
 *                    release_cycle, then free (Suppl. Movie 1).
 * Per-cell overrides set J and/or K (absolute, or scaled) on chosen cells.
 */
#ifndef EPI_SCENE_H
#define EPI_SCENE_H

#include <stddef.h>

#include "mesh.h"
#include "params.h"

typedef enum {
  EPI_SCENE_CONFLUENT = 0,
  EPI_SCENE_STRIPE = 1,
  EPI_SCENE_ISLAND = 2,
  EPI_SCENE_EXPANDING_ISLAND = 3
} epi_scene_kind;

#define EPI_MAX_OVERRIDES 16
#define EPI_MAX_OVERRIDE_IDS 64

typedef struct {
  int center;                   /* > 0: the `center` cells nearest the tissue centre */
  int n_ids;                    /* else: explicit cell ids */
  int ids[EPI_MAX_OVERRIDE_IDS];
  int has_J, has_K, has_J_scale, has_K_scale;
  double J, K, J_scale, K_scale;
} epi_override;

typedef struct {
  epi_scene_kind kind;
  int nx, ny;         /* confluent: lattice; stripe: nx along x; expanding: nx x nx square */
  double zeta;        /* confluence a_bar / a0 (Eq. 16) */
  int width;          /* stripe: rows */
  int radius;         /* island: rows */
  long release_cycle; /* expanding island: cycle at which the confinement is removed */
  int n_overrides;
  epi_override overrides[EPI_MAX_OVERRIDES];
} epi_scene;

void epi_scene_set_defaults(epi_scene *s);
const char *epi_scene_kind_name(epi_scene_kind k);
/* Parse a kind name; returns 0 or -1. */
int epi_scene_kind_parse(const char *name, epi_scene_kind *k);

/* Build the mesh (caches filled, no basal layer).  On error returns NULL with a message. */
epi_mesh *epi_scene_build(const epi_scene *s, const epi_params *p, char *err, size_t errlen);

/* Cells chosen by an override, into ids[] (capacity cap); returns the count. */
int epi_scene_override_cells(const epi_mesh *m, const epi_override *o, int *ids, int cap);
/* Apply the scene's overrides to the mesh's per-cell J and K (after J, K are set to the
 * defaults p->J, p->K). */
void epi_scene_apply_overrides(const epi_scene *s, const epi_params *p, epi_mesh *m);

/* The rule that combines the overrides, in one place: override o on top of a cell's (J, K):
 * absolute values replace, then the scales multiply.  A cell's values are the defaults
 * p->J, p->K with every override that chose it applied in the order of the list (the scene
 * builder, a live change of params.J / params.K, and a live cells.<id>.J all use it). */
void epi_override_apply(const epi_override *o, double *J, double *K);
/* Every cell's J, K from the defaults and the overrides, override k applied to the cells it
 * chose, cells[k][0 .. n[k]-1] (as recorded when the scene was built). */
void epi_scene_cells_set_JK(const epi_scene *s, const epi_params *p, const int *n,
                            const int (*cells)[EPI_MAX_OVERRIDE_IDS], epi_mesh *m);

/* Confinement box of the expanding island: [x0, x1] x [y0, y1]. */
void epi_scene_confinement(const epi_scene *s, const epi_params *p, double *x0, double *y0,
                           double *x1, double *y1);

#endif
