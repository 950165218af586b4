/* window.c - view_node's window (GTK 3): the newest frame as the drawing thread composed
 * it (the render code's tissue picture and the panel's plots, painted 1:1 so that the
 * window shows the very pixels epi_render draws), the run controls (pause, resume, step N,
 * checkpoint NAME) and the parameters' panel of controls.c.  Every reply is shown beside
 * the control that asked, and printed on stderr.
 *
 * Threads: GTK's objects are touched only here, in the thread that runs gtk_main; the bus
 * and drawing threads post (epi_view_window_post_*), which hands the data over under a
 * lock and wakes the main loop with g_idle_add (thread-safe). */
#include <glib-unix.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "window.h"

void epi_view_label_set(GtkWidget *label, int ok, const char *text)
{
  const char *colour = ok > 0 ? "#1a7a1a" : ok == 0 ? "#c01818" : "#606060";
  char *esc = g_markup_escape_text(text, -1);
  char *m = g_strdup_printf("<span foreground=\"%s\">%s</span>", colour, esc);
  gtk_label_set_markup(GTK_LABEL(label), m);
  gtk_widget_set_tooltip_text(label, text);
  g_free(m);
  g_free(esc);
}

int epi_view_send(epi_view_window *w, epi_view_sender *s, const char *cmd, int nargs,
                  char *const *args)
{
  char err[512], text[600];
  int64_t id = 0;
  if (w->bus.send(w->bus.ctx, cmd, nargs, args, &id, err, sizeof err)) {
    snprintf(text, sizeof text, "not sent: %s", err);
    epi_view_label_set(s->reply, 0, text);
    fprintf(stderr, "view_node: %s: %s\n", s->what, text);
    s->pending = 0;
    return -1;
  }
  s->pending = id;
  size_t used = (size_t)snprintf(text, sizeof text, "sent: %s", cmd);
  for (int i = 0; i < nargs && used < sizeof text; i++)
    used += (size_t)snprintf(text + used, sizeof text - used, " %s", args[i]);
  if (used < sizeof text) snprintf(text + used, sizeof text - used, "; waiting for the reply");
  epi_view_label_set(s->reply, -1, text);
  return 0;
}

/* ---- the frame ------------------------------------------------------------------------ */

static gboolean on_draw(GtkWidget *area, cairo_t *cr, gpointer u)
{
  epi_view_window *w = u;
  g_mutex_lock(&w->lock);
  cairo_surface_t *f = w->frame ? cairo_surface_reference(w->frame) : NULL;
  g_mutex_unlock(&w->lock);
  int aw = gtk_widget_get_allocated_width(area), ah = gtk_widget_get_allocated_height(area);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  if (!f) {
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_move_to(cr, 20, 40);
    cairo_set_font_size(cr, 14);
    cairo_show_text(cr, "waiting for a STATE of the run ...");
    return TRUE;
  }
  double fw = cairo_image_surface_get_width(f), fh = cairo_image_surface_get_height(f);
  /* 1:1 when it fits (the same pixels as a PNG frame), else scaled down to fit */
  double k = fmin(1.0, fmin(aw / fw, ah / fh));
  if (k < 1) cairo_scale(cr, k, k);
  cairo_set_source_surface(cr, f, 0, 0);
  cairo_paint(cr);
  cairo_surface_destroy(f);
  return TRUE;
}

static gboolean frame_idle(gpointer u)
{
  epi_view_window *w = u;
  char title[400];
  g_mutex_lock(&w->lock);
  w->frame_idle = 0;
  snprintf(title, sizeof title, "view_node: run %s, cycle %lld", w->run, w->cycle);
  g_mutex_unlock(&w->lock);
  if (w->win) {
    gtk_window_set_title(GTK_WINDOW(w->win), title);
    gtk_widget_queue_draw(w->area);
  }
  return G_SOURCE_REMOVE;
}

void epi_view_window_post_frame(epi_view_window *w, cairo_surface_t *frame, long long cycle,
                                const char *run_id)
{
  g_mutex_lock(&w->lock);
  if (w->frame) cairo_surface_destroy(w->frame);
  w->frame = frame;
  w->cycle = cycle;
  snprintf(w->run, sizeof w->run, "%s", run_id);
  int add = !w->frame_idle;
  w->frame_idle = 1;
  g_mutex_unlock(&w->lock);
  if (add) g_idle_add(frame_idle, w);
}

