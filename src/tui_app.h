/* The workbench's curses front end, shared by tui.c (the key table, dispatch, the
 * loop), the files it leans on (tui_draw.c the frame, tui_prompt.c keys and typed
 * lines, tui_edit.c the edits, tui_session.c the files, tui_replay.c the benchmark's
 * script) and the panel files tui_<panel>.c (each draws one region of the screen
 * and runs the keys of its own). Private to the front end: only these files include
 * curses. */
#ifndef RC_TUI_APP_H
#define RC_TUI_APP_H

#include <curses.h>
#include <stdbool.h>
#include <time.h>

#include "tui.h"

#define CTRL(c) ((c) & 0x1f)
#define KEY_ESC 27
#define KEY_SIGNAL (KEY_MAX + 1)   /* a caught signal: leave every loop */
#define KEY_SCRIPT_END (KEY_MAX + 2)
#define KEY_BACKGROUND (KEY_MAX + 3)   /* news from background work for the status line */

/* What an action asks for next: cursor moves redraw, edits recompute. */
typedef enum { NEXT_NONE, NEXT_REDRAW, NEXT_RECOMPUTE, NEXT_QUIT } next_step;

/* Attributes first (monochrome), colour on top when allowed. */
typedef enum {
  ROLE_TITLE, ROLE_HEADER, ROLE_CURSOR, ROLE_CHANGED, ROLE_ERROR, ROLE_WORSE, ROLE_BETTER,
  ROLE_NOW, ROLE_BASE, ROLE_KEY, N_ROLES
} role;

typedef struct {
  int key;
  double ms_ride;     /* to the screen with the new ride values and PSD */
  double ms;          /* to the screen with the study too */
  bool recomputed;
} timing;

#define LOG_LINES 200
typedef struct {
  char lines[LOG_LINES][1100];
  size_t next;                   /* messages so far; the last LOG_LINES are kept */
} message_log;

/* What the region under the ride values shows (the modes view has its own layout). */
typedef enum {
  RC_TUI_PANEL_EFFECTS,    /* main effects, PSD under them */
  RC_TUI_PANEL_TRIANGLE,   /* the triangle, PSD under it */
  RC_TUI_PANEL_MATRIX,     /* the conditions matrix, over the PSD's rows too */
  RC_TUI_PANEL_COMPARE,    /* the pinned designs beside the current one, there too */
  RC_TUI_PANEL_EVENT,      /* a bump or pothole driven in the time domain, there too */
  RC_TUI_PANEL_BREAKDOWN,  /* where a_w comes from, there too */
  RC_TUI_PANEL_SOBOL,      /* Sobol indices of the 13 factors, there too */
  RC_TUI_N_PANELS
} rc_tui_panel;

/* A pinned design for A/B comparison, evaluated at the current conditions. */
#define RC_TUI_MAX_PINS 3
typedef struct {
  rc_tui_point point;
  char label[8];
  rc_modal *modal;
  rc_conditions at;     /* the conditions result is for */
  bool valid;
  rc_result result;
  rc_triangle tri;
} rc_tui_pin;

/* The event panel's drive: the event, and the weighted seat records of now and base. */
#include "drive.h"
typedef struct {
  bool have;                 /* an event was asked for */
  char text[RC_TUI_LINE_MAX];
  rc_event event;
  double duration;           /* s */
  size_t n;                  /* samples; 0 when not driven */
  double *seat_now, *seat_base;
  rc_dose dose_now[2], dose_base[2];   /* seat, rail */
  rc_tui_point for_now, for_base;      /* what they were driven for */
  char error[160];
} rc_tui_event;

