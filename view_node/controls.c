/* controls.c - a control for every live key of the configuration schema
 * (io/config_schema.c), as rqt_reconfigure gives a node's parameters: a slider over the
 * key's range (numbers whose range a slider can span), an entry with the value in force
 * (any text: sim_node is the one that validates), a check box for a boolean, a choice for
 * an enum; and the reply to the last change beside it.  A change goes out as simctl's
 * `set NAME VALUE` (window.c, io/control_request.h).  The values in force come from the
 * run's PARAMS: a control the user is not editing follows them, and a refused value
 * springs back to them. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "window.h"

/* Sliders only where a pixel is still a useful step: wider integer ranges (counts of
 * cycles, up to 1e15) get the entry alone, with the range in its tooltip. */
#define SLIDER_MAX_INT_RANGE 1e6

struct epi_view_row {
  epi_view_window *w;
  const epi_config_key *key;
  epi_view_sender s;
  GtkWidget *name, *slider, *entry, *check, *combo;
  int updating; /* set while the widgets are set from the values in force (no sending) */
  int dirty;    /* the user changed the entry and has not sent it yet */
  guint debounce;
};

static int has_slider(const epi_config_key *k)
{
  if (k->type == EPI_CFG_DOUBLE) return isfinite(k->min) && isfinite(k->max) && k->max > k->min;
  if (k->type == EPI_CFG_INT || k->type == EPI_CFG_LONG)
    return k->max - k->min <= SLIDER_MAX_INT_RANGE;
  return 0;
}

static void send_text(epi_view_row *r, const char *text)
{
  char name[128], value[128];
  snprintf(name, sizeof name, "%s", r->key->path);
  snprintf(value, sizeof value, "%s", text);
  char *args[] = {name, value};
  r->dirty = 0;
  epi_view_send(r->w, &r->s, "set", 2, args);
}

/* The widgets of a row from the value in force. */
static void show_in_force(epi_view_row *r)
{
  const epi_view_window *w = r->w;
  if (!w->have_cfg) return;
  char text[128];
  epi_config_key_text(&w->cfg, r->key, text, sizeof text);
  double v = epi_config_key_number(&w->cfg, r->key);
  r->updating = 1;
  if (r->entry) gtk_entry_set_text(GTK_ENTRY(r->entry), text);
  if (r->slider) gtk_range_set_value(GTK_RANGE(r->slider), v);
  if (r->check) gtk_toggle_button_set_active(GTK_TOGGLE_BUTTON(r->check), v != 0);
  if (r->combo) gtk_combo_box_set_active(GTK_COMBO_BOX(r->combo), (int)v);
  r->updating = 0;
  r->dirty = 0;
}

void epi_view_controls_in_force(epi_view_window *w)
{
  for (int i = 0; i < w->nrows; i++) {
    epi_view_row *r = &w->rows[i];
    if (!r->dirty && !r->s.pending) show_in_force(r);
  }
}

int epi_view_controls_reply(epi_view_window *w, const epi_view_reply *rep)
{
  for (int i = 0; i < w->nrows; i++) {
    epi_view_row *r = &w->rows[i];
    if (r->s.pending != rep->request_id) continue;
    r->s.pending = 0;
    char text[1200];
    snprintf(text, sizeof text, "%s: %s", rep->ok ? "ok" : "refused", rep->reason);
    epi_view_label_set(r->s.reply, rep->ok, text);
    /* the value in force now: unchanged when refused (spring back); when accepted, the
     * PARAMS of the new revision shows it (now, if it came before the reply) */
    w->have_cfg = w->bus.params(w->bus.ctx, &w->cfg, &w->revision);
    int back = !rep->ok || w->revision >= rep->revision;
    if (back) show_in_force(r);
    char shown[128] = "";
    if (back && w->have_cfg) epi_config_key_text(&w->cfg, r->key, shown, sizeof shown);
    fprintf(stderr, "view_node: %s: %s%s%s\n", r->s.what, text,
            back && !rep->ok ? "; back to " : "", back && !rep->ok ? shown : "");
    return 1;
  }
  return 0;
}

/* ---- the user's changes ------------------------------------------------------------------ */

static void on_entry_activate(GtkEntry *e, gpointer u)
{
  epi_view_row *r = u;
  send_text(r, gtk_entry_get_text(e));
}

static void on_entry_changed(GtkEditable *e, gpointer u)
{
  epi_view_row *r = u;
  if (!r->updating) r->dirty = 1;
}

static gboolean slider_settled(gpointer u)
{
  epi_view_row *r = u;
  r->debounce = 0;
  send_text(r, gtk_entry_get_text(GTK_ENTRY(r->entry)));
  return G_SOURCE_REMOVE;
}

/* A drag sends one request when the slider has rested for 300 ms, not one per pixel. */
static gboolean on_slider_change(GtkRange *range, GtkScrollType t, double v, gpointer u)
{
  epi_view_row *r = u;
  GtkAdjustment *a = gtk_range_get_adjustment(range);
  v = fmax(gtk_adjustment_get_lower(a), fmin(gtk_adjustment_get_upper(a), v));
  char text[64];
  if (r->key->type == EPI_CFG_DOUBLE) snprintf(text, sizeof text, "%.4g", v);
  else snprintf(text, sizeof text, "%.0f", v);
  r->updating = 1;
  gtk_entry_set_text(GTK_ENTRY(r->entry), text);
  r->updating = 0;
  r->dirty = 1;
  if (r->debounce) g_source_remove(r->debounce);
  r->debounce = g_timeout_add(300, slider_settled, r);
  return FALSE; /* the slider moves on as usual */
}

