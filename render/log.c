/* log.c - walk a log's states with the parameters in force (PARAMS before each state). */
#include <lcm/eventlog.h>
#include <stdio.h>
#include <string.h>

#include "config.h"
#include "epi_params_t.h"
#include "msg_decode.h"
#include "params_msg.h"
#include "render.h"

int epi_render_log_each(const char *path, const char *prefix, epi_render_state_fn fn, void *ctx,
                        char *err, size_t errlen)
{
  char ch_state[128], ch_params[128];
  snprintf(ch_state, sizeof ch_state, "%sSTATE", prefix);
  snprintf(ch_params, sizeof ch_params, "%sPARAMS", prefix);
  lcm_eventlog_t *log = lcm_eventlog_create(path, "r");
  if (!log) {
    snprintf(err, errlen, "%s: cannot open log", path);
    return 1;
  }
  static epi_config cfg; /* large; one walk at a time */
  epi_params p;
  epi_params_set_defaults(&p);
  lcm_eventlog_event_t *ev;
  long index = 0;
  int stop = 0;
  while (!stop && (ev = lcm_eventlog_read_next_event(log)) != NULL) {
    if (strcmp(ev->channel, ch_params) == 0) {
      epi_params_t pm;
      char e[512];
      /* checked structurally; logs from before types v2 read too (io/msg_decode.h) */
      if (epi_msg_decode_params(ev->data, (size_t)ev->datalen, &pm, NULL, e, sizeof e) == 0) {
        if (analysis_config_from_msg(&pm, &cfg, e, sizeof e) == 0) p = cfg.params;
        else fprintf(stderr, "epi_render: %s: event %ld: %s (kept the previous parameters)\n",
                     path, index, e);
        epi_params_t_decode_cleanup(&pm);
      }
    } else if (strcmp(ev->channel, ch_state) == 0) {
      epi_state_t s;
      char why[300];
      if (epi_msg_decode_state(ev->data, (size_t)ev->datalen, &s, NULL, why, sizeof why)) {
        fprintf(stderr, "epi_render: %s: event %ld on %s: %s\n", path, index, ch_state, why);
      } else {
        stop = fn(&s, &p, ctx);
        epi_state_t_decode_cleanup(&s);
      }
    }
    lcm_eventlog_free_event(ev);
    index++;
  }
  lcm_eventlog_destroy(log);
  return 0;
}
