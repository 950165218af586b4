/* bench_memory - this machine's memory latency and parallelism, the yardstick for
 * bench_mc's large sizes (docs/performance.md).
 *
 * Pointer chasing through a random cyclic permutation of 64-byte lines: with one chain every
 * load waits for the previous one (latency); with c independent chains c loads are in
 * flight at once (how many lines per ns the core can have outstanding).  Over 4 to 512 MB (the
 * L3 of this host's CPU is 32 MB, shared), on 2 MB huge pages (as the mesh allocates) and on
 * 4 KB pages.
 *
 *   bench_memory
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>

#include <gsl/gsl_rng.h>

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

#define LINE 64
#define MAX_CHAINS 16

/* ns per load with `chains` chains through a buffer of `lines` lines. */
static double chase(size_t mb, int huge, int chains, gsl_rng *rng)
{
  const size_t lines = (mb << 20) / LINE;
  char *buf = NULL;
  if (posix_memalign((void **)&buf, (size_t)2 << 20, lines * LINE)) return -1.0;
#ifdef MADV_HUGEPAGE
  madvise(buf, lines * LINE, huge ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
#endif
  memset(buf, 0, lines * LINE);
  size_t *perm = malloc(lines * sizeof *perm);
  if (!perm) {
    free(buf);
    return -1.0;
  }
  for (size_t i = 0; i < lines; i++) perm[i] = i;
  for (size_t i = lines - 1; i > 0; i--) { /* Fisher-Yates */
    size_t j = gsl_rng_uniform_int(rng, i + 1), t = perm[i];
    perm[i] = perm[j];
    perm[j] = t;
  }
  for (size_t i = 0; i < lines; i++) *(size_t *)(buf + perm[i] * LINE) = perm[(i + 1) % lines];
  size_t cur[MAX_CHAINS];
  for (int c = 0; c < chains; c++) cur[c] = perm[(lines / (size_t)chains) * (size_t)c];
  const long steps = 4000000 / chains;
  double t0 = now();
  for (long s = 0; s < steps; s++)
    for (int c = 0; c < chains; c++) cur[c] = *(volatile size_t *)(buf + cur[c] * LINE);
  double t = now() - t0;
  free(perm);
  free(buf);
  return 1e9 * t / ((double)steps * chains);
}

int main(void)
{
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 1);
  printf("bench_memory: ns per dependent load (1 chain) and per load with c chains in flight\n");
  const size_t sizes[] = {4, 16, 64, 512}; /* 512 MB: the mesh of 10^6 cells */
  const int chains[] = {1, 4, 8, 16};
  for (int s = 0; s < 4; s++)
    for (int huge = 1; huge >= 0; huge--) {
      printf("  %3zu MB, %s pages:", sizes[s], huge ? "2 MB" : "4 KB");
      for (int c = 0; c < 4; c++) printf("  %2d chain%s %6.1f", chains[c], chains[c] > 1 ? "s" : " ",
                                         chase(sizes[s], huge, chains[c], rng));
      printf("\n");
    }
  gsl_rng_free(rng);
  return 0;
}
