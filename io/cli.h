/* cli.h - command-line helpers shared by sim_node, analysis_node and simctl.
 *
 * Options are "--name VALUE" or "--name=VALUE".  --set arguments are collected in order and
 * applied to a configuration after its file is loaded (later ones win).
 */
#ifndef EPI_CLI_H
#define EPI_CLI_H

#include <stddef.h>

#include "config.h"

/* The LCM URL to use: flag (if non-empty), else the environment's LCM_DEFAULT_URL (if
 * non-empty), else NULL, which lcm_create() takes as LCM's default. */
const char *epi_cli_lcm_url(const char *flag);

/* If argv[*i] is option `name` ("--lcm-url"), store its value (from "--name=V" or the next
 * argument, advancing *i) and return 1; return 0 if it is another argument; return -1 with
 * a message in err if the value is missing. */
int epi_cli_option(int argc, char **argv, int *i, const char *name, const char **value,
                   char *err, size_t errlen);

/* The message for what getopt_long returned as '?' (unknown option) or ':' (missing value;
 * the option string must start with ':'), with opterr = 0: "unknown option '--x'" or
 * "--set: missing value". */
struct option;
void epi_cli_getopt_error(int c, const struct option *opts, char **argv, char *err,
                          size_t errlen);
/* The same message on stderr as "program: message". */
void epi_cli_getopt_report(const char *program, int c, const struct option *opts, char **argv);

/* Parse a whole decimal integer in [lo, hi]; 0 or -1 with a message naming the option. */
int epi_cli_parse_long(const char *opt, const char *text, long lo, long hi, long *v, char *err,
                       size_t errlen);

/* The --set arguments of one command line, in order (pointers into argv). */
typedef struct {
  int n, cap;
  const char **arg;
} epi_cli_sets;

void epi_cli_sets_init(epi_cli_sets *s);
int epi_cli_sets_add(epi_cli_sets *s, const char *arg);
void epi_cli_sets_free(epi_cli_sets *s);
/* Apply them in order with epi_config_set_arg; stops at the first error. */
int epi_cli_sets_apply(const epi_cli_sets *s, epi_config *cfg, char *err, size_t errlen);

#endif