static void on_check(GtkToggleButton *b, gpointer u)
{
  epi_view_row *r = u;
  if (!r->updating) send_text(r, gtk_toggle_button_get_active(b) ? "true" : "false");
}

static void on_combo(GtkComboBox *c, gpointer u)
{
  epi_view_row *r = u;
  if (r->updating) return;
  gchar *t = gtk_combo_box_text_get_active_text(GTK_COMBO_BOX_TEXT(c));
  if (t) send_text(r, t);
  g_free(t);
}

/* ---- building ---------------------------------------------------------------------------- */

static void build_row(epi_view_window *w, epi_view_row *r, const epi_config_key *k,
                      GtkWidget *grid, int y)
{
  r->w = w;
  r->key = k;
  r->s.what = k->path;
  r->s.row = r;
  char allowed[200], tip[600];
  epi_config_key_allowed(k, allowed, sizeof allowed);
  snprintf(tip, sizeof tip, "%s\nallowed: %s", k->help, allowed);
  r->name = gtk_label_new(k->path);
  gtk_label_set_xalign(GTK_LABEL(r->name), 0);
  gtk_widget_set_tooltip_text(r->name, tip);
  gtk_grid_attach(GTK_GRID(grid), r->name, 0, y, 1, 1);
  switch (k->type) {
  case EPI_CFG_BOOL:
    r->check = gtk_check_button_new();
    g_signal_connect(r->check, "toggled", G_CALLBACK(on_check), r);
    gtk_widget_set_tooltip_text(r->check, tip);
    gtk_grid_attach(GTK_GRID(grid), r->check, 1, y, 2, 1);
    break;
  case EPI_CFG_ENUM:
    r->combo = gtk_combo_box_text_new();
    for (int c = 0; c < k->nchoices; c++)
      gtk_combo_box_text_append_text(GTK_COMBO_BOX_TEXT(r->combo), k->choice_name(c));
    g_signal_connect(r->combo, "changed", G_CALLBACK(on_combo), r);
    gtk_widget_set_tooltip_text(r->combo, tip);
    gtk_grid_attach(GTK_GRID(grid), r->combo, 1, y, 2, 1);
    break;
  default: { /* numbers */
    if (has_slider(k)) {
      double step = k->type == EPI_CFG_DOUBLE ? (k->max - k->min) / 1000 : 1;
      r->slider = gtk_scale_new_with_range(GTK_ORIENTATION_HORIZONTAL, k->min, k->max, step);
      gtk_scale_set_draw_value(GTK_SCALE(r->slider), FALSE);
      gtk_widget_set_size_request(r->slider, 160, -1);
      gtk_widget_set_tooltip_text(r->slider, tip);
      g_signal_connect(r->slider, "change-value", G_CALLBACK(on_slider_change), r);
      gtk_grid_attach(GTK_GRID(grid), r->slider, 1, y, 1, 1);
    } else {
      GtkWidget *l = gtk_label_new(allowed);
      gtk_widget_set_size_request(l, 160, -1);
      gtk_grid_attach(GTK_GRID(grid), l, 1, y, 1, 1);
    }
    r->entry = gtk_entry_new();
    gtk_entry_set_width_chars(GTK_ENTRY(r->entry), 10);
    gtk_widget_set_tooltip_text(r->entry, tip);
    g_signal_connect(r->entry, "activate", G_CALLBACK(on_entry_activate), r);
    g_signal_connect(r->entry, "changed", G_CALLBACK(on_entry_changed), r);
    gtk_grid_attach(GTK_GRID(grid), r->entry, 2, y, 1, 1);
  }
  }
  r->s.reply = epi_view_reply_label();
  gtk_grid_attach(GTK_GRID(grid), r->s.reply, 3, y, 1, 1);
}

GtkWidget *epi_view_controls_build(epi_view_window *w)
{
  size_t n = 0;
  for (size_t i = 0; i < epi_config_nkeys(); i++) {
    const epi_config_key *k = epi_config_key_at(i);
    n += k->live && epi_config_key_is_numeric(k);
  }
  w->rows = g_new0(epi_view_row, n ? n : 1);
  GtkWidget *grid = gtk_grid_new();
  gtk_grid_set_row_spacing(GTK_GRID(grid), 2);
  gtk_grid_set_column_spacing(GTK_GRID(grid), 8);
  for (size_t i = 0; i < epi_config_nkeys(); i++) {
    const epi_config_key *k = epi_config_key_at(i);
    if (!k->live || !epi_config_key_is_numeric(k)) continue;
    build_row(w, &w->rows[w->nrows], k, grid, w->nrows);
    w->nrows++;
  }
  return grid;
}

void epi_view_controls_find(epi_view_window *w, const char *text)
{
  epi_view_row *hit = NULL;
  for (int i = 0; i < w->nrows && !hit; i++)
    if (!strcmp(w->rows[i].key->path, text)) hit = &w->rows[i];
  for (int i = 0; i < w->nrows && !hit && text[0]; i++)
    if (strstr(w->rows[i].key->path, text)) hit = &w->rows[i];
  if (!hit) {
    gtk_widget_error_bell(w->find);
    return;
  }
  GtkWidget *target = hit->entry ? hit->entry : hit->check ? hit->check : hit->combo;
  gtk_widget_grab_focus(target);
}
