/* checkpoint.h - the complete state of a run in one file, for bit-identical resumption.
 *
 * Resuming at cycle k and running to n must give the same state, bit for bit, as one run
 * to n.  So the file holds everything the next cycle reads, as its bits, not something
 * recomputed: every mesh array including the incrementally updated per-cell cache (area,
 * perimeter, centres, energies: recomputing them from scratch would differ in the last
 * bits), the vertex capacity (a split is refused when it is full), the per-vertex cell sets
 * in their order, the basal centres and protrusion rays, the MC options (confinement of an
 * expanding island), the generator's raw state (gsl_rng_state / gsl_rng_size of the named
 * gsl_rng type), the effective configuration as YAML, cycle, parameter revision, run id,
 * per-channel sequence numbers and the cells each scene override chose at build time.
 *
 * Format: the file is one LCM encoding of epi.checkpoint_t (lcmtypes/checkpoint_t.lcm), its
 * fingerprint first and its checksum (FNV-1a 64 of every byte before it) last, so that
 * lcm-gen's code encodes and decodes it, Python reads it (python/epi: epi.read_checkpoint)
 * and the wire check (io/wire_check.h, generated from the .lcm file) walks it before the
 * decoder does.  Reading checks, in order: the fingerprint, the format version, the
 * checksum, the wire structure, then every field (sizes against each other, every number
 * finite, indices in range, the generator, the byte order of its state, the mesh by
 * epi_mesh_check).
 *
 * Errors name the file and the field.
 */
#ifndef EPI_CHECKPOINT_H
#define EPI_CHECKPOINT_H

#include <gsl/gsl_rng.h>
#include <stddef.h>
#include <stdint.h>

#include "config.h"
#include "epi_checkpoint_t.h"
#include "mc.h"
#include "mesh.h"
#include "safe_file.h"
#include "scene.h"
#include "substrate.h"

/* The format version (checkpoint_t's VERSION).  Version 6 is checkpoint_t.  Versions 1 to 5
 * were hand-kept binary layouts ("EPICKPT\n", a version, records such as "MOVS" for the move
 * counters by name, "END\n" and a checksum); they are refused with a message naming their
 * version (docs/clients.md says why they are not converted). */
#define EPI_CHECKPOINT_VERSION EPI_CHECKPOINT_T_VERSION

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

/* Write ck (all pointers borrowed) to path, atomically (io/safe_file.h: a fresh temporary
 * file in the same directory, renamed over path once complete; an existing file at path is
 * replaced: the operator named it).  Returns 0 or an error code (EPI_EIO: a write failed,
 * e.g. a full disk) with a message; *bytes (if not NULL) is the file size. */
int epi_checkpoint_write(const char *path, const epi_checkpoint *ck, size_t *bytes, char *err,
                         size_t errlen);

/* Write ck as the file `name` in the directory open as dirfd (`dir`: its name, for
 * messages), for a name that came from outside: refused (EPI_EINVAL) unless
 * epi_safe_name_check accepts it; an existing file is only replaced when flags has
 * EPI_SAFE_REPLACE. */
int epi_checkpoint_write_at(int dirfd, const char *dir, const char *name, int flags,
                            const epi_checkpoint *ck, size_t *bytes, char *err, size_t errlen);

/* Decode a checkpoint held in memory (buf[0..len), `what` names it in messages), as
 * epi_checkpoint_read does with a file. */
int epi_checkpoint_decode(const void *buf, size_t len, const char *what, epi_checkpoint *ck,
                          char *err, size_t errlen);

/* The checksum a checkpoint's last 8 bytes hold (big-endian): FNV-1a 64 of buf[0..n-8). */
uint64_t epi_checkpoint_checksum(const void *buf, size_t n);

/* Read path into ck (which then owns config_yaml, mesh, sub, traction_*, rng: release with
 * epi_checkpoint_release).  Returns 0, or EPI_EINVAL (not a checkpoint, damaged, other
 * version/byte order) / EPI_ENOMEM with a message. */
int epi_checkpoint_read(const char *path, epi_checkpoint *ck, char *err, size_t errlen);
void epi_checkpoint_release(epi_checkpoint *ck);

#endif
