#include "params_msg.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "end_of_run.h"

int analysis_config_from_msg(const epi_params_t *msg, epi_config *cfg, char *err, size_t errlen)
{
  char e[512];
  epi_config_init(cfg);
  if (msg->config_yaml && msg->config_yaml[0] &&
      epi_config_load_string(cfg, msg->config_yaml, "PARAMS.config_yaml", e, sizeof e)) {
    snprintf(err, errlen, "PARAMS revision %d: %s", msg->revision, e);
    return -1;
  }
  for (int i = 0; i < msg->n; i++) {
    const epi_config_key *k = epi_config_key_find(msg->name[i]);
    /* numbers only: enums and booleans come with their names in the YAML */
    if (!k || (k->type != EPI_CFG_DOUBLE && k->type != EPI_CFG_INT && k->type != EPI_CFG_LONG))
      continue;
    char text[64];
    snprintf(text, sizeof text, "%.17g", msg->value[i]);
    if (epi_config_set_text(cfg, msg->name[i], text, 0, "PARAMS", e, sizeof e)) {
      snprintf(err, errlen, "PARAMS revision %d: %s", msg->revision, e);
      return -1;
    }
  }
  return 0;
}

int analysis_params_end(const epi_params_t *msg, int64_t *seq_last, int64_t *published, char *err,
                        size_t errlen)
{
  const char *names[2] = {EPI_END_STATE_SEQ_LAST, EPI_END_STATES_PUBLISHED};
  double v[2] = {0, 0};
  int have[2] = {0, 0};
  for (int i = 0; i < msg->n; i++)
    for (int q = 0; q < 2; q++)
      if (!strcmp(msg->name[i], names[q])) v[q] = msg->value[i], have[q] = 1;
  if (!have[0] && !have[1]) return 0;
  for (int q = 0; q < 2; q++) {
    if (!have[q]) {
      snprintf(err, errlen, "PARAMS revision %d: %s without %s: both or neither", msg->revision,
               names[!q], names[q]);
      return -1;
    }
    /* 2^53: exact as a double; seq_last may be -1 (no STATE published) */
    const double lo = q == 0 ? -1 : 0;
    if (!(v[q] == floor(v[q]) && v[q] >= lo && v[q] < 9007199254740992.0)) {
      snprintf(err, errlen, "PARAMS revision %d: %s = %.17g: a whole number from %d to 2^53 "
               "allowed", msg->revision, names[q], v[q], (int)lo);
      return -1;
    }
  }
  if (v[0] + 1 < v[1]) {
    snprintf(err, errlen, "PARAMS revision %d: %s = %.17g with %s = %.17g: more states than "
             "sequence numbers up to the last (%s >= %s - 1 allowed)", msg->revision, names[0], v[0],
             names[1], v[1], names[0], names[1]);
    return -1;
  }
  *seq_last = (int64_t)v[0];
  *published = (int64_t)v[1];
  return 1;
}
