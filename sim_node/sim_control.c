/* sim_control.c - <prefix>CONTROL requests and <prefix>REPLY answers (see sim_control.h). */
#include "sim_control.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "energy.h"
#include "energy_bound.h"
#include "epi_control_t.h"
#include "epi_reply_t.h"
#include "sim_checkpoint.h"
#include "msg_decode.h"

struct sim_control {
  sim_run *r;
  lcm_t *lcm;
  lcm_subscription_t *sub;
  char chan_control[EPI_CONFIG_PREFIX_LEN + 16];
  char chan_reply[EPI_CONFIG_PREFIX_LEN + 16];
  int paused;
  int64_t steps_left; /* > 0: cycles to run before pausing again */
  int stop;
  int64_t seq_reply;
  sim_control_counts n;
  /* where `checkpoint NAME` writes: the operator's --checkpoint-dir (-1: nowhere) */
  int ckpt_dirfd;
  char ckpt_dir[1024];
  int ckpt_flags;
  /* the request being handled (on_control), and the requests answered (a ring) */
  const void *req_bytes;
  unsigned req_len;
  struct {
    void *req, *reply;
    unsigned req_len, reply_len;
  } answered[SIM_CONTROL_REMEMBER];
  int answered_next;
};

static int64_t wall_utime(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

/* ---- the reply -------------------------------------------------------------------------- */

typedef struct {
  int ok;
  char reason[1200];
  char *text; /* malloc'ed; when set, the reply's reason (a `get` of everything: YAML) */
  int n, cap;
  char **name;
  double *value;
} answer;

static void answer_value(answer *a, const char *name, double v)
{
  if (a->n == a->cap) {
    int cap = a->cap ? 2 * a->cap : 64;
    char **nn = realloc(a->name, (size_t)cap * sizeof *nn);
    if (nn) a->name = nn;
    double *nv = realloc(a->value, (size_t)cap * sizeof *nv);
    if (nv) a->value = nv;
    if (!nn || !nv) return; /* the reply then lists fewer values; reason says how many */
    a->cap = cap;
  }
  char *s = strdup(name);
  if (!s) return;
  a->name[a->n] = s;
  a->value[a->n++] = v;
}

static void answer_free(answer *a)
{
  for (int i = 0; i < a->n; i++) free(a->name[i]);
  free(a->name);
  free(a->value);
  free(a->text);
}

/* Keep the request being handled and its encoded reply (taken over) in the ring. */
static void remember_answer(sim_control *c, void *reply, unsigned reply_len)
{
  void *req = c->req_bytes ? malloc(c->req_len) : NULL;
  if (!req) {
    free(reply);
    return;
  }
  memcpy(req, c->req_bytes, c->req_len);
  int k = c->answered_next;
  free(c->answered[k].req);
  free(c->answered[k].reply);
  c->answered[k].req = req;
  c->answered[k].req_len = c->req_len;
  c->answered[k].reply = reply;
  c->answered[k].reply_len = reply_len;
  c->answered_next = (k + 1) % SIM_CONTROL_REMEMBER;
}

/* A request answered before, byte for byte: send its reply again. 1 if it was one. */
static int answer_again(sim_control *c, const void *req, unsigned len)
{
  for (int k = 0; k < SIM_CONTROL_REMEMBER; k++)
    if (c->answered[k].req && c->answered[k].req_len == len &&
        memcmp(c->answered[k].req, req, len) == 0) {
      c->n.repeats++;
      if (lcm_publish(c->lcm, c->chan_reply, c->answered[k].reply, c->answered[k].reply_len) != 0)
        c->n.reply_failures++;
      return 1;
    }
  return 0;
}

static void send_reply(sim_control *c, const epi_control_t *req, const answer *a)
{
  epi_reply_t rep;
  memset(&rep, 0, sizeof rep);
  rep.utime = wall_utime();
  rep.run_id = c->r->run_id;
  rep.instance = c->r->instance;
  rep.seq = c->seq_reply;
  rep.request_id = req->request_id;
  rep.client = req->client;
  rep.ok = a->ok;
  rep.reason = a->text ? a->text : (char *)a->reason;
  rep.revision = c->r->revision;
  rep.cycle = c->r->cycle;
  rep.paused = c->paused && c->steps_left == 0;
  rep.n = a->n;
  rep.name = a->name;
  rep.value = a->value;
  int len = epi_reply_t_encoded_size(&rep);
  void *buf = len > 0 ? malloc((size_t)len) : NULL;
  if (!buf || epi_reply_t_encode(buf, 0, len, &rep) != len ||
      lcm_publish(c->lcm, c->chan_reply, buf, (unsigned)len) != 0) {
    c->n.reply_failures++;
    free(buf);
    return;
  }
  c->seq_reply++;
  remember_answer(c, buf, (unsigned)len);
}

/* Shortest %g that reads back to the same double. */
static void fmt_double(double v, char *buf, size_t len)
{
  for (int prec = 6; prec <= 17; prec++) {
    snprintf(buf, len, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) break;
  }
}

/* ---- per-cell values: cells.<id>.J / cells.<id>.K ------------------------------------- */

/* "cells.<id>.J" -> id and 'J'; 0 if key is not of that form. */
static int parse_cell_key(const char *key, long *id, char *which)
{
  if (strncmp(key, "cells.", 6) != 0) return 0;
  const char *p = key + 6;
  if (!isdigit((unsigned char)*p)) return -1;
  char *end;
  *id = strtol(p, &end, 10);
  if (end[0] != '.' || (end[1] != 'J' && end[1] != 'K') || end[2] != 0) return -1;
  *which = end[1];
  return 1;
}

/* The J, K of cell `cell` from the defaults and the overrides in order (the rule of
 * epi_override_apply, as sim_run_set and the scene builder). */
static void cell_recompute(sim_run *r, int cell)
{
  double J = r->cfg.params.J, K = r->cfg.params.K;
  for (int k = 0; k < r->cfg.scene.n_overrides; k++) {
    const epi_override *o = &r->cfg.scene.overrides[k];
    for (int q = 0; q < r->override_n[k]; q++) {
      if (r->override_cells[k][q] == cell) epi_override_apply(o, &J, &K);
    }
  }
  r->mesh->cell[cell].J = J;
  r->mesh->cell[cell].K = K;
}

/* A live per-cell value becomes an override {ids: [id], J|K: value} appended to the
 * configuration (or updating the single-cell override of that cell), so that it survives
 * a later change of params.J / params.K, appears in PARAMS' config_yaml, and is saved by a
 * checkpoint with the rest of the overrides. */
static int set_cell(sim_run *r, long id, char which, const char *key, const char *value,
                    char *err, size_t errlen)
{
  if (id < 0 || (size_t)id >= r->mesh->nc) {
    snprintf(err, errlen, "key '%s': cell %ld does not exist, the run has cells 0 to %zu", key,
             id, r->mesh->nc - 1);
    return EPI_EINVAL;
  }
  /* type and range: those of params.J / params.K */
  epi_config *next = malloc(sizeof *next);
  if (!next) return snprintf(err, errlen, "out of memory"), EPI_ENOMEM;
  *next = r->cfg;
  const char *dkey = which == 'J' ? "params.J" : "params.K";
  char msg[800];
  if (epi_config_set_text(next, dkey, value, 1, NULL, msg, sizeof msg)) {
    const char *rest = strstr(msg, "': ");
    snprintf(err, errlen, "key '%s'%s", key, rest ? rest + 1 : msg);
    free(next);
    return EPI_EINVAL;
  }
  double v = which == 'J' ? next->params.J : next->params.K;
  *next = r->cfg;
  int slot = -1;
  for (int k = 0; k < next->scene.n_overrides; k++) {
    const epi_override *o = &next->scene.overrides[k];
    if (r->override_n[k] == 1 && r->override_cells[k][0] == id && o->center <= 0) slot = k;
  }
  if (slot < 0) {
    if (next->scene.n_overrides == EPI_MAX_OVERRIDES) {
      snprintf(err, errlen, "key '%s': the run already has %d overrides, the most it can hold",
               key, EPI_MAX_OVERRIDES);
      free(next);
      return EPI_EINVAL;
    }
    slot = next->scene.n_overrides++;
    memset(&next->scene.overrides[slot], 0, sizeof next->scene.overrides[slot]);
    next->scene.overrides[slot].n_ids = 1;
    next->scene.overrides[slot].ids[0] = (int)id;
  }
  epi_override *o = &next->scene.overrides[slot];
  if (which == 'J') {
    o->has_J = 1, o->J = v, o->has_J_scale = 0;
  } else {
    o->has_K = 1, o->K = v, o->has_K_scale = 0;
  }
  snprintf(next->override_src[slot], sizeof next->override_src[slot], "set %s=%s at cycle %lld",
           key, value, (long long)r->cycle);
  if (epi_config_finalize(next, err, errlen)) {
    free(next);
    return EPI_EINVAL;
  }
  /* the run as it was, in case the value leaves the energy unbounded below */
  epi_config *prev = malloc(sizeof *prev);
  if (!prev) return free(next), snprintf(err, errlen, "out of memory"), EPI_ENOMEM;
  *prev = r->cfg;
  int prev_n = r->override_n[slot], prev_c = r->override_cells[slot][0];
  r->cfg = *next;
  free(next);
  r->override_n[slot] = 1;
  r->override_cells[slot][0] = (int)id;
  cell_recompute(r, (int)id);
  size_t ua, ub;
  if (epi_energy_unbounded(r->mesh, &ua, &ub)) {
    r->cfg = *prev;
    r->override_n[slot] = prev_n;
    r->override_cells[slot][0] = prev_c;
    cell_recompute(r, (int)id);
    free(prev);
    snprintf(err, errlen, "key '%s': %s would leave the energy unbounded below (cells %zu and "
             "%zu would both have K = 0 and J > 0 across a junction; allowed: K > 0 on one side "
             "of every junction, or J = 0)", key, value, ua, ub);
    return EPI_EINVAL;
  }
  free(prev);
  epi_mesh_cache_refresh(r->mesh, &r->cfg.params);
  r->revision++;
  return EPI_OK;
}

/* ---- commands ----------------------------------------------------------------------- */

static void do_set(sim_control *c, const epi_control_t *q, answer *a)
{
  sim_run *r = c->r;
  char err[1024], before[64] = "", after[64] = "";
  long id;
  char which;
  int cell = parse_cell_key(q->name, &id, &which);
  int rc;
  if (cell < 0) {
    snprintf(a->reason, sizeof a->reason, "key '%s': expected cells.ID.J or cells.ID.K",
             q->name);
    return;
  }
  if (cell) {
    if (id >= 0 && (size_t)id < r->mesh->nc)
      fmt_double(which == 'J' ? r->mesh->cell[id].J : r->mesh->cell[id].K, before, sizeof before);
    rc = set_cell(r, id, which, q->name, q->value, err, sizeof err);
    if (!rc) fmt_double(which == 'J' ? r->mesh->cell[id].J : r->mesh->cell[id].K, after, sizeof after);
  } else {
    epi_config_get_text(&r->cfg, q->name, before, sizeof before);
    rc = sim_run_set(r, q->name, q->value, err, sizeof err);
    if (!rc) epi_config_get_text(&r->cfg, q->name, after, sizeof after);
  }
  if (rc) {
    snprintf(a->reason, sizeof a->reason, "%s", err);
    return;
  }
  a->ok = 1;
  snprintf(a->reason, sizeof a->reason, "%s = %s (was %s) from cycle %lld, revision %d", q->name,
           after, before, (long long)r->cycle, r->revision);
  char perr[512];
  if (sim_run_publish_params(r, perr, sizeof perr))
    fprintf(stderr, "sim_node: after set %s: %s\n", q->name, perr);
}

static void do_get(sim_control *c, const epi_control_t *q, answer *a)
{
  sim_run *r = c->r;
  long id;
  char which;
  int cell = parse_cell_key(q->name, &id, &which);
  if (cell) {
    if (cell < 0 || id < 0 || (size_t)id >= r->mesh->nc) {
      snprintf(a->reason, sizeof a->reason, "key '%s': no such cell value (cells 0 to %zu, "
               "J or K)", q->name, r->mesh->nc - 1);
      return;
    }
    double v = which == 'J' ? r->mesh->cell[id].J : r->mesh->cell[id].K;
    char text[40];
    fmt_double(v, text, sizeof text);
    answer_value(a, q->name, v);
    a->ok = 1;
    snprintf(a->reason, sizeof a->reason, "%s = %s", q->name, text);
    return;
  }
  if (q->name[0]) {
    const epi_config_key *k = epi_config_key_find(q->name);
    if (!k) {
      snprintf(a->reason, sizeof a->reason, "unknown key '%s' (sim_node --help-config lists "
               "them; per-cell values are cells.ID.J / cells.ID.K)", q->name);
      return;
    }
    char text[EPI_CONFIG_URL_LEN];
    epi_config_key_text(&r->cfg, k, text, sizeof text);
    if (epi_config_key_is_numeric(k)) answer_value(a, k->path, epi_config_key_number(&r->cfg, k));
    a->ok = 1;
    snprintf(a->reason, sizeof a->reason, "%s = %s", k->path, text);
    return;
  }
  /* everything: the numeric keys, then the per-cell values that differ (as PARAMS) */
  size_t i = 0;
  const epi_config_key *k;
  while ((k = epi_config_next_numeric(&i))) answer_value(a, k->path, epi_config_key_number(&r->cfg, k));
  char name[48];
  for (size_t cc = 0; cc < r->mesh->nc; cc++) {
    if (r->mesh->cell[cc].J != r->cfg.params.J) {
      snprintf(name, sizeof name, "cells.%zu.J", cc);
      answer_value(a, name, r->mesh->cell[cc].J);
    }
    if (r->mesh->cell[cc].K != r->cfg.params.K) {
      snprintf(name, sizeof name, "cells.%zu.K", cc);
      answer_value(a, name, r->mesh->cell[cc].K);
    }
  }
  /* and the effective configuration as YAML, the text keys and choices by name included,
   * so that `simctl get > p.yaml` is a configuration sim_node takes */
  char yerr[256];
  a->text = epi_config_to_yaml(&r->cfg, yerr, sizeof yerr);
  if (!a->text) {
    snprintf(a->reason, sizeof a->reason, "cannot write the configuration: %s", yerr);
    return;
  }
  a->ok = 1;
}

/* The bus names a file in the operator's directory; it never chooses where to write. */
static void do_checkpoint(sim_control *c, const epi_control_t *q, answer *a)
{
  char err[1024];
  size_t bytes = 0;
  if (c->ckpt_dirfd < 0) {
    snprintf(a->reason, sizeof a->reason, "checkpoint refused: this run has no checkpoint "
             "directory (start sim_node with --checkpoint-dir DIR)");
  } else if (!q->path[0]) {
    snprintf(a->reason, sizeof a->reason, "checkpoint needs a NAME (a file name in %s)",
             c->ckpt_dir);
  } else if (epi_safe_name_check(q->path, err, sizeof err)) {
    snprintf(a->reason, sizeof a->reason, "checkpoint refused: %s; it is written in the run's "
             "checkpoint directory", err);
  } else if (sim_run_checkpoint_at(c->r, c->ckpt_dirfd, c->ckpt_dir, q->path, c->ckpt_flags,
                                   &bytes, err, sizeof err)) {
    snprintf(a->reason, sizeof a->reason, "checkpoint not written: %s", err);
  } else {
    a->ok = 1;
    snprintf(a->reason, sizeof a->reason, "checkpoint of cycle %lld written to %s/%s (%zu bytes)",
             (long long)c->r->cycle, c->ckpt_dir, q->path, bytes);
  }
}

static void handle(sim_control *c, const epi_control_t *q)
{
  sim_run *r = c->r;
  answer a;
  memset(&a, 0, sizeof a);
  const char *cmd = q->command;
  if (!q->run_id[0]) {
    /* the refusal still names the run, so a client can learn the id and ask again */
    snprintf(a.reason, sizeof a.reason, "request without a run id refused: address this run "
             "by its id '%s' (simctl --run-id %s)", r->run_id, r->run_id);
  } else if (!strcmp(cmd, "set")) {
    if (!q->name[0])
      snprintf(a.reason, sizeof a.reason, "set needs a NAME (e.g. params.K)");
    else
      do_set(c, q, &a);
  } else if (!strcmp(cmd, "get")) {
    do_get(c, q, &a);
  } else if (!strcmp(cmd, "pause")) {
    a.ok = 1;
    snprintf(a.reason, sizeof a.reason, "%s at cycle %lld",
             c->paused && !c->steps_left ? "already paused" : "paused", (long long)r->cycle);
    c->paused = 1;
    c->steps_left = 0;
  } else if (!strcmp(cmd, "resume")) {
    a.ok = 1;
    snprintf(a.reason, sizeof a.reason, "%s at cycle %lld",
             c->paused ? "resumed" : "already running", (long long)r->cycle);
    c->paused = 0;
    c->steps_left = 0;
  } else if (!strcmp(cmd, "step")) {
    if (q->count < 1) {
      snprintf(a.reason, sizeof a.reason, "step %lld: the number of cycles must be >= 1",
               (long long)q->count);
    } else {
      a.ok = 1;
      c->paused = 1;
      c->steps_left = q->count;
      snprintf(a.reason, sizeof a.reason, "stepping %lld cycles from cycle %lld, then paused",
               (long long)q->count, (long long)r->cycle);
    }
  } else if (!strcmp(cmd, "checkpoint")) {
    do_checkpoint(c, q, &a);
  } else if (!strcmp(cmd, "stop")) {
    a.ok = 1;
    c->stop = 1;
    snprintf(a.reason, sizeof a.reason, "stopping at cycle %lld", (long long)r->cycle);
  } else {
    snprintf(a.reason, sizeof a.reason, "unknown command '%.64s' (set, get, pause, resume, step, "
             "checkpoint, stop)", cmd);
  }
  c->n.requests++;
  if (!a.ok) c->n.refused++;
  send_reply(c, q, &a);
  answer_free(&a);
}

static void on_control(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
  sim_control *c = user;
  if (answer_again(c, rbuf->data, rbuf->data_size)) return;
  /* checked structurally, v1 requests (an older simctl) read as v2 */
  epi_control_t q;
  if (epi_msg_decode_control(rbuf->data, rbuf->data_size, &q, NULL, NULL, 0)) {
    c->n.undecodable++;
    return;
  }
  /* addressed by run id and, when the request names one, by instance: of two processes
   * with one run id (a resumed run beside the old one) only the one named obeys */
  if (q.run_id[0] && strcmp(q.run_id, c->r->run_id) != 0)
    c->n.other_run++;
  else if (q.instance[0] && strcmp(q.instance, c->r->instance) != 0)
    c->n.other_instance++;
  else {
    c->req_bytes = rbuf->data;
    c->req_len = rbuf->data_size;
    handle(c, &q);
    c->req_bytes = NULL;
  }
  epi_control_t_decode_cleanup(&q);
}

/* ---- the raw subscription ------------------------------------------------------------ */

sim_control *sim_control_alloc(sim_run *r, lcm_t *lcm, char *err, size_t errlen)
{
  sim_control *c = calloc(1, sizeof *c);
  if (!c) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  c->r = r;
  c->lcm = lcm;
  c->ckpt_dirfd = -1;
  snprintf(c->chan_control, sizeof c->chan_control, "%sCONTROL", r->cfg.lcm.prefix);
  snprintf(c->chan_reply, sizeof c->chan_reply, "%sREPLY", r->cfg.lcm.prefix);
  /* raw subscription: the bytes are checked before the generated decoder sees them */
  lcm_subscription_t *s = lcm_subscribe(lcm, c->chan_control, on_control, c);
  if (!s) {
    snprintf(err, errlen, "cannot subscribe to %s", c->chan_control);
    free(c);
    return NULL;
  }
  lcm_subscription_set_queue_capacity(s, SIM_CONTROL_QUEUE);
  c->sub = s;
  return c;
}

void sim_control_free(sim_control *c)
{
  if (!c) return;
  lcm_unsubscribe(c->lcm, c->sub);
  for (int k = 0; k < SIM_CONTROL_REMEMBER; k++) {
    free(c->answered[k].req);
    free(c->answered[k].reply);
  }
  free(c);
}

int sim_control_boundary(sim_control *c, volatile sig_atomic_t *interrupt)
{
  /* what has arrived, bounded so that a flood cannot hold the run */
  for (int i = 0; i < SIM_CONTROL_MAX_PER_BOUNDARY && !c->stop; i++)
    if (lcm_handle_timeout(c->lcm, 0) <= 0) break;
  /* paused: wait for requests (100 ms slices, so signals are seen) */
  while (c->paused && c->steps_left == 0 && !c->stop && !*interrupt)
    lcm_handle_timeout(c->lcm, 100);
  return c->stop;
}

void sim_control_set_checkpoint_dir(sim_control *c, int dirfd, const char *dir, int replace)
{
  c->ckpt_dirfd = dirfd;
  snprintf(c->ckpt_dir, sizeof c->ckpt_dir, "%s", dir);
  c->ckpt_flags = replace ? EPI_SAFE_REPLACE : 0;
}

void sim_control_set_paused(sim_control *c, int paused)
{
  c->paused = paused;
  c->steps_left = 0;
}

void sim_control_cycle_done(sim_control *c)
{
  if (c->steps_left > 0) c->steps_left--;
}

sim_control_counts sim_control_get_counts(const sim_control *c) { return c->n; }

void sim_control_print_counts(const sim_control *c, FILE *f)
{
  fprintf(f, "sim_node: control: %lld requests (%lld refused), %lld malformed messages ignored, "
          "%lld for other runs ignored, %lld for other instances of this run ignored, "
          "%lld repeats answered again%s\n",
          (long long)c->n.requests, (long long)c->n.refused, (long long)c->n.undecodable,
          (long long)c->n.other_run, (long long)c->n.other_instance, (long long)c->n.repeats,
          c->n.reply_failures ? ", some replies could not be published" : "");
}
