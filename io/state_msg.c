/* state_msg.c - the tissue state as an epi_state_t message, and back. */
#include "state_msg.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "energy.h"

int epi_state_msg_fill(epi_state_t *msg, const epi_mesh *m, const epi_substrate *sub,
                       int with_contours, const char *run_id, int64_t seq, int64_t cycle,
                       int32_t param_revision, double energy)
{
  memset(msg, 0, sizeof *msg);
  msg->run_id = (char *)run_id;
  msg->instance = (char *)""; /* the publisher sets its own */
  msg->seq = seq;
  msg->cycle = cycle;
  msg->param_revision = param_revision;
  msg->boundary = (int8_t)m->box.kind;
  msg->box_lx = m->box.lx;
  msg->box_ly = m->box.ly;
  msg->energy = energy;
  double total_area = 0.0;
  for (size_t c = 0; c < m->nc; c++) total_area += m->cell[c].area;
  msg->height = total_area > 0.0 ? (double)m->nc * 1.0 / total_area : 0.0;

  const size_t nv = m->nv, nc = m->nc;
  size_t ring_len = 0;
  for (size_t c = 0; c < nc; c++) ring_len += m->cell[c].n;
  msg->nv = (int32_t)nv;
  msg->nc = (int32_t)nc;
  msg->ring_len = (int32_t)ring_len;
  msg->vx = malloc((nv ? nv : 1) * sizeof *msg->vx);
  msg->vy = malloc((nv ? nv : 1) * sizeof *msg->vy);
  msg->cell_nv = malloc((nc ? nc : 1) * sizeof *msg->cell_nv);
  msg->ring_offset = malloc((nc ? nc : 1) * sizeof *msg->ring_offset);
  msg->ring = malloc((ring_len ? ring_len : 1) * sizeof *msg->ring);
  double **cellarr[] = {&msg->apical_x, &msg->apical_y, &msg->area, &msg->perimeter,
                        &msg->cell_energy, &msg->J, &msg->K};
  for (size_t k = 0; k < sizeof cellarr / sizeof *cellarr; k++)
    *cellarr[k] = malloc((nc ? nc : 1) * sizeof(double));
  int bad = !msg->vx || !msg->vy || !msg->cell_nv || !msg->ring_offset || !msg->ring;
  for (size_t k = 0; k < sizeof cellarr / sizeof *cellarr; k++) bad |= !*cellarr[k];
  if (bad) {
    epi_state_msg_release(msg);
    return EPI_ENOMEM;
  }
  for (size_t v = 0; v < nv; v++) {
    msg->vx[v] = m->vxy[2 * v];
    msg->vy[v] = m->vxy[2 * v + 1];
  }
  size_t off = 0;
  for (size_t c = 0; c < nc; c++) {
    msg->cell_nv[c] = m->cell[c].n;
    msg->ring_offset[c] = (int32_t)off;
    for (int k = 0; k < m->cell[c].n; k++) msg->ring[off++] = epi_mesh_ring(m, c)[k].v;
    msg->apical_x[c] = m->cell[c].ax;
    msg->apical_y[c] = m->cell[c].ay;
    msg->area[c] = m->cell[c].area;
    msg->perimeter[c] = m->cell[c].perim;
    msg->cell_energy[c] = m->cell[c].energy;
    msg->J[c] = m->cell[c].J;
    msg->K[c] = m->cell[c].K;
  }
  if (sub && m->bx) {
    msg->nb = (int32_t)nc;
    msg->basal_x = malloc((nc ? nc : 1) * sizeof(double));
    msg->basal_y = malloc((nc ? nc : 1) * sizeof(double));
    msg->traction_x = malloc((nc ? nc : 1) * sizeof(double));
    msg->traction_y = malloc((nc ? nc : 1) * sizeof(double));
    if (!msg->basal_x || !msg->basal_y || !msg->traction_x || !msg->traction_y) {
      epi_state_msg_release(msg);
      return EPI_ENOMEM;
    }
    memcpy(msg->basal_x, m->bx, nc * sizeof(double));
    memcpy(msg->basal_y, m->by, nc * sizeof(double));
    memcpy(msg->traction_x, epi_substrate_traction_x(sub), nc * sizeof(double));
    memcpy(msg->traction_y, epi_substrate_traction_y(sub), nc * sizeof(double));
    msg->m = epi_substrate_m(sub);
    if (with_contours) {
      size_t n = nc * (size_t)msg->m;
      msg->ncontour = (int32_t)n;
      msg->contour = malloc((n ? n : 1) * sizeof *msg->contour);
      if (!msg->contour) {
        epi_state_msg_release(msg);
        return EPI_ENOMEM;
      }
      const double *P = epi_substrate_rays(sub);
      for (size_t k = 0; k < n; k++) msg->contour[k] = (float)P[k];
    }
  }
  return EPI_OK;
}

void epi_state_msg_release(epi_state_t *msg)
{
  free(msg->vx);
  free(msg->vy);
  free(msg->cell_nv);
  free(msg->ring_offset);
  free(msg->ring);
  free(msg->apical_x);
  free(msg->apical_y);
  free(msg->area);
  free(msg->perimeter);
  free(msg->cell_energy);
  free(msg->J);
  free(msg->K);
  free(msg->basal_x);
  free(msg->basal_y);
  free(msg->traction_x);
  free(msg->traction_y);
  free(msg->contour);
  free(msg->counter_name); /* the names themselves are static (mc_stats.c) */
  free(msg->counter);
  msg->run_id = NULL;
  memset(msg, 0, sizeof *msg);
}

