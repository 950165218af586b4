/* control_client.c - a request to sim_node and the matching of its reply (control_client.h). */
#include "control_client.h"

#include <string.h>
#include <time.h>

void epi_control_request(epi_control_t *q, const char *command, const char *name,
                         const char *run_id, const char *instance, const char *client)
{
  memset(q, 0, sizeof *q);
  q->utime = (int64_t)time(NULL) * 1000000;
  q->run_id = (char *)run_id;
  q->instance = (char *)instance;
  q->request_id = epi_control_request_id();
  q->client = (char *)client;
  q->command = (char *)command;
  q->name = (char *)(name ? name : "");
  q->value = q->path = "";
}

int epi_control_reply_matches(const epi_reply_t *r, int64_t request_id, const char *client)
{
  return r->request_id == request_id && strcmp(r->client, client) == 0;
}

int epi_control_reply_as_params(const epi_reply_t *r, epi_params_t *p)
{
  /* sim_node's get of everything: ok, the values, and the YAML (which starts with a key,
   * never with the one-line reason of a refusal) */
  if (!r->ok || !r->reason || !r->reason[0] || r->n < 1) return -1;
  memset(p, 0, sizeof *p);
  p->utime = r->utime;
  p->run_id = r->run_id;
  p->instance = r->instance;
  p->seq = -1; /* not a PARAMS message of the stream */
  p->cycle = r->cycle;
  p->revision = r->revision;
  p->n = r->n;
  p->name = r->name;
  p->value = r->value;
  p->config_yaml = r->reason;
  return 0;
}
