/* control_request.c - a CONTROL request from a command and its arguments (see
 * control_request.h); shared by simctl and view_node. */
#include "control_request.h"

#include <limits.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "safe_file.h"

int epi_control_request_fill(epi_control_t *q, const char *cmd, int nargs, char *const *args,
                             char *err, size_t errlen)
{
  memset(q, 0, sizeof *q);
  q->run_id = q->instance = q->client = q->name = q->value = q->path = "";
  q->command = (char *)cmd;
  if (!strcmp(cmd, "set")) {
    if (nargs != 2) return snprintf(err, errlen, "set needs NAME VALUE"), -1;
    q->name = args[0];
    q->value = args[1];
  } else if (!strcmp(cmd, "get")) {
    if (nargs > 1) return snprintf(err, errlen, "get takes at most one NAME"), -1;
    if (nargs == 1) q->name = args[0];
  } else if (!strcmp(cmd, "step")) {
    long n;
    if (nargs != 1) return snprintf(err, errlen, "step needs N (cycles)"), -1;
    if (epi_cli_parse_long("step", args[0], 1, LONG_MAX, &n, err, errlen)) return -1;
    q->count = n;
  } else if (!strcmp(cmd, "checkpoint")) {
    if (nargs != 1 || !args[0][0]) return snprintf(err, errlen, "checkpoint needs FILE"), -1;
    /* a name, not a path: sim_node writes it in the directory its operator gave
     * (--checkpoint-dir) and checks the name again itself; this only fails early */
    if (epi_safe_name_check(args[0], err, errlen)) return -1;
    q->path = args[0];
  } else if (!strcmp(cmd, "pause") || !strcmp(cmd, "resume") || !strcmp(cmd, "stop")) {
    if (nargs != 0) return snprintf(err, errlen, "%s takes no arguments", cmd), -1;
  } else {
    return snprintf(err, errlen, "unknown command '%s'", cmd), -1;
  }
  return 0;
}

int64_t epi_control_request_id(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (((int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec) ^ ((int64_t)getpid() << 40)) &
         INT64_MAX;
}

void epi_control_client_name(const char *tool, char *buf, size_t len)
{
  char host[64] = "host";
  gethostname(host, sizeof host - 1);
  host[sizeof host - 1] = 0;
  snprintf(buf, len, "%s-%s-%ld", tool, host, (long)getpid());
}
