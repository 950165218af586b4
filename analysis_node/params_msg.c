#include "params_msg.h"

#include <stdio.h>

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
