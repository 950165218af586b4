/* ab_main.c - scripts/ab-mc's timing program: AB_N builds of the model (tags a, b, c; see
 * ab_core.c) in one process, each on its own copy of the same tissue, timed in alternating
 * blocks of MC cycles (rotating which build goes first), CPU time per attempt.  The host's
 * speed drifts within minutes, so only the ratios of neighbouring blocks mean something:
 * it prints each round's ratios to build a and their median and range.
 *
 *   ab_main COPIES BASE_CYCLES MODE(mix|disp) CYCLES_PER_BLOCK ROUNDS
 *
 * With AB_ONE (one build, tag a) it runs CYCLES_PER_BLOCK cycles once and prints the
 * attempts: the program that scripts/ab-mc --callgrind runs under valgrind. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifndef AB_N
#define AB_N 2
#endif

#define AB_DECL(t)                                                                           \
  void *t##_ab_setup(int copies, int base_cycles);                                           \
  uint64_t t##_ab_cycles(void *h, int mode, int cycles);                                     \
  void t##_ab_fingerprint(void *h, char *out, size_t len);
AB_DECL(a)
#if AB_N > 1
AB_DECL(b)
#endif
#if AB_N > 2
AB_DECL(c)
#endif

typedef struct {
  const char *tag;
  void *(*setup)(int, int);
  uint64_t (*cycles)(void *, int, int);
  void (*fingerprint)(void *, char *, size_t);
} ab_build;

static const ab_build builds[AB_N] = {
  {"a", a_ab_setup, a_ab_cycles, a_ab_fingerprint},
#if AB_N > 1
  {"b", b_ab_setup, b_ab_cycles, b_ab_fingerprint},
#endif
#if AB_N > 2
  {"c", c_ab_setup, c_ab_cycles, c_ab_fingerprint},
#endif
};

static double cpu_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp_double(const void *x, const void *y)
{
  double a = *(const double *)x, b = *(const double *)y;
  return (a > b) - (a < b);
}

/* The fingerprints of all builds: whether the positions agree (the trajectories must) and
 * the cached energies (they may differ by rounding across a re-baseline of the cache's
 * arithmetic, e.g. the O(1) displacement: docs/model.md).  Returns 0 when positions differ. */
static int same_state(void *const *h, const char *when)
{
  char f[AB_N][128];
  int same_x = 1, same_e = 1;
  for (int i = 0; i < AB_N; i++) {
    builds[i].fingerprint(h[i], f[i], sizeof f[i]);
    const char *e0 = strstr(f[0], " e="), *ei = strstr(f[i], " e=");
    if (strncmp(f[i], f[0], (size_t)(ei - f[i])) != 0) same_x = 0;
    if (strcmp(ei, e0) != 0) same_e = 0;
  }
  printf("state %s: positions %s, cached energies %s", when,
         same_x ? "identical" : "DIFFERENT", same_e ? "identical" : "differ");
  for (int i = 0; i < AB_N; i++) printf("  %s: %s", builds[i].tag, f[i]);
  printf("\n");
  return same_x;
}

int main(int argc, char **argv)
{
  if (argc != 6) {
    fprintf(stderr, "usage: ab_main COPIES BASE_CYCLES mix|disp CYCLES_PER_BLOCK ROUNDS\n");
    return 2;
  }
  const int copies = atoi(argv[1]), base_cycles = atoi(argv[2]);
  const int mode = strcmp(argv[3], "disp") == 0 ? 1 : 0;
  const int cycles = atoi(argv[4]), rounds = atoi(argv[5]);
  if (copies < 1 || base_cycles < 0 || cycles < 1 || rounds < 1 ||
      (strcmp(argv[3], "mix") != 0 && strcmp(argv[3], "disp") != 0)) {
    fprintf(stderr, "ab_main: COPIES >= 1, BASE_CYCLES >= 0, mode mix or disp, "
                    "CYCLES_PER_BLOCK >= 1, ROUNDS >= 1\n");
    return 2;
  }
  void *h[AB_N];
  for (int i = 0; i < AB_N; i++) h[i] = builds[i].setup(copies, base_cycles);
#ifdef AB_ONE
  (void)rounds;
  uint64_t n = builds[0].cycles(h[0], mode, cycles);
  char f[128];
  builds[0].fingerprint(h[0], f, sizeof f);
  printf("attempts %llu  %s\n", (unsigned long long)n, f);
  return 0;
#else
  int ok = same_state(h, "after setup");
  for (int i = 0; i < AB_N; i++) builds[i].cycles(h[i], mode, cycles); /* warm-up block */
  double ns[AB_N][rounds], q[AB_N][rounds];
  for (int r = 0; r < rounds; r++) {
    for (int j = 0; j < AB_N; j++) {
      const int i = (r + j) % AB_N; /* rotate which build goes first */
      double t0 = cpu_now();
      uint64_t n = builds[i].cycles(h[i], mode, cycles);
      ns[i][r] = 1e9 * (cpu_now() - t0) / (double)n;
    }
    printf("round %2d:", r + 1);
    for (int i = 0; i < AB_N; i++) printf("  %s %7.1f ns", builds[i].tag, ns[i][r]);
    for (int i = 1; i < AB_N; i++) {
      q[i][r] = ns[i][r] / ns[0][r];
      printf("  %s/a %.3f", builds[i].tag, q[i][r]);
    }
    printf("\n");
    fflush(stdout);
  }
  ok &= same_state(h, "after the rounds");
  for (int i = 1; i < AB_N; i++) {
    qsort(q[i], (size_t)rounds, sizeof q[i][0], cmp_double);
    printf("%s/a (CPU time per attempt, %s, %d rounds): median %.3f, range %.3f-%.3f\n",
           builds[i].tag, mode ? "displacements" : "move mix", rounds, q[i][rounds / 2],
           q[i][0], q[i][rounds - 1]);
  }
  return ok ? 0 : 1;
#endif
}
