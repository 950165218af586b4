/* results.h - one run's results as named numbers: summary.yaml flattened ("polygon_fraction.6"
 * for nested maps; text values such as scene and run_id left out) and profile.csv by row.
 *
 * Nothing here knows which keys analysis_node writes: whatever it writes is gathered, so new
 * summary keys and profile columns reach the sweep tables without a change here.
 */
#ifndef EPI_SWEEP_RESULTS_H
#define EPI_SWEEP_RESULTS_H

#include <stddef.h>

/* Names in first-seen order, each with a slot index. */
typedef struct {
  size_t n, cap;
  char **name;
} epi_sweep_keys;

/* Index of name, adding it if new; -1 when out of memory. */
long epi_sweep_keys_add(epi_sweep_keys *k, const char *name);
long epi_sweep_keys_find(const epi_sweep_keys *k, const char *name);
void epi_sweep_keys_free(epi_sweep_keys *k);

/* A list of (key index, value). */
typedef struct {
  size_t n, cap;
  long *key;
  double *value;
} epi_sweep_values;

int epi_sweep_values_add(epi_sweep_values *v, long key, double value);
void epi_sweep_values_free(epi_sweep_values *v);

/* Read DIR/summary.yaml into out, naming keys in keys.  0, or -1 with a message. */
int epi_sweep_summary_read(const char *path, epi_sweep_keys *keys, epi_sweep_values *out,
                           char *err, size_t errlen);

/* Read a CSV of numbers with a header line (profile.csv): rows[r] gets the values of line r
 * (columns named in keys; the column `row` included); *nrows the count.  0 or -1. */
int epi_sweep_csv_read(const char *path, epi_sweep_keys *keys, epi_sweep_values **rows,
                       size_t *nrows, char *err, size_t errlen);

#endif