/* ---- PARAMS and replies ------------------------------------------------------------------ */

static gboolean params_idle(gpointer u)
{
  epi_view_window *w = u;
  g_mutex_lock(&w->lock);
  w->params_idle = 0;
  g_mutex_unlock(&w->lock);
  w->have_cfg = w->bus.params(w->bus.ctx, &w->cfg, &w->revision);
  if (w->have_cfg && w->win) {
    gtk_widget_set_sensitive(w->params_box, TRUE);
    epi_view_controls_in_force(w);
  }
  return G_SOURCE_REMOVE;
}

void epi_view_window_post_params(epi_view_window *w)
{
  g_mutex_lock(&w->lock);
  int add = !w->params_idle;
  w->params_idle = 1;
  g_mutex_unlock(&w->lock);
  if (add) g_idle_add(params_idle, w);
}

typedef struct {
  epi_view_window *w;
  epi_view_reply r;
} posted_reply;

static gboolean reply_idle(gpointer u)
{
  posted_reply *p = u;
  epi_view_window *w = p->w;
  const epi_view_reply *r = &p->r;
  if (w->win) {
    char state[160];
    snprintf(state, sizeof state, "run %s at cycle %lld, parameter revision %d",
             r->paused ? "paused" : "running", r->cycle, r->revision);
    gtk_label_set_text(GTK_LABEL(w->state), state);
    epi_view_sender *run[] = {&w->pause, &w->resume, &w->step, &w->checkpoint};
    int mine = 0;
    for (size_t i = 0; i < sizeof run / sizeof run[0] && !mine; i++) {
      if (run[i]->pending != r->request_id) continue;
      run[i]->pending = 0;
      char text[1200];
      snprintf(text, sizeof text, "%s: %s", r->ok ? "ok" : "refused", r->reason);
      epi_view_label_set(run[i]->reply, r->ok, text);
      fprintf(stderr, "view_node: %s: %s\n", run[i]->what, text);
      mine = 1;
    }
    if (!mine) epi_view_controls_reply(w, r);
  }
  g_free(r->reason);
  g_free(p);
  return G_SOURCE_REMOVE;
}

void epi_view_window_post_reply(epi_view_window *w, const epi_reply_t *r)
{
  posted_reply *p = g_new0(posted_reply, 1);
  p->w = w;
  p->r.request_id = r->request_id;
  p->r.ok = r->ok;
  p->r.paused = r->paused;
  p->r.revision = r->revision;
  p->r.cycle = (long long)r->cycle;
  p->r.reason = g_strndup(r->reason, 1000);
  g_idle_add(reply_idle, p);
}

/* ---- the run controls -------------------------------------------------------------------- */

static void on_pause(GtkButton *b, gpointer u)
{
  epi_view_window *w = u;
  epi_view_send(w, &w->pause, "pause", 0, NULL);
}

static void on_resume(GtkButton *b, gpointer u)
{
  epi_view_window *w = u;
  epi_view_send(w, &w->resume, "resume", 0, NULL);
}

/* Step N and Checkpoint NAME: the command with the text of their entry. */
static void send_entry(epi_view_window *w, epi_view_sender *s, const char *cmd, GtkWidget *entry)
{
  char text[300];
  snprintf(text, sizeof text, "%s", gtk_entry_get_text(GTK_ENTRY(entry)));
  char *args[] = {text};
  epi_view_send(w, s, cmd, 1, args);
}

static void on_step(GtkWidget *b, gpointer u)
{
  epi_view_window *w = u;
  send_entry(w, &w->step, "step", w->step_n);
}

static void on_checkpoint(GtkWidget *b, gpointer u)
{
  epi_view_window *w = u;
  send_entry(w, &w->checkpoint, "checkpoint", w->ck_name);
}

GtkWidget *epi_view_reply_label(void)
{
  GtkWidget *l = gtk_label_new("");
  gtk_label_set_xalign(GTK_LABEL(l), 0);
  gtk_label_set_line_wrap(GTK_LABEL(l), TRUE);
  gtk_label_set_max_width_chars(GTK_LABEL(l), 44);
  gtk_label_set_width_chars(GTK_LABEL(l), 44);
  gtk_label_set_selectable(GTK_LABEL(l), TRUE);
  return l;
}

