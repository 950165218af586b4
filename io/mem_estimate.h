/* mem_estimate.h - the memory a run will need, known before anything is allocated.
 *
 * The schema allows scene sizes no machine holds (confluent nx = ny = 10000: 10^8 cells,
 * about 58 GB); an allocation that fails half-way is a poor way to learn it.  The estimate
 * is the number of cells the scene builds times what sim_node holds per cell, measured
 * (peak RSS of `sim_node CONFIG --cycles 1` writing a log; docs/security.md):
 *   580 B per cell (mesh, caches, the STATE message and its encoding),
 *   + 100 + 16.5 m B with the basal layer (rays and their work arrays, m = params.m),
 *   + 8 m B with substrate.contours (the contours in STATE, twice: message and encoding),
 *   + 4 MB for the program itself.
 */
#ifndef EPI_MEM_ESTIMATE_H
#define EPI_MEM_ESTIMATE_H

#include <stddef.h>

#include "config.h"

/* Bytes the run of cfg needs (an estimate, see above); *cells (if not NULL) gets the number
 * of cells the scene builds (approximately, for islands). */
double epi_mem_estimate(const epi_config *cfg, double *cells);

/* MemAvailable of /proc/meminfo in bytes, or -1 when unknown. */
double epi_mem_available(void);

/* 0 when the estimate fits in the available memory (or that is unknown); else EPI_EINVAL
 * with a message giving the estimate, the memory available and the keys to change. */
int epi_mem_check(const epi_config *cfg, char *err, size_t errlen);

#endif