typedef struct app {
  rc_tui_state st;
  rc_tui_model *model;
  rc_tui_layout lay;
  rc_tui_style style;
  const rc_tui_options *opt;
  attr_t attrs[N_ROLES];
  bool show_modes;
  rc_tui_panel panel;            /* under the ride values, when not the modes */
  rc_tui_pin pins[RC_TUI_MAX_PINS];
  size_t n_pins;
  bool mark_factor[RC_N_FACTORS], mark_param[RC_N_PARAMS];   /* for O */
  struct rc_tui_opt_job *opt_job;   /* the optimizer's thread and result */
  rc_tui_event event;
  struct rc_tui_breakdown *breakdown;   /* the breakdown panel's numbers */
  struct rc_tui_audit_job *audit_job;   /* the fraction audit running in the background */
  struct rc_tui_sobol *sobol;    /* the Sobol study: running, and its last result */
  bool idle_poll;                /* the main loop waits for a key: background news may show */
  bool background_final;         /* that news is the end of the work (logged) */
  int psd_resp;                  /* RC_TUI_SEAT or RC_TUI_RAIL */
  bool ride_ok;
  char ride_error[160];
  char message[1024];
  bool message_error;
  message_log log;
  char base_label[1100];         /* what the baseline is: "start of session", a file */
  rc_tui_point first_base;       /* the baseline the session began with */
  char file[1024];               /* the design's file, "" for the shipped vehicle */
  char search[RC_TUI_LINE_MAX];  /* what / looked for last, for n */
  char written[1024];            /* a file this session wrote: saving again does not ask */
  const char *prompt_label;      /* a prompt is open on the status line */
  const rc_tui_line *prompt_line;
  char prompt_hint[1024];         /* on the key line while a prompt is open: Tab's list */
  bool prompt_offered;       /* the initial text, shown reversed, goes at the first key */
  rc_tui_plot plot;
  rc_tui_point before_now, before_base;   /* the state before the key, */
  rc_tui_snapshot before_top;    /* the undo stack's top */
  size_t before_n_undo;          /* and its depth */
  /* replay (benchmark) */
  int *script;
  size_t n_script, at_script;
  timing *times;
  size_t n_times;
  bool timing_open;              /* a key was taken and its redraw is not timed yet */
  timing pending;
  double pending_t0;
  int quit_signal;
  time_t started;                /* names this session's recovery file */
} app;

/* --------------------------------------------- shared by the panel files */

