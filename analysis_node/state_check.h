/* state_check.h - what a STATE must be before analysis_node trusts it (docs/security.md).
 *
 * Anyone on the multicast group can publish a STATE, and the wire check (io/wire_check.h)
 * only proves that the bytes decode.  A state is analysed only if it also describes a
 * tissue sim_node could have published:
 *   - every number the analysis reads is finite: box, vertex coordinates, J and K (>= 0),
 *     basal centres and tractions; the optional arrays are absent or exactly as long as the
 *     cells (nb = nc; ncontour = nb * m);
 *   - the rings fill ring[] exactly, in order (ring_offset[c] = sum of the earlier cell_nv),
 *     and every vertex belongs to a cell (nv <= ring_len);
 *   - after the mesh is built: every cell is a convex counter-clockwise polygon that winds
 *     once (the MC's own validity rule, model/geometry.h), and the rows from the edge are in
 *     proportion to the cells: at most nc / 6 + 1 rows.  A stripe has at least 3 cells per
 *     row on each of its two edges (scene.nx >= 3) and an island's row r about 6 r, so no
 *     scene of sim_node comes near it, while a crafted thin "tube" of one or two cells per
 *     row (which grew the analysis to 326 MB and a 2000-row profile) is refused.
 *   - against the run: the box kind is the one of the scene in PARAMS and the number of cells
 *     that of the run's earlier states (a crafted stripe in an island's run is refused).
 * Each function returns 0, or -1 with the first problem in err.
 */
#ifndef EPI_STATE_CHECK_H
#define EPI_STATE_CHECK_H

#include <stddef.h>

#include "epi_state_t.h"
#include "mesh.h"
#include "rows.h"
#include "scene.h"

/* The message alone (before a mesh is built from it). */
int state_check_msg(const epi_state_t *msg, char *err, size_t errlen);

/* The mesh built from it and its rows. */
int state_check_mesh(const epi_mesh *m, const epi_rows *rows, char *err, size_t errlen);

/* The state against its run: the box kind the PARAMS' scene has (confluent: periodic,
 * stripe: stripe, islands: open), and the number of cells of the run's states so far
 * (run_nc > 0; 0: none yet), which never changes (the model has no division or loss). */
int state_check_run(const epi_state_t *msg, epi_scene_kind kind, int64_t run_nc, char *err,
                    size_t errlen);

/* The most rows a tissue of nc cells has (see above). */
int state_check_max_rows(size_t nc);

#endif
