/* checkpoint.h - the complete state of a run in one file, for bit-identical resumption.
 *
 * Resuming at cycle k and running to n must give the same state, bit for bit, as one run
 * to n.  So the file holds everything the next cycle reads, as raw bits, not something
 * recomputed: every mesh array including the incrementally updated per-cell cache (area,
 * perimeter, centres, energies: recomputing them from scratch would differ in the last
 * bits), the vertex capacity (a split is refused when it is full), the per-vertex cell sets
 * in their order, the basal centres and protrusion rays, the MC options (confinement of an
 * expanding island), the generator's raw state (gsl_rng_state / gsl_rng_size of the named
 * gsl_rng type), the effective configuration as YAML, cycle, parameter revision, run id,
 * per-channel sequence numbers and the cells each scene override chose at build time.
 *
 * Format (version EPI_CHECKPOINT_VERSION), native byte order, marked so that a file from a machine of the
 * other order is refused rather than misread:
 *   "EPICKPT\n"  u32 version  u32 0x01020304  then records, then
 *   "END\n"  u64 FNV-1a 64 of every byte before it.
 * Records: a u32 tag (four characters), a u64 length, the bytes.  Readers check every
 * length against what the header says the arrays hold.
 *
 * Errors name the file, the record and the byte offset.
 */
#ifndef EPI_CHECKPOINT_H
#define EPI_CHECKPOINT_H

#include <gsl/gsl_rng.h>
#include <stddef.h>
#include <stdint.h>

#include "config.h"
#include "mc.h"
#include "mesh.h"
#include "scene.h"
#include "substrate.h"

/* The mesh records are its record arrays (mesh.h) as they are in memory: "VXY " positions,
 * "VCLS" epi_vertex_cells, "CELL" epi_cell, "RING" epi_ring_slot, "LOST" the T1 memory
 * (mesh.h lost_with).
 * Version 4: the T1 memory, and "STAT" with the t1 / restored counts (mc_t1.c), so that a
 * resumed run counts T1s as the single run does.  Version 3: epi_vertex_cells of 32 B (EPI_MAX_VCELLS 7), and the MC cycle that draws its
 * attempts five ahead (a run resumed from an older checkpoint would not continue its
 * trajectory).  Versions 1 (one record per struct-of-arrays field), 2 (64-byte
 * epi_vertex_cells) and 3 are refused. */
#define EPI_CHECKPOINT_VERSION 4

typedef struct {
  char *config_yaml;               /* the effective configuration */
  char run_id[EPI_CONFIG_ID_LEN];
  int64_t cycle;
  int32_t revision;
  int64_t seq_state, seq_params;   /* next sequence number per channel */
  epi_mc_stats stats;
  epi_mc_opts mc_opts;
  int n_overrides;
  int override_n[EPI_MAX_OVERRIDES];
  int override_cells[EPI_MAX_OVERRIDES][EPI_MAX_OVERRIDE_IDS];
  epi_mesh *mesh;
  epi_substrate *sub;              /* NULL when the run has no basal layer */
  double *traction_x, *traction_y; /* read: the tractions stored (nc each), or NULL */
  gsl_rng *rng;
} epi_checkpoint;

/* Write ck (all pointers borrowed) to path, atomically: a temporary file in the same
 * directory, renamed over path once complete.  Returns 0 or an error code with a message;
 * *bytes (if not NULL) is the file size. */
int epi_checkpoint_write(const char *path, const epi_checkpoint *ck, size_t *bytes, char *err,
                         size_t errlen);

/* Read path into ck (which then owns config_yaml, mesh, sub, traction_*, rng: release with
 * epi_checkpoint_release).  Returns 0, or EPI_EINVAL (not a checkpoint, damaged, other
 * version/byte order) / EPI_ENOMEM with a message. */
int epi_checkpoint_read(const char *path, epi_checkpoint *ck, char *err, size_t errlen);
void epi_checkpoint_release(epi_checkpoint *ck);

#endif