/* text cut or padded to width columns, at (y, x) */
void rc_tui_put(int y, int x, int width, attr_t attr, const char *text);
void rc_tui_putf(int y, int x, int width, attr_t attr, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
/* the status line's message for this key (error: drawn as one) */
void rc_tui_tell(app *a, bool error, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* a line typed on the status line; false when cancelled */
bool rc_tui_prompt(app *a, const char *label, const char *initial, char *out, size_t size);
/* a plot raster at (y, x): the current curve bright, the baseline dim */
void rc_tui_draw_raster(app *a, const rc_tui_plot *pl, int y, int x);
/* the screen drawn now (a long job's progress) */
void rc_tui_draw_now(app *a);
/* a one-key question: only a key of answers, Esc (KEY_ESC), a signal or the replay's
 * end returns; any other key is swallowed with a hint */
int rc_tui_ask(app *a, const char *question, const char *answers);

/* tui.c: the key table, dispatch and the loop */
void rc_tui_log_message(app *a);          /* the key's message into the log (L) */
void rc_tui_relayout(app *a);             /* the regions for LINES x COLS */
void rc_tui_draw_keys(app *a);            /* the key line, from the key table */
/* tui_draw.c: the frame (title, table, summary, modes view, status line) */
const char *rc_tui_base_name(const char *path);
const char *rc_tui_baseline_label(const app *a);   /* "start of session", a file, ... */
void rc_tui_set_attrs(app *a);            /* the roles' attributes and colours */
/* tui_effects.c: the main-effects panel */
void rc_tui_draw_effects(app *a);
next_step rc_tui_act_effects_response(app *a);   /* E: the response it ranks */
/* the selected factor's own effect ("seat +0.0421 t 5.1 significant, ..."), or "" */
void rc_tui_factor_effect(const app *a, int f, char *buf, size_t size);
/* tui_psd.c: the PSD plot(s) */
void rc_tui_draw_psd(app *a);
/* tui_prompt.c: keys in, lines typed, the pager */
int rc_tui_read_key(app *a);              /* the keyboard's or the replay's next key */
const char *rc_tui_key_label(int key, char *buf, size_t size);   /* "Up", "C-r", "x" */
int rc_tui_key_named(const char *name);   /* the key a label names, or 0 */
/* a line with Tab completion: complete edits the line, and may list on a->prompt_hint */
typedef void (*rc_tui_completer)(app *a, rc_tui_line *line);
bool rc_tui_prompt_with(app *a, const char *label, const char *initial, rc_tui_completer complete,
                        char *out, size_t size);
/* a file name: ~ and Tab completion */
bool rc_tui_prompt_file(app *a, const char *label, const char *initial, char *out, size_t size);
/* a full-screen list of n_items items (item_size bytes each) that scrolls */
void rc_tui_pager(app *a, const char *title, const char *items, size_t n_items, size_t item_size,
                  const char *empty);
/* tui_session.c: open, save, recovery, a scenario reopened */
bool rc_tui_save(app *a);                 /* asks for the file; false when not saved */
next_step rc_tui_act_save(app *a);
next_step rc_tui_act_open(app *a);
bool rc_tui_write_recovery(app *a, char *path, size_t size);
void rc_tui_offer_recovery(app *a);
void rc_tui_reopen_scenario(app *a);
/* tui_edit.c: cursor moves and edits of the design */
next_step rc_tui_act_up(app *a);
next_step rc_tui_act_down(app *a);
next_step rc_tui_act_prev_section(app *a);
next_step rc_tui_act_next_section(app *a);
next_step rc_tui_act_page_up(app *a);
next_step rc_tui_act_page_down(app *a);
next_step rc_tui_act_first(app *a);
next_step rc_tui_act_last(app *a);
next_step rc_tui_act_plus(app *a);
next_step rc_tui_act_minus(app *a);
next_step rc_tui_act_plus10(app *a);
next_step rc_tui_act_minus10(app *a);
next_step rc_tui_act_enter(app *a);
next_step rc_tui_act_reset_row(app *a);
next_step rc_tui_act_reset_all(app *a);
next_step rc_tui_act_baseline(app *a);
next_step rc_tui_act_undo(app *a);
next_step rc_tui_act_redo(app *a);
next_step rc_tui_act_find(app *a);
next_step rc_tui_act_find_next(app *a);
next_step rc_tui_mouse(app *a);           /* a click selects a row, the wheel moves */
/* tui_replay.c: the benchmark's key script and its timings */
bool rc_tui_load_script(app *a, const char *path, char *err, size_t size);
void rc_tui_report_times(const app *a);
/* tui_ride.c: seat and rail r.m.s., comfort, the seat's readouts */
void rc_tui_draw_ride(app *a, const rc_tui_rect *r);
/* tui_triangle.c: road holding and working space beside the ride values */
void rc_tui_draw_triangle(app *a, const rc_tui_rect *r);
/* tui_matrix.c: seat or rail over speeds x road classes */
void rc_tui_draw_matrix(app *a, const rc_tui_rect *r);
/* tui_compare.c: pinned designs beside the current one */
next_step rc_tui_act_pin(app *a);
void rc_tui_pins_compute(app *a);
void rc_tui_pins_free(app *a);
void rc_tui_draw_compare(app *a, const rc_tui_rect *r);
size_t rc_tui_pin_differences(app *a, char *lines, size_t max, size_t line_size);
int rc_tui_write_compare_csv(app *a, const char *path);   /* 0 or an errno */
/* compare.png: the seat PSDs of now and the pins overlaid (compare.gp kept); 0, or 1
 * with msg */
int rc_tui_write_compare_png(app *a, const char *path, char *msg, size_t size);
/* compare.csv and compare.png into dir: 0, or 1 with msg */
int rc_tui_export_compare(app *a, const char *dir, char *msg, size_t size);
/* tui_optimize.c: the optimizer on the selected or marked factors */
next_step rc_tui_act_mark(app *a);
next_step rc_tui_act_optimize(app *a);
void rc_tui_optimize_free(app *a);
/* tui_event.c: a bump or pothole driven in the time domain */
next_step rc_tui_act_event(app *a);
void rc_tui_event_update(app *a);
void rc_tui_event_free(app *a);
void rc_tui_draw_event(app *a, const rc_tui_rect *r);
/* tui_breakdown.c: where a_w comes from */
void rc_tui_breakdown_update(app *a);
void rc_tui_breakdown_free(app *a);
void rc_tui_draw_breakdown(app *a, const rc_tui_rect *r);
/* tui_audit.c: the fraction audit in the background */
next_step rc_tui_act_audit(app *a);
int rc_tui_audit_poll(app *a);   /* 0 nothing, 1 progress, 2 the verdict */
void rc_tui_audit_free(app *a);
/* tui_sobol.c: the Sobol study in the background, and its panel */
next_step rc_tui_act_sobol(app *a);
next_step rc_tui_act_sobol_cancel(app *a);
void rc_tui_draw_sobol(app *a, const rc_tui_rect *r);
int rc_tui_background_poll(app *a);   /* the audit's and the study's news: 0, 1 or 2 */
void rc_tui_sobol_free(app *a);

#endif