/* One line of the run controls: widgets, then the reply label at the right. */
static void run_line(GtkWidget *grid, int row, GtkWidget *a, GtkWidget *b, epi_view_sender *s,
                     const char *what)
{
  s->what = what;
  s->reply = epi_view_reply_label();
  gtk_grid_attach(GTK_GRID(grid), a, 0, row, 1, 1);
  if (b) gtk_grid_attach(GTK_GRID(grid), b, 1, row, 1, 1);
  gtk_grid_attach(GTK_GRID(grid), s->reply, 2, row, 1, 1);
}

static GtkWidget *run_controls(epi_view_window *w)
{
  GtkWidget *grid = gtk_grid_new();
  gtk_grid_set_row_spacing(GTK_GRID(grid), 4);
  gtk_grid_set_column_spacing(GTK_GRID(grid), 8);
  GtkWidget *b = gtk_button_new_with_mnemonic("_Pause");
  g_signal_connect(b, "clicked", G_CALLBACK(on_pause), w);
  run_line(grid, 0, b, NULL, &w->pause, "pause");
  b = gtk_button_new_with_mnemonic("_Resume");
  g_signal_connect(b, "clicked", G_CALLBACK(on_resume), w);
  run_line(grid, 1, b, NULL, &w->resume, "resume");
  b = gtk_button_new_with_mnemonic("S_tep N");
  g_signal_connect(b, "clicked", G_CALLBACK(on_step), w);
  w->step_n = gtk_entry_new();
  gtk_entry_set_text(GTK_ENTRY(w->step_n), "10");
  gtk_entry_set_width_chars(GTK_ENTRY(w->step_n), 10);
  gtk_widget_set_tooltip_text(w->step_n, "cycles to run, then pause (Enter sends)");
  g_signal_connect(w->step_n, "activate", G_CALLBACK(on_step), w);
  run_line(grid, 2, b, w->step_n, &w->step, "step");
  b = gtk_button_new_with_mnemonic("_Checkpoint");
  g_signal_connect(b, "clicked", G_CALLBACK(on_checkpoint), w);
  w->ck_name = gtk_entry_new();
  gtk_entry_set_text(GTK_ENTRY(w->ck_name), "view.ckpt");
  gtk_entry_set_width_chars(GTK_ENTRY(w->ck_name), 10);
  gtk_widget_set_tooltip_text(w->ck_name, "a file name (no '/'): sim_node writes it into the "
                              "checkpoint directory its operator gave (--checkpoint-dir)");
  g_signal_connect(w->ck_name, "activate", G_CALLBACK(on_checkpoint), w);
  run_line(grid, 3, b, w->ck_name, &w->checkpoint, "checkpoint");
  w->state = gtk_label_new("no reply yet");
  gtk_label_set_xalign(GTK_LABEL(w->state), 0);
  gtk_grid_attach(GTK_GRID(grid), w->state, 0, 4, 3, 1);
  return grid;
}

/* ---- the window ------------------------------------------------------------------------ */

static void on_find(GtkEntry *e, gpointer u) { epi_view_controls_find(u, gtk_entry_get_text(e)); }

static void on_destroy(GtkWidget *win, gpointer u)
{
  epi_view_window *w = u;
  w->win = NULL;
  gtk_main_quit();
}

static gboolean on_signal(gpointer u)
{
  epi_view_window *w = u;
  if (w->win) gtk_widget_destroy(w->win); /* on_destroy quits */
  return G_SOURCE_CONTINUE;
}

static gboolean quit_idle(gpointer u)
{
  on_signal(u);
  return G_SOURCE_REMOVE;
}

void epi_view_window_post_quit(epi_view_window *w) { g_idle_add(quit_idle, w); }