int epi_state_msg_set_counters(epi_state_t *msg, const epi_mc_stats *st, int64_t seq_first)
{
  free(msg->counter_name);
  free(msg->counter);
  msg->ncounter = 0;
  msg->counter_name = malloc((EPI_MC_NCOUNTERS + 1) * sizeof *msg->counter_name);
  msg->counter = malloc((EPI_MC_NCOUNTERS + 1) * sizeof *msg->counter);
  if (!msg->counter_name || !msg->counter) {
    free(msg->counter_name);
    free(msg->counter);
    msg->counter_name = NULL;
    msg->counter = NULL;
    return EPI_ENOMEM;
  }
  for (int i = 0; i < EPI_MC_NCOUNTERS; i++) {
    msg->counter_name[i] = (char *)epi_mc_stats_counter_name(i);
    msg->counter[i] = (int64_t)epi_mc_stats_counter(st, i);
  }
  msg->counter_name[EPI_MC_NCOUNTERS] = (char *)EPI_STATE_COUNTER_SEQ_FIRST;
  msg->counter[EPI_MC_NCOUNTERS] = seq_first;
  msg->ncounter = EPI_MC_NCOUNTERS + 1;
  return EPI_OK;
}

int epi_state_msg_counter(const epi_state_t *msg, const char *name, int64_t *value)
{
  for (int32_t i = 0; i < msg->ncounter; i++)
    if (msg->counter_name[i] && strcmp(msg->counter_name[i], name) == 0) {
      *value = msg->counter[i];
      return 0;
    }
  return -1;
}

int epi_mc_counter_name(const char *name) { return strncmp(name, "mc.", 3) == 0; }

int epi_mc_counter_index(const char *name)
{
  for (int i = 0; i < EPI_MC_NCOUNTERS; i++)
    if (!strcmp(epi_mc_stats_counter_name(i), name)) return i;
  return -1;
}

epi_mesh *epi_state_msg_to_mesh(const epi_state_t *msg, const epi_params *p, char *err,
                                size_t errlen)
{
  if (msg->boundary < EPI_BOX_PERIODIC || msg->boundary > EPI_BOX_OPEN) {
    snprintf(err, errlen, "state seq %lld: boundary %d is not 0 (periodic), 1 (stripe) or 2 (open)",
             (long long)msg->seq, msg->boundary);
    return NULL;
  }
  if (msg->nv < 0 || msg->nc <= 0 || msg->ring_len < 3 * msg->nc) {
    snprintf(err, errlen, "state seq %lld: nv = %d, nc = %d, ring_len = %d do not describe a mesh",
             (long long)msg->seq, msg->nv, msg->nc, msg->ring_len);
    return NULL;
  }
  if ((msg->boundary != EPI_BOX_OPEN && !(msg->box_lx > 0.0)) ||
      (msg->boundary == EPI_BOX_PERIODIC && !(msg->box_ly > 0.0))) {
    snprintf(err, errlen, "state seq %lld: box %g x %g is not positive in a periodic direction",
             (long long)msg->seq, msg->box_lx, msg->box_ly);
    return NULL;
  }
  epi_box box = {(epi_box_kind)msg->boundary, msg->box_lx, msg->box_ly};
  const size_t nc = (size_t)msg->nc, nv = (size_t)msg->nv;
  /* the analysis moves vertices but never adds any; a little room all the same */
  epi_mesh *m = epi_mesh_alloc(nc, nv + 16, box);
  if (!m) {
    snprintf(err, errlen, "state seq %lld: out of memory for %zu cells", (long long)msg->seq, nc);
    return NULL;
  }
  for (size_t v = 0; v < nv; v++) epi_mesh_vertex_add(m, msg->vx[v], msg->vy[v]);
  for (size_t c = 0; c < nc; c++) {
    int n = msg->cell_nv[c];
    int32_t off = msg->ring_offset[c];
    if (n < 3 || n > EPI_MAX_SIDES || off < 0 || (int64_t)off + n > msg->ring_len) {
      snprintf(err, errlen, "state seq %lld: cell %zu has ring length %d at offset %d (ring_len %d; allowed 3..%d)",
               (long long)msg->seq, c, n, off, msg->ring_len, EPI_MAX_SIDES);
      epi_mesh_free(m);
      return NULL;
    }
    if (epi_mesh_cell_set_ring(m, c, msg->ring + off, n) != EPI_OK) {
      snprintf(err, errlen, "state seq %lld: cell %zu refers to a vertex outside 0..%zu",
               (long long)msg->seq, c, nv ? nv - 1 : 0);
      epi_mesh_free(m);
      return NULL;
    }
    m->cell[c].J = msg->J[c];
    m->cell[c].K = msg->K[c];
  }
  int rc = epi_mesh_link(m);
  if (rc != EPI_OK) {
    snprintf(err, errlen, "state seq %lld: the cell rings are not a valid polygon mesh (code %d)",
             (long long)msg->seq, rc);
    epi_mesh_free(m);
    return NULL;
  }
  if (msg->nb == msg->nc && msg->basal_x && msg->basal_y) {
    if (epi_mesh_basal_alloc(m) != EPI_OK) {
      snprintf(err, errlen, "out of memory");
      epi_mesh_free(m);
      return NULL;
    }
    memcpy(m->bx, msg->basal_x, nc * sizeof(double));
    memcpy(m->by, msg->basal_y, nc * sizeof(double));
  }
  epi_mesh_cache_refresh(m, p);
  return m;
}
