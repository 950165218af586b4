#include "control_client.h"

#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

int64_t epi_control_fresh_id(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (((int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec) ^ ((int64_t)getpid() << 40)) &
         INT64_MAX;
}

void epi_control_client_name(char *buf, size_t len, const char *program)
{
  char host[64] = "host";
  gethostname(host, sizeof host - 1);
  host[sizeof host - 1] = 0;
  snprintf(buf, len, "%s-%s-%ld", program, host, (long)getpid());
}

void epi_control_request(epi_control_t *q, const char *command, const char *name,
                         const char *run_id, const char *instance, const char *client)
{
  memset(q, 0, sizeof *q);
  q->utime = (int64_t)time(NULL) * 1000000;
  q->run_id = (char *)run_id;
  q->instance = (char *)instance;
  q->request_id = epi_control_fresh_id();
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