epi_view_window *epi_view_window_alloc(int *argc, char ***argv, const epi_view_bus *bus,
                                       long size, char *err, size_t errlen)
{
  if (!gtk_init_check(argc, argv)) {
    const char *d = getenv("DISPLAY");
    snprintf(err, errlen, "cannot open the display (DISPLAY=%s); headless: --png-every N DIR",
             d ? d : "unset");
    return NULL;
  }
  epi_view_window *w = g_new0(epi_view_window, 1);
  g_mutex_init(&w->lock);
  w->bus = *bus;
  w->size = size;
  w->win = gtk_window_new(GTK_WINDOW_TOPLEVEL);
  gtk_window_set_title(GTK_WINDOW(w->win), "view_node: waiting for a run");
  g_signal_connect(w->win, "destroy", G_CALLBACK(on_destroy), w);

  GtkWidget *hbox = gtk_box_new(GTK_ORIENTATION_HORIZONTAL, 0);
  gtk_container_add(GTK_CONTAINER(w->win), hbox);
  w->area = gtk_drawing_area_new();
  /* a frame is at most size + the panel wide and max(size, 480) high (panel.c) */
  gtk_widget_set_size_request(w->area, (int)size + EPI_VIEW_PANEL_W, size < 480 ? 480 : (int)size);
  g_signal_connect(w->area, "draw", G_CALLBACK(on_draw), w);
  gtk_widget_set_valign(w->area, GTK_ALIGN_START);
  gtk_box_pack_start(GTK_BOX(hbox), w->area, FALSE, FALSE, 0);

  GtkWidget *side = gtk_box_new(GTK_ORIENTATION_VERTICAL, 6);
  gtk_container_set_border_width(GTK_CONTAINER(side), 8);
  gtk_box_pack_start(GTK_BOX(hbox), side, TRUE, TRUE, 0);
  gtk_box_pack_start(GTK_BOX(side), run_controls(w), FALSE, FALSE, 0);

  GtkWidget *findbox = gtk_box_new(GTK_ORIENTATION_HORIZONTAL, 6);
  gtk_box_pack_start(GTK_BOX(findbox), gtk_label_new("Find parameter (Ctrl+F):"), FALSE, FALSE, 0);
  w->find = gtk_entry_new();
  gtk_widget_set_tooltip_text(w->find, "a key such as params.K; Enter moves to its control");
  g_signal_connect(w->find, "activate", G_CALLBACK(on_find), w);
  gtk_box_pack_start(GTK_BOX(findbox), w->find, TRUE, TRUE, 0);
  gtk_box_pack_start(GTK_BOX(side), findbox, FALSE, FALSE, 0);
  GtkAccelGroup *acc = gtk_accel_group_new();
  gtk_window_add_accel_group(GTK_WINDOW(w->win), acc);
  gtk_widget_add_accelerator(w->find, "grab-focus", acc, GDK_KEY_f, GDK_CONTROL_MASK, 0);

  GtkWidget *scroll = gtk_scrolled_window_new(NULL, NULL);
  gtk_scrolled_window_set_policy(GTK_SCROLLED_WINDOW(scroll), GTK_POLICY_NEVER,
                                 GTK_POLICY_AUTOMATIC);
  w->params_box = epi_view_controls_build(w);
  gtk_container_set_focus_vadjustment(
      GTK_CONTAINER(w->params_box),
      gtk_scrolled_window_get_vadjustment(GTK_SCROLLED_WINDOW(scroll)));
  gtk_container_add(GTK_CONTAINER(scroll), w->params_box);
  gtk_widget_set_sensitive(w->params_box, FALSE); /* until the values in force are known */
  gtk_box_pack_start(GTK_BOX(side), scroll, TRUE, TRUE, 0);

  gtk_window_set_default_size(GTK_WINDOW(w->win), (int)size + EPI_VIEW_PANEL_W + 700,
                              size < 560 ? 760 : (int)size + 200);
  g_unix_signal_add(SIGINT, on_signal, w);
  g_unix_signal_add(SIGTERM, on_signal, w);
  gtk_widget_show_all(w->win);
  return w;
}

void epi_view_window_run(epi_view_window *w)
{
  if (w->win) gtk_main();
}

void epi_view_window_free(epi_view_window *w)
{
  if (!w) return;
  if (w->win) gtk_widget_destroy(w->win);
  if (w->frame) cairo_surface_destroy(w->frame);
  g_free(w->rows);
  g_mutex_clear(&w->lock);
  g_free(w);
}
