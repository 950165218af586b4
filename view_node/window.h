/* window.h - the pieces of view_node's GTK 3 window shared by window.c (the frame, the run
 * controls, the replies) and controls.c (a widget per live parameter of the schema).
 * Everything here runs in GTK's thread; other threads only post (view.h). */
#ifndef EPI_VIEW_WINDOW_H
#define EPI_VIEW_WINDOW_H

#include <gtk/gtk.h>

#include "view.h"

/* One thing that sends requests and shows their replies beside itself. */
typedef struct epi_view_sender {
  const char *what;   /* "params.K", "pause", ... (in messages) */
  GtkWidget *reply;   /* the label beside the widget */
  int64_t pending;    /* request id awaited, 0 when none */
  struct epi_view_row *row; /* a parameter's row (springs back when refused), or NULL */
} epi_view_sender;

/* A reply taken from the bus thread into GTK's. */
typedef struct {
  int64_t request_id;
  int ok, paused, revision;
  long long cycle;
  char *reason;
} epi_view_reply;

typedef struct epi_view_row epi_view_row; /* controls.c */

struct epi_view_window {
  GtkWidget *win, *area, *state, *params_box, *find;
  epi_view_bus bus;
  long size;
  /* posted by the drawing thread (lock) */
  GMutex lock;
  cairo_surface_t *frame;
  long long cycle;
  char run[256];
  int frame_idle, params_idle;
  /* the configuration in force, as last taken from the bus, and its revision */
  epi_config cfg;
  int have_cfg, revision;
  /* the senders: the run controls' and the parameters' */
  epi_view_sender pause, resume, step, checkpoint;
  GtkWidget *step_n, *ck_name;
  epi_view_row *rows;
  int nrows;
};

/* Send cmd with its arguments for s: its label says "sent" or why it was not sent. */
int epi_view_send(epi_view_window *w, epi_view_sender *s, const char *cmd, int nargs,
                  char *const *args);
/* A label for the replies beside a control (wraps, selectable: a reason can be copied). */
GtkWidget *epi_view_reply_label(void);
/* Show text in a reply label: ok green, refused red, else grey. */
void epi_view_label_set(GtkWidget *label, int ok, const char *text);

/* controls.c: the parameters' panel, one row per live key of the schema; the values in
 * force (w->cfg) shown where the user is not editing; a reply for a row (1 when it was
 * one of theirs; a refused value springs back to the value in force). */
GtkWidget *epi_view_controls_build(epi_view_window *w);
void epi_view_controls_in_force(epi_view_window *w);
int epi_view_controls_reply(epi_view_window *w, const epi_view_reply *r);
/* Ctrl+F's entry: focus the row of the key named (exact, else the first containing it). */
void epi_view_controls_find(epi_view_window *w, const char *text);

#endif
